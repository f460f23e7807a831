; json_2.1.1/train/pick_cool_then_place_in_recep-Potato-None-Microwave-25/trial_T20190910_225453_476809/game.tw-pddl, late: 80% of receptacles seen
(define (problem cool-08-late)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    apple_1 apple_2 - apple
    bowl_1 bowl_2 - bowl
    bread_1 - bread
    butterknife_1 butterknife_2 - butterknife
    cabinet_1 cabinet_10 cabinet_11 cabinet_12 cabinet_13 cabinet_2 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 cabinet_9 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 - countertop
    cup_1 cup_2 - cup
    dishsponge_1 dishsponge_2 dishsponge_3 - dishsponge
    drawer_1 drawer_2 drawer_3 drawer_4 drawer_5 - drawer
    egg_1 egg_2 egg_3 - egg
    fork_1 fork_2 fork_3 - fork
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    knife_1 - knife
    ladle_1 - ladle
    lettuce_1 lettuce_2 - lettuce
    microwave_1 - microwave
    mug_1 mug_2 mug_3 - mug
    pan_1 - pan
    peppershaker_1 peppershaker_2 - peppershaker
    plate_1 plate_3 - plate
    pot_1 - pot
    potato_1 potato_2 potato_3 - potato
    sinkbasin_1 - sinkbasin
    soapbottle_1 - soapbottle
    spatula_1 - spatula
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
    tomato_1 tomato_2 tomato_3 - tomato
  )
  (:init
    (atReceptacleLocation cabinet_6)
    (handEmpty)
    (inReceptacle apple_1 fridge_1)
    (inReceptacle apple_2 garbagecan_1)
    (inReceptacle bowl_1 cabinet_6)
    (inReceptacle bowl_2 cabinet_9)
    (inReceptacle bread_1 countertop_1)
    (inReceptacle butterknife_1 countertop_1)
    (inReceptacle butterknife_2 countertop_1)
    (inReceptacle cup_1 fridge_1)
    (inReceptacle cup_2 countertop_1)
    (inReceptacle dishsponge_1 countertop_1)
    (inReceptacle dishsponge_2 countertop_1)
    (inReceptacle dishsponge_3 drawer_3)
    (inReceptacle egg_1 microwave_1)
    (inReceptacle egg_2 countertop_1)
    (inReceptacle egg_3 countertop_1)
    (inReceptacle fork_1 countertop_1)
    (inReceptacle fork_2 drawer_5)
    (inReceptacle fork_3 drawer_5)
    (inReceptacle knife_1 countertop_1)
    (inReceptacle ladle_1 drawer_5)
    (inReceptacle lettuce_1 fridge_1)
    (inReceptacle lettuce_2 sinkbasin_1)
    (inReceptacle mug_1 microwave_1)
    (inReceptacle mug_2 countertop_1)
    (inReceptacle mug_3 countertop_1)
    (inReceptacle pan_1 stoveburner_3)
    (inReceptacle peppershaker_1 cabinet_8)
    (inReceptacle peppershaker_2 countertop_1)
    (inReceptacle plate_1 cabinet_3)
    (inReceptacle plate_3 cabinet_8)
    (inReceptacle pot_1 stoveburner_2)
    (inReceptacle potato_1 microwave_1)
    (inReceptacle potato_2 countertop_1)
    (inReceptacle potato_3 sinkbasin_1)
    (inReceptacle soapbottle_1 countertop_1)
    (inReceptacle spatula_1 countertop_1)
    (inReceptacle tomato_1 fridge_1)
    (inReceptacle tomato_2 countertop_1)
    (inReceptacle tomato_3 garbagecan_1)
    (isFridge fridge_1)
    (isMicrowave microwave_1)
    (isReceptacle cabinet_1)
    (isReceptacle cabinet_10)
    (isReceptacle cabinet_11)
    (isReceptacle cabinet_12)
    (isReceptacle cabinet_13)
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
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle drawer_4)
    (isReceptacle drawer_5)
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
    (openable cabinet_2)
    (openable cabinet_3)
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
    (openable fridge_1)
    (openable microwave_1)
    (opened cabinet_1)
    (opened cabinet_2)
    (opened cabinet_3)
    (opened cabinet_5)
    (opened cabinet_6)
    (opened cabinet_7)
    (opened cabinet_8)
    (opened cabinet_9)
    (opened drawer_3)
    (opened drawer_4)
    (opened drawer_5)
    (opened fridge_1)
    (opened microwave_1)
  )
  (:goal (exists (?t - potato ?r - microwave) (and (inReceptacle ?t ?r) (isCool ?t))))
)
