; json_2.1.1/train/pick_clean_then_place_in_recep-DishSponge-None-Cabinet-414/trial_T20190909_061502_436342/game.tw-pddl, mid: 50% of receptacles seen
(define (problem clean-02-mid)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bathtubbasin_1 - bathtubbasin
    cabinet_1 cabinet_2 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 cabinet_9 - cabinet
    candle_1 candle_2 - candle
    cloth_1 - cloth
    countertop_1 countertop_2 - countertop
    dishsponge_unseen1 - dishsponge
    drawer_1 - drawer
    garbagecan_1 - garbagecan
    handtowel_1 - handtowel
    handtowelholder_1 - handtowelholder
    papertowelroll_1 - papertowelroll
    sink_1 - sink
    sinkbasin_1 - sinkbasin
    soapbar_2 - soapbar
    soapbottle_1 - soapbottle
    spraybottle_1 spraybottle_2 spraybottle_3 - spraybottle
    toilet_1 - toilet
    toiletpaper_2 - toiletpaper
    toiletpaperhanger_1 - toiletpaperhanger
    towelholder_1 - towelholder
  )
  (:init
    (atReceptacleLocation cabinet_4)
    (handEmpty)
    (inReceptacle candle_1 countertop_2)
    (inReceptacle candle_2 cabinet_1)
    (inReceptacle cloth_1 cabinet_4)
    (inReceptacle dishsponge_unseen1 bathtubbasin_1)
    (inReceptacle handtowel_1 handtowelholder_1)
    (inReceptacle papertowelroll_1 countertop_2)
    (inReceptacle sink_1 countertop_1)
    (inReceptacle soapbar_2 countertop_2)
    (inReceptacle soapbottle_1 cabinet_8)
    (inReceptacle spraybottle_1 countertop_1)
    (inReceptacle spraybottle_2 countertop_1)
    (inReceptacle spraybottle_3 cabinet_5)
    (inReceptacle toiletpaper_2 garbagecan_1)
    (isReceptacle bathtubbasin_1)
    (isReceptacle cabinet_1)
    (isReceptacle cabinet_2)
    (isReceptacle cabinet_3)
    (isReceptacle cabinet_4)
    (isReceptacle cabinet_5)
    (isReceptacle cabinet_6)
    (isReceptacle cabinet_7)
    (isReceptacle cabinet_8)
    (isReceptacle cabinet_9)
    (isReceptacle countertop_1)
    (isReceptacle countertop_2)
    (isReceptacle drawer_1)
    (isReceptacle garbagecan_1)
    (isReceptacle handtowelholder_1)
    (isReceptacle sinkbasin_1)
    (isReceptacle toilet_1)
    (isReceptacle toiletpaperhanger_1)
    (isReceptacle towelholder_1)
    (isSink sinkbasin_1)
    (openable cabinet_1)
    (openable cabinet_2)
    (openable cabinet_3)
    (openable cabinet_4)
    (openable cabinet_5)
    (openable cabinet_6)
    (openable cabinet_7)
    (openable cabinet_8)
    (openable cabinet_9)
    (opened cabinet_1)
    (opened cabinet_4)
    (opened cabinet_5)
    (opened cabinet_8)
    (opened cabinet_9)
  )
  (:goal (exists (?t - dishsponge ?r - cabinet) (and (inReceptacle ?t ?r) (isClean ?t))))
)
