; json_2.1.1/train/pick_cool_then_place_in_recep-Mug-None-Cabinet-22/trial_T20190908_144232_130522/game.tw-pddl, holding: 50% of receptacles seen
(define (problem cool-04-holding)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    apple_1 apple_2 - apple
    bread_1 - bread
    butterknife_1 - butterknife
    cabinet_1 cabinet_10 cabinet_11 cabinet_12 cabinet_13 cabinet_14 cabinet_15 cabinet_16 cabinet_17 cabinet_18 cabinet_19 cabinet_2 cabinet_20 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 cabinet_9 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 countertop_2 countertop_3 - countertop
    creditcard_1 - creditcard
    cup_1 - cup
    dishsponge_1 - dishsponge
    drawer_1 drawer_2 drawer_3 - drawer
    egg_2 - egg
    fork_2 fork_3 - fork
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    kettle_1 kettle_2 - kettle
    knife_1 knife_2 - knife
    microwave_1 - microwave
    mug_unseen1 - mug
    pan_1 - pan
    peppershaker_2 - peppershaker
    plate_3 - plate
    potato_1 - potato
    saltshaker_1 - saltshaker
    sinkbasin_1 - sinkbasin
    spoon_1 spoon_2 spoon_3 - spoon
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
  )
  (:init
    (atReceptacleLocation countertop_3)
    (holds mug_unseen1)
    (inReceptacle apple_1 microwave_1)
    (inReceptacle apple_2 microwave_1)
    (inReceptacle bread_1 countertop_2)
    (inReceptacle butterknife_1 countertop_2)
    (inReceptacle creditcard_1 countertop_2)
    (inReceptacle cup_1 sinkbasin_1)
    (inReceptacle dishsponge_1 sinkbasin_1)
    (inReceptacle egg_2 sinkbasin_1)
    (inReceptacle fork_2 countertop_2)
    (inReceptacle fork_3 countertop_2)
    (inReceptacle kettle_1 sinkbasin_1)
    (inReceptacle kettle_2 countertop_2)
    (inReceptacle knife_1 drawer_2)
    (inReceptacle knife_2 countertop_2)
    (inReceptacle pan_1 countertop_2)
    (inReceptacle peppershaker_2 cabinet_5)
    (inReceptacle plate_3 cabinet_16)
    (inReceptacle potato_1 countertop_2)
    (inReceptacle saltshaker_1 countertop_2)
    (inReceptacle spoon_1 drawer_2)
    (inReceptacle spoon_2 drawer_2)
    (inReceptacle spoon_3 countertop_2)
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
    (isReceptacle countertop_3)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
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
    (openable cabinet_19)
    (openable cabinet_2)
    (openable cabinet_20)
    (openable cabinet_3)
    (openable cabinet_4)
    (openable cabinet_5)
    (openable cabinet_6)
    (openable cabinet_7)
    (openable cabinet_8)
    (openable cabinet_9)
    (openable drawer_1)
    (openable drawer_2)
    (openable fridge_1)
    (openable microwave_1)
    (opened cabinet_1)
    (opened cabinet_11)
    (opened cabinet_14)
    (opened cabinet_16)
    (opened cabinet_17)
    (opened cabinet_19)
    (opened cabinet_5)
    (opened cabinet_6)
    (opened cabinet_8)
    (opened cabinet_9)
    (opened drawer_2)
    (opened microwave_1)
  )
  (:goal (exists (?t - mug ?r - cabinet) (and (inReceptacle ?t ?r) (isCool ?t))))
)
