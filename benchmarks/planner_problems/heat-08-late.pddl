; json_2.1.1/train/pick_heat_then_place_in_recep-Tomato-None-CounterTop-20/trial_T20190909_041057_839855/game.tw-pddl, late: 80% of receptacles seen
(define (problem heat-08-late)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    apple_1 - apple
    bowl_2 bowl_3 - bowl
    bread_1 bread_2 - bread
    butterknife_1 butterknife_2 - butterknife
    cabinet_1 cabinet_10 cabinet_11 cabinet_12 cabinet_13 cabinet_2 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 cabinet_9 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 - countertop
    cup_1 - cup
    diningtable_1 - diningtable
    dishsponge_2 dishsponge_3 - dishsponge
    drawer_1 - drawer
    egg_1 egg_2 - egg
    fork_1 fork_2 - fork
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    knife_1 knife_2 - knife
    ladle_1 ladle_2 - ladle
    lettuce_1 lettuce_2 - lettuce
    microwave_1 - microwave
    mug_1 mug_2 mug_3 - mug
    pan_1 - pan
    peppershaker_1 peppershaker_2 - peppershaker
    plate_1 - plate
    pot_1 pot_2 - pot
    potato_1 potato_2 - potato
    saltshaker_1 saltshaker_2 saltshaker_3 - saltshaker
    shelf_1 shelf_2 shelf_3 - shelf
    sinkbasin_1 - sinkbasin
    soapbottle_1 soapbottle_2 - soapbottle
    spatula_1 - spatula
    spoon_1 spoon_2 spoon_3 - spoon
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
    tomato_1 tomato_2 - tomato
    winebottle_1 - winebottle
  )
  (:init
    (atReceptacleLocation shelf_3)
    (handEmpty)
    (inReceptacle apple_1 countertop_1)
    (inReceptacle bowl_2 diningtable_1)
    (inReceptacle bowl_3 diningtable_1)
    (inReceptacle bread_1 countertop_1)
    (inReceptacle bread_2 diningtable_1)
    (inReceptacle butterknife_1 diningtable_1)
    (inReceptacle butterknife_2 diningtable_1)
    (inReceptacle cup_1 cabinet_4)
    (inReceptacle dishsponge_2 countertop_1)
    (inReceptacle dishsponge_3 sinkbasin_1)
    (inReceptacle egg_1 sinkbasin_1)
    (inReceptacle egg_2 diningtable_1)
    (inReceptacle fork_1 diningtable_1)
    (inReceptacle fork_2 sinkbasin_1)
    (inReceptacle knife_1 countertop_1)
    (inReceptacle knife_2 countertop_1)
    (inReceptacle ladle_1 countertop_1)
    (inReceptacle ladle_2 diningtable_1)
    (inReceptacle lettuce_1 countertop_1)
    (inReceptacle lettuce_2 fridge_1)
    (inReceptacle mug_1 countertop_1)
    (inReceptacle mug_2 coffeemachine_1)
    (inReceptacle mug_3 diningtable_1)
    (inReceptacle pan_1 countertop_1)
    (inReceptacle peppershaker_1 cabinet_4)
    (inReceptacle peppershaker_2 diningtable_1)
    (inReceptacle plate_1 shelf_2)
    (inReceptacle pot_1 stoveburner_3)
    (inReceptacle pot_2 diningtable_1)
    (inReceptacle potato_1 garbagecan_1)
    (inReceptacle potato_2 countertop_1)
    (inReceptacle saltshaker_1 cabinet_5)
    (inReceptacle saltshaker_2 diningtable_1)
    (inReceptacle saltshaker_3 diningtable_1)
    (inReceptacle soapbottle_1 countertop_1)
    (inReceptacle soapbottle_2 diningtable_1)
    (inReceptacle spatula_1 countertop_1)
    (inReceptacle spoon_1 diningtable_1)
    (inReceptacle spoon_2 diningtable_1)
    (inReceptacle spoon_3 diningtable_1)
    (inReceptacle tomato_1 diningtable_1)
    (inReceptacle tomato_2 diningtable_1)
    (inReceptacle winebottle_1 garbagecan_1)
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
    (isReceptacle diningtable_1)
    (isReceptacle drawer_1)
    (isReceptacle fridge_1)
    (isReceptacle garbagecan_1)
    (isReceptacle microwave_1)
    (isReceptacle shelf_1)
    (isReceptacle shelf_2)
    (isReceptacle shelf_3)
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
    (openable cabinet_2)
    (openable cabinet_3)
    (openable cabinet_4)
    (openable cabinet_5)
    (openable cabinet_6)
    (openable cabinet_7)
    (openable cabinet_9)
    (openable fridge_1)
    (openable microwave_1)
    (opened cabinet_10)
    (opened cabinet_12)
    (opened cabinet_2)
    (opened cabinet_4)
    (opened cabinet_5)
    (opened cabinet_6)
    (opened cabinet_9)
    (opened fridge_1)
    (opened microwave_1)
  )
  (:goal (exists (?t - tomato ?r - countertop) (and (inReceptacle ?t ?r) (isHot ?t))))
)
