; json_2.1.1/train/pick_heat_then_place_in_recep-Apple-None-DiningTable-24/trial_T20190908_233423_925879/game.tw-pddl, microwaves removed from the scene
(define (problem unsolvable-no-microwave)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    apple_1 - apple
    bowl_1 - bowl
    bread_1 - bread
    butterknife_1 - butterknife
    cabinet_1 cabinet_10 cabinet_11 cabinet_12 cabinet_13 cabinet_14 cabinet_15 cabinet_16 cabinet_17 cabinet_18 cabinet_19 cabinet_2 cabinet_20 cabinet_21 cabinet_22 cabinet_23 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 cabinet_9 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 countertop_2 countertop_3 - countertop
    cup_1 - cup
    diningtable_1 - diningtable
    dishsponge_1 dishsponge_2 - dishsponge
    drawer_1 drawer_2 drawer_3 drawer_4 - drawer
    egg_1 egg_2 - egg
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    knife_1 - knife
    lettuce_1 - lettuce
    papertowelroll_1 - papertowelroll
    plate_3 - plate
    sinkbasin_1 - sinkbasin
    spoon_1 - spoon
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
  )
  (:init
    (atReceptacleLocation countertop_1)
    (handEmpty)
    (inReceptacle apple_1 fridge_1)
    (inReceptacle bowl_1 fridge_1)
    (inReceptacle bread_1 countertop_1)
    (inReceptacle butterknife_1 countertop_1)
    (inReceptacle cup_1 fridge_1)
    (inReceptacle dishsponge_1 countertop_1)
    (inReceptacle dishsponge_2 sinkbasin_1)
    (inReceptacle egg_1 countertop_2)
    (inReceptacle egg_2 fridge_1)
    (inReceptacle knife_1 countertop_2)
    (inReceptacle lettuce_1 fridge_1)
    (inReceptacle papertowelroll_1 countertop_2)
    (inReceptacle plate_3 cabinet_19)
    (inReceptacle spoon_1 drawer_4)
    (isFridge fridge_1)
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
    (isReceptacle cabinet_21)
    (isReceptacle cabinet_22)
    (isReceptacle cabinet_23)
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
    (isReceptacle diningtable_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle drawer_4)
    (isReceptacle fridge_1)
    (isReceptacle garbagecan_1)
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
    (openable cabinet_17)
    (openable cabinet_18)
    (openable cabinet_19)
    (openable cabinet_2)
    (openable cabinet_20)
    (openable cabinet_21)
    (openable cabinet_22)
    (openable cabinet_23)
    (openable cabinet_4)
    (openable cabinet_5)
    (openable cabinet_6)
    (openable cabinet_7)
    (openable cabinet_8)
    (openable cabinet_9)
    (openable drawer_1)
    (openable drawer_2)
    (openable drawer_3)
    (openable fridge_1)
    (opened cabinet_1)
    (opened cabinet_12)
    (opened cabinet_13)
    (opened cabinet_14)
    (opened cabinet_15)
    (opened cabinet_18)
    (opened cabinet_19)
    (opened cabinet_20)
    (opened cabinet_7)
    (opened cabinet_9)
    (opened fridge_1)
  )
  (:goal (exists (?t - apple ?r - diningtable) (and (inReceptacle ?t ?r) (isHot ?t))))
)
