; json_2.1.1/train/pick_and_place_simple-SprayBottle-None-Cabinet-413/trial_T20190907_114914_583301/game.tw-pddl, mid: 50% of receptacles seen
(define (problem put-07-mid)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bathtubbasin_1 - bathtubbasin
    cabinet_1 cabinet_2 cabinet_3 cabinet_4 - cabinet
    countertop_1 - countertop
    drawer_1 drawer_2 drawer_3 drawer_4 - drawer
    dresser_1 - dresser
    garbagecan_1 - garbagecan
    handtowel_1 - handtowel
    handtowelholder_1 - handtowelholder
    sinkbasin_1 sinkbasin_2 - sinkbasin
    soapbottle_1 soapbottle_2 - soapbottle
    spraybottle_unseen1 - spraybottle
    toilet_1 - toilet
    toiletpaper_1 toiletpaper_3 - toiletpaper
    toiletpaperhanger_1 - toiletpaperhanger
    towelholder_1 - towelholder
  )
  (:init
    (atReceptacleLocation sinkbasin_1)
    (handEmpty)
    (inReceptacle handtowel_1 handtowelholder_1)
    (inReceptacle soapbottle_1 dresser_1)
    (inReceptacle soapbottle_2 garbagecan_1)
    (inReceptacle spraybottle_unseen1 drawer_4)
    (inReceptacle toiletpaper_1 toiletpaperhanger_1)
    (inReceptacle toiletpaper_3 dresser_1)
    (isReceptacle bathtubbasin_1)
    (isReceptacle cabinet_1)
    (isReceptacle cabinet_2)
    (isReceptacle cabinet_3)
    (isReceptacle cabinet_4)
    (isReceptacle countertop_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle drawer_4)
    (isReceptacle dresser_1)
    (isReceptacle garbagecan_1)
    (isReceptacle handtowelholder_1)
    (isReceptacle sinkbasin_1)
    (isReceptacle sinkbasin_2)
    (isReceptacle toilet_1)
    (isReceptacle toiletpaperhanger_1)
    (isReceptacle towelholder_1)
    (isSink sinkbasin_1)
    (isSink sinkbasin_2)
    (openable cabinet_1)
    (openable cabinet_2)
    (openable cabinet_3)
    (openable cabinet_4)
    (opened cabinet_1)
  )
  (:goal (exists (?t - spraybottle ?r - cabinet) (inReceptacle ?t ?r)))
)
