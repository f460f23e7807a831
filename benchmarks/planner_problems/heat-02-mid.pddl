; json_2.1.1/train/pick_heat_then_place_in_recep-Cup-None-CounterTop-17/trial_T20190908_131013_005229/game.tw-pddl, mid: 50% of receptacles seen
(define (problem heat-02-mid)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bowl_2 - bowl
    cabinet_1 cabinet_10 cabinet_11 cabinet_12 cabinet_13 cabinet_14 cabinet_15 cabinet_16 cabinet_17 cabinet_18 cabinet_19 cabinet_2 cabinet_20 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 cabinet_9 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 countertop_2 - countertop
    cup_unseen1 - cup
    diningtable_1 diningtable_2 - diningtable
    dishsponge_2 - dishsponge
    drawer_1 drawer_2 drawer_3 drawer_4 drawer_5 drawer_6 - drawer
    egg_2 - egg
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    kettle_1 - kettle
    microwave_1 - microwave
    pan_1 - pan
    pot_1 - pot
    potato_2 - potato
    saltshaker_3 - saltshaker
    sinkbasin_1 - sinkbasin
    spatula_2 - spatula
    spraybottle_3 - spraybottle
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
  )
  (:init
    (atReceptacleLocation cabinet_16)
    (handEmpty)
    (inReceptacle bowl_2 cabinet_17)
    (inReceptacle cup_unseen1 cabinet_5)
    (inReceptacle dishsponge_2 sinkbasin_1)
    (inReceptacle egg_2 sinkbasin_1)
    (inReceptacle kettle_1 stoveburner_1)
    (inReceptacle pan_1 stoveburner_3)
    (inReceptacle pot_1 stoveburner_2)
    (inReceptacle potato_2 sinkbasin_1)
    (inReceptacle saltshaker_3 cabinet_12)
    (inReceptacle spatula_2 sinkbasin_1)
    (inReceptacle spraybottle_3 cabinet_16)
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
    (isReceptacle cabinet_19)
    (isReceptacle cabinet_2)
    (isReceptacle cabinet_20)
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
    (isReceptacle diningtable_1)
    (isReceptacle diningtable_2)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle drawer_4)
    (isReceptacle drawer_5)
    (isReceptacle drawer_6)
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
    (openable cabinet_10)
    (openable cabinet_13)
    (openable cabinet_15)
    (openable cabinet_17)
    (openable cabinet_20)
    (openable cabinet_5)
    (openable cabinet_6)
    (openable cabinet_8)
    (openable cabinet_9)
    (openable fridge_1)
    (openable microwave_1)
    (opened cabinet_13)
    (opened cabinet_17)
    (opened cabinet_20)
    (opened microwave_1)
  )
  (:goal (exists (?t - cup ?r - countertop) (and (inReceptacle ?t ?r) (isHot ?t))))
)
