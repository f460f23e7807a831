; json_2.1.1/train/pick_two_obj_and_place-Glassbottle-None-Fridge-1/trial_T20190906_210518_664798/game.tw-pddl, late: 80% of receptacles seen
(define (problem puttwo-03-late)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    apple_1 apple_2 apple_3 - apple
    book_1 - book
    bowl_2 - bowl
    bread_1 - bread
    butterknife_1 butterknife_2 - butterknife
    cabinet_1 cabinet_2 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 cabinet_9 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 countertop_2 countertop_3 - countertop
    creditcard_1 - creditcard
    cup_2 - cup
    dishsponge_1 dishsponge_2 - dishsponge
    drawer_1 drawer_2 drawer_3 drawer_4 drawer_5 drawer_6 drawer_7 drawer_8 drawer_9 - drawer
    egg_2 - egg
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    glassbottle_1 glassbottle_2 glassbottle_3 - glassbottle
    kettle_2 - kettle
    lettuce_1 lettuce_2 - lettuce
    microwave_1 - microwave
    mug_1 - mug
    papertowelroll_1 - papertowelroll
    peppershaker_1 peppershaker_2 - peppershaker
    plate_1 plate_2 - plate
    pot_1 - pot
    potato_2 - potato
    saltshaker_1 - saltshaker
    shelf_1 shelf_2 shelf_3 - shelf
    sinkbasin_1 - sinkbasin
    soapbottle_1 soapbottle_2 - soapbottle
    spatula_1 - spatula
    spoon_2 spoon_3 - spoon
    statue_1 statue_2 - statue
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
    tomato_1 tomato_2 tomato_3 - tomato
    vase_1 vase_2 - vase
    winebottle_1 winebottle_2 winebottle_3 - winebottle
  )
  (:init
    (atReceptacleLocation drawer_6)
    (handEmpty)
    (inReceptacle apple_1 countertop_1)
    (inReceptacle apple_2 fridge_1)
    (inReceptacle apple_3 fridge_1)
    (inReceptacle book_1 countertop_3)
    (inReceptacle bowl_2 countertop_3)
    (inReceptacle bread_1 countertop_3)
    (inReceptacle butterknife_1 countertop_3)
    (inReceptacle butterknife_2 countertop_3)
    (inReceptacle creditcard_1 drawer_9)
    (inReceptacle cup_2 microwave_1)
    (inReceptacle dishsponge_1 garbagecan_1)
    (inReceptacle dishsponge_2 drawer_8)
    (inReceptacle egg_2 microwave_1)
    (inReceptacle glassbottle_1 countertop_1)
    (inReceptacle glassbottle_2 countertop_1)
    (inReceptacle glassbottle_3 cabinet_7)
    (inReceptacle kettle_2 stoveburner_2)
    (inReceptacle lettuce_1 fridge_1)
    (inReceptacle lettuce_2 countertop_3)
    (inReceptacle mug_1 microwave_1)
    (inReceptacle papertowelroll_1 shelf_1)
    (inReceptacle peppershaker_1 countertop_1)
    (inReceptacle peppershaker_2 cabinet_7)
    (inReceptacle plate_1 countertop_3)
    (inReceptacle plate_2 fridge_1)
    (inReceptacle pot_1 countertop_3)
    (inReceptacle potato_2 microwave_1)
    (inReceptacle saltshaker_1 shelf_2)
    (inReceptacle soapbottle_1 garbagecan_1)
    (inReceptacle soapbottle_2 cabinet_7)
    (inReceptacle spatula_1 countertop_3)
    (inReceptacle spoon_2 drawer_9)
    (inReceptacle spoon_3 countertop_3)
    (inReceptacle statue_1 countertop_3)
    (inReceptacle statue_2 countertop_3)
    (inReceptacle tomato_1 countertop_1)
    (inReceptacle tomato_2 countertop_3)
    (inReceptacle tomato_3 fridge_1)
    (inReceptacle vase_1 countertop_1)
    (inReceptacle vase_2 countertop_3)
    (inReceptacle winebottle_1 shelf_1)
    (inReceptacle winebottle_2 garbagecan_1)
    (inReceptacle winebottle_3 cabinet_7)
    (isFridge fridge_1)
    (isMicrowave microwave_1)
    (isReceptacle cabinet_1)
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
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle drawer_4)
    (isReceptacle drawer_5)
    (isReceptacle drawer_6)
    (isReceptacle drawer_7)
    (isReceptacle drawer_8)
    (isReceptacle drawer_9)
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
    (openable drawer_6)
    (openable drawer_7)
    (openable drawer_9)
    (openable fridge_1)
    (openable microwave_1)
    (opened cabinet_1)
    (opened cabinet_2)
    (opened cabinet_3)
    (opened cabinet_7)
    (opened cabinet_8)
    (opened cabinet_9)
    (opened drawer_1)
    (opened drawer_2)
    (opened drawer_4)
    (opened drawer_5)
    (opened drawer_6)
    (opened drawer_7)
    (opened drawer_9)
    (opened fridge_1)
    (opened microwave_1)
  )
  (:goal (exists (?t1 - glassbottle ?t2 - glassbottle ?r - fridge) (and (inReceptacle ?t1 ?r) (inReceptacle ?t2 ?r) (not (= ?t1 ?t2)))))
)
