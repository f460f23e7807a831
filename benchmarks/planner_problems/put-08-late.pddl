; json_2.1.1/train/pick_and_place_simple-ToiletPaper-None-Drawer-410/trial_T20190908_162056_552400/game.tw-pddl, late: 80% of receptacles seen
(define (problem put-08-late)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bathtubbasin_1 - bathtubbasin
    candle_1 candle_2 - candle
    cloth_1 - cloth
    countertop_1 - countertop
    drawer_1 drawer_2 drawer_3 drawer_4 drawer_5 drawer_6 - drawer
    garbagecan_1 - garbagecan
    handtowel_1 - handtowel
    handtowelholder_1 handtowelholder_2 - handtowelholder
    sinkbasin_1 sinkbasin_2 - sinkbasin
    soapbar_1 - soapbar
    soapbottle_1 soapbottle_2 - soapbottle
    spraybottle_1 spraybottle_2 - spraybottle
    toilet_1 - toilet
    toiletpaper_1 toiletpaper_2 - toiletpaper
    toiletpaperhanger_1 - toiletpaperhanger
    towel_1 - towel
    towelholder_1 towelholder_2 - towelholder
  )
  (:init
    (atReceptacleLocation garbagecan_1)
    (handEmpty)
    (inReceptacle candle_1 countertop_1)
    (inReceptacle candle_2 toilet_1)
    (inReceptacle cloth_1 countertop_1)
    (inReceptacle handtowel_1 handtowelholder_1)
    (inReceptacle soapbar_1 drawer_6)
    (inReceptacle soapbottle_1 garbagecan_1)
    (inReceptacle soapbottle_2 toilet_1)
    (inReceptacle spraybottle_1 toilet_1)
    (inReceptacle spraybottle_2 garbagecan_1)
    (inReceptacle toiletpaper_1 countertop_1)
    (inReceptacle toiletpaper_2 countertop_1)
    (inReceptacle towel_1 towelholder_2)
    (isReceptacle bathtubbasin_1)
    (isReceptacle countertop_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle drawer_4)
    (isReceptacle drawer_5)
    (isReceptacle drawer_6)
    (isReceptacle garbagecan_1)
    (isReceptacle handtowelholder_1)
    (isReceptacle handtowelholder_2)
    (isReceptacle sinkbasin_1)
    (isReceptacle sinkbasin_2)
    (isReceptacle toilet_1)
    (isReceptacle toiletpaperhanger_1)
    (isReceptacle towelholder_1)
    (isReceptacle towelholder_2)
    (isSink sinkbasin_1)
    (isSink sinkbasin_2)
    (openable drawer_1)
    (openable drawer_2)
    (openable drawer_3)
    (openable drawer_4)
    (openable drawer_5)
    (openable drawer_6)
    (opened drawer_1)
    (opened drawer_2)
    (opened drawer_3)
    (opened drawer_4)
    (opened drawer_5)
    (opened drawer_6)
  )
  (:goal (exists (?t - toiletpaper ?r - drawer) (inReceptacle ?t ?r)))
)
