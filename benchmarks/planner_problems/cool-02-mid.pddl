; json_2.1.1/train/pick_cool_then_place_in_recep-Bread-None-DiningTable-15/trial_T20190908_181414_686376/game.tw-pddl, mid: 50% of receptacles seen
(define (problem cool-02-mid)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bowl_1 bowl_2 bowl_3 - bowl
    bread_2 bread_3 - bread
    butterknife_1 butterknife_2 - butterknife
    cabinet_1 cabinet_10 cabinet_11 cabinet_2 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 cabinet_9 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 countertop_2 - countertop
    cup_1 cup_2 - cup
    diningtable_1 - diningtable
    drawer_1 drawer_2 drawer_3 - drawer
    egg_1 - egg
    fork_3 - fork
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    kettle_2 - kettle
    lettuce_1 lettuce_2 lettuce_3 - lettuce
    microwave_1 - microwave
    mug_1 mug_2 mug_3 - mug
    pan_1 - pan
    peppershaker_2 - peppershaker
    plate_1 - plate
    pot_2 - pot
    potato_1 potato_2 potato_3 - potato
    saltshaker_3 - saltshaker
    sinkbasin_1 - sinkbasin
    soapbottle_2 soapbottle_3 - soapbottle
    spatula_2 spatula_3 - spatula
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
    tomato_1 tomato_2 tomato_3 - tomato
    winebottle_1 - winebottle
  )
  (:init
    (atReceptacleLocation stoveburner_4)
    (handEmpty)
    (inReceptacle bowl_1 countertop_1)
    (inReceptacle bowl_2 cabinet_8)
    (inReceptacle bowl_3 diningtable_1)
    (inReceptacle bread_2 countertop_1)
    (inReceptacle bread_3 garbagecan_1)
    (inReceptacle butterknife_1 countertop_1)
    (inReceptacle butterknife_2 countertop_1)
    (inReceptacle cup_1 countertop_1)
    (inReceptacle cup_2 diningtable_1)
    (inReceptacle egg_1 diningtable_1)
    (inReceptacle fork_3 countertop_1)
    (inReceptacle kettle_2 stoveburner_4)
    (inReceptacle lettuce_1 countertop_1)
    (inReceptacle lettuce_2 diningtable_1)
    (inReceptacle lettuce_3 diningtable_1)
    (inReceptacle mug_1 cabinet_7)
    (inReceptacle mug_2 diningtable_1)
    (inReceptacle mug_3 fridge_1)
    (inReceptacle pan_1 countertop_1)
    (inReceptacle peppershaker_2 countertop_1)
    (inReceptacle plate_1 fridge_1)
    (inReceptacle pot_2 stoveburner_4)
    (inReceptacle potato_1 diningtable_1)
    (inReceptacle potato_2 diningtable_1)
    (inReceptacle potato_3 fridge_1)
    (inReceptacle saltshaker_3 diningtable_1)
    (inReceptacle soapbottle_2 diningtable_1)
    (inReceptacle soapbottle_3 diningtable_1)
    (inReceptacle spatula_2 diningtable_1)
    (inReceptacle spatula_3 diningtable_1)
    (inReceptacle tomato_1 diningtable_1)
    (inReceptacle tomato_2 fridge_1)
    (inReceptacle tomato_3 fridge_1)
    (inReceptacle winebottle_1 countertop_1)
    (isFridge fridge_1)
    (isMicrowave microwave_1)
    (isReceptacle cabinet_1)
    (isReceptacle cabinet_10)
    (isReceptacle cabinet_11)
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
    (isReceptacle diningtable_1)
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
    (openable cabinet_11)
    (openable cabinet_2)
    (openable cabinet_3)
    (openable cabinet_4)
    (openable cabinet_5)
    (openable cabinet_7)
    (openable cabinet_8)
    (openable cabinet_9)
    (openable drawer_1)
    (openable drawer_2)
    (openable drawer_3)
    (openable fridge_1)
    (openable microwave_1)
    (opened cabinet_2)
    (opened cabinet_3)
    (opened cabinet_4)
    (opened cabinet_7)
    (opened cabinet_8)
    (opened cabinet_9)
    (opened drawer_1)
    (opened fridge_1)
  )
  (:goal (exists (?t - bread ?r - diningtable) (and (inReceptacle ?t ?r) (isCool ?t))))
)
