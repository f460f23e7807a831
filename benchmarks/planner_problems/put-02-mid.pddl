; json_2.1.1/train/pick_and_place_simple-Candle-None-Toilet-419/trial_T20190907_194421_014813/game.tw-pddl, mid: 50% of receptacles seen
(define (problem put-02-mid)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bathtubbasin_1 - bathtubbasin
    candle_unseen1 - candle
    drawer_1 drawer_2 - drawer
    garbagecan_1 - garbagecan
    handtowelholder_1 - handtowelholder
    sidetable_1 - sidetable
    sinkbasin_1 - sinkbasin
    soapbar_2 - soapbar
    soapbottle_2 - soapbottle
    spraybottle_1 spraybottle_2 - spraybottle
    tissuebox_1 - tissuebox
    toilet_1 - toilet
    toiletpaperhanger_1 - toiletpaperhanger
    towel_1 - towel
    towelholder_1 - towelholder
  )
  (:init
    (atReceptacleLocation towelholder_1)
    (handEmpty)
    (inReceptacle candle_unseen1 handtowelholder_1)
    (inReceptacle soapbar_2 sidetable_1)
    (inReceptacle soapbottle_2 toilet_1)
    (inReceptacle spraybottle_1 garbagecan_1)
    (inReceptacle spraybottle_2 toilet_1)
    (inReceptacle tissuebox_1 toilet_1)
    (inReceptacle towel_1 towelholder_1)
    (isReceptacle bathtubbasin_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle garbagecan_1)
    (isReceptacle handtowelholder_1)
    (isReceptacle sidetable_1)
    (isReceptacle sinkbasin_1)
    (isReceptacle toilet_1)
    (isReceptacle toiletpaperhanger_1)
    (isReceptacle towelholder_1)
    (isSink sinkbasin_1)
  )
  (:goal (exists (?t - candle ?r - toilet) (inReceptacle ?t ?r)))
)
