; json_2.1.1/train/pick_clean_then_place_in_recep-ButterKnife-None-Drawer-8/trial_T20190909_124447_939888/game.tw-pddl, early: 25% of receptacles seen
(define (problem clean-01-early)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    apple_1 - apple
    bowl_1 - bowl
    butterknife_unseen1 - butterknife
    cabinet_1 cabinet_10 cabinet_11 cabinet_12 cabinet_13 cabinet_14 cabinet_15 cabinet_16 cabinet_17 cabinet_18 cabinet_2 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 cabinet_9 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 countertop_2 countertop_3 countertop_4 - countertop
    cup_1 cup_2 - cup
    drawer_1 drawer_2 drawer_3 drawer_4 drawer_5 drawer_6 drawer_7 - drawer
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    glassbottle_1 - glassbottle
    ladle_2 - ladle
    lettuce_1 - lettuce
    microwave_1 - microwave
    pot_2 pot_3 - pot
    saltshaker_2 - saltshaker
    sinkbasin_1 - sinkbasin
    soapbottle_3 - soapbottle
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
    tomato_1 - tomato
  )
  (:init
    (atReceptacleLocation coffeemachine_1)
    (handEmpty)
    (inReceptacle apple_1 fridge_1)
    (inReceptacle bowl_1 cabinet_3)
    (inReceptacle butterknife_unseen1 microwave_1)
    (inReceptacle cup_1 fridge_1)
    (inReceptacle cup_2 cabinet_18)
    (inReceptacle glassbottle_1 fridge_1)
    (inReceptacle ladle_2 cabinet_18)
    (inReceptacle lettuce_1 fridge_1)
    (inReceptacle pot_2 cabinet_4)
    (inReceptacle pot_3 cabinet_13)
    (inReceptacle saltshaker_2 cabinet_13)
    (inReceptacle soapbottle_3 cabinet_10)
    (inReceptacle tomato_1 fridge_1)
    (isFridge fridge_1)
    (isMicrowave microwave_1)
    (isReceptacle cabinet_1)
    (isReceptacle cabinet_10)
    (isReceptacle cabinet_11)
    (isReceptacle cabinet_12)
    (isReceptacle cabinet_13)
    (isReceptacle cabinet_14)
    (isReceptacle cabinet_15)
    (isReceptacle cabinet_16)
    (isReceptacle cabinet_17)
    (isReceptacle cabinet_18)
    (isReceptacle cabinet_2)
    (isReceptacle cabinet_3)
    (isReceptacle cabinet_4)
    (isReceptacle cabinet_5)
    (isReceptacle cabinet_6)
    (isReceptacle cabinet_7)
    (isReceptacle cabinet_8)
    (isReceptacle cabinet_9)
    (isReceptacle coffeemachine_1)
    (isReceptacle countertop_1)
    (isReceptacle countertop_2)
    (isReceptacle countertop_3)
    (isReceptacle countertop_4)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle drawer_4)
    (isReceptacle drawer_5)
    (isReceptacle drawer_6)
    (isReceptacle drawer_7)
    (isReceptacle fridge_1)
    (isReceptacle garbagecan_1)
    (isReceptacle microwave_1)
    (isReceptacle sinkbasin_1)
    (isReceptacle stoveburner_1)
    (isReceptacle stoveburner_2)
    (isReceptacle stoveburner_3)
    (isReceptacle stoveburner_4)
    (isReceptacle toaster_1)
    (isSink sinkbasin_1)
    (openable cabinet_1)
    (openable cabinet_10)
    (openable cabinet_11)
    (openable cabinet_12)
    (openable cabinet_13)
    (openable cabinet_14)
    (openable cabinet_15)
    (openable cabinet_16)
    (openable cabinet_17)
    (openable cabinet_18)
    (openable cabinet_2)
    (openable cabinet_3)
    (openable cabinet_4)
    (openable cabinet_5)
    (openable cabinet_6)
    (openable cabinet_7)
    (openable cabinet_8)
    (openable cabinet_9)
    (openable drawer_1)
    (openable drawer_2)
    (openable drawer_3)
    (openable drawer_4)
    (openable drawer_5)
    (openable drawer_6)
    (openable drawer_7)
    (openable fridge_1)
    (openable microwave_1)
    (opened cabinet_10)
    (opened cabinet_13)
    (opened cabinet_18)
    (opened cabinet_3)
    (opened cabinet_4)
    (opened drawer_4)
    (opened drawer_6)
    (opened fridge_1)
  )
  (:goal (exists (?t - butterknife ?r - drawer) (and (inReceptacle ?t ?r) (isClean ?t))))
)
