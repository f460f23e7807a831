; json_2.1.1/train/pick_clean_then_place_in_recep-SoapBar-None-Cart-430/trial_T20190907_075716_990340/game.tw-pddl, mid: 50% of receptacles seen
(define (problem clean-07-mid)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bathtubbasin_1 - bathtubbasin
    candle_1 - candle
    cart_1 - cart
    countertop_1 - countertop
    drawer_1 drawer_2 drawer_3 drawer_4 - drawer
    garbagecan_1 - garbagecan
    handtowel_1 - handtowel
    handtowelholder_1 - handtowelholder
    shelf_1 - shelf
    sinkbasin_1 - sinkbasin
    soapbar_unseen1 - soapbar
    spraybottle_2 spraybottle_3 - spraybottle
    toilet_1 - toilet
    toiletpaperhanger_1 - toiletpaperhanger
    towelholder_1 - towelholder
  )
  (:init
    (atReceptacleLocation sinkbasin_1)
    (handEmpty)
    (inReceptacle candle_1 cart_1)
    (inReceptacle handtowel_1 handtowelholder_1)
    (inReceptacle soapbar_unseen1 toiletpaperhanger_1)
    (inReceptacle spraybottle_2 cart_1)
    (inReceptacle spraybottle_3 cart_1)
    (isReceptacle bathtubbasin_1)
    (isReceptacle cart_1)
    (isReceptacle countertop_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle drawer_4)
    (isReceptacle garbagecan_1)
    (isReceptacle handtowelholder_1)
    (isReceptacle shelf_1)
    (isReceptacle sinkbasin_1)
    (isReceptacle toilet_1)
    (isReceptacle toiletpaperhanger_1)
    (isReceptacle towelholder_1)
    (isSink sinkbasin_1)
    (openable drawer_1)
    (openable drawer_2)
    (openable drawer_3)
    (openable drawer_4)
    (opened drawer_1)
    (opened drawer_3)
    (opened drawer_4)
  )
  (:goal (exists (?t - soapbar ?r - cart) (and (inReceptacle ?t ?r) (isClean ?t))))
)
