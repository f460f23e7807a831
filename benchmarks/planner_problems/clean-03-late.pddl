; json_2.1.1/train/pick_clean_then_place_in_recep-Kettle-None-Cabinet-18/trial_T20190907_165938_067897/game.tw-pddl, late: 80% of receptacles seen
(define (problem clean-03-late)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    cabinet_1 cabinet_10 cabinet_11 cabinet_12 cabinet_13 cabinet_14 cabinet_15 cabinet_16 cabinet_2 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 cabinet_9 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 countertop_2 - countertop
    cup_1 - cup
    diningtable_1 - diningtable
    dishsponge_1 - dishsponge
    drawer_1 drawer_2 drawer_3 drawer_4 drawer_5 - drawer
    egg_1 - egg
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    kettle_unseen1 - kettle
    knife_1 - knife
    microwave_1 - microwave
    pan_2 - pan
    peppershaker_1 peppershaker_2 - peppershaker
    pot_2 - pot
    potato_1 potato_2 - potato
    safe_1 - safe
    saltshaker_1 - saltshaker
    sinkbasin_1 - sinkbasin
    soapbottle_2 - soapbottle
    spatula_1 - spatula
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
    tomato_1 - tomato
  )
  (:init
    (atReceptacleLocation cabinet_8)
    (handEmpty)
    (inReceptacle cup_1 microwave_1)
    (inReceptacle dishsponge_1 cabinet_6)
    (inReceptacle egg_1 fridge_1)
    (inReceptacle kettle_unseen1 cabinet_10)
    (inReceptacle knife_1 drawer_2)
    (inReceptacle pan_2 cabinet_16)
    (inReceptacle peppershaker_1 cabinet_6)
    (inReceptacle peppershaker_2 countertop_1)
    (inReceptacle pot_2 stoveburner_2)
    (inReceptacle potato_1 fridge_1)
    (inReceptacle potato_2 fridge_1)
    (inReceptacle saltshaker_1 cabinet_16)
    (inReceptacle soapbottle_2 cabinet_5)
    (inReceptacle spatula_1 drawer_3)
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
    (isReceptacle drawer_4)
    (isReceptacle drawer_5)
    (isReceptacle fridge_1)
    (isReceptacle garbagecan_1)
    (isReceptacle microwave_1)
    (isReceptacle safe_1)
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
    (openable cabinet_2)
    (openable cabinet_3)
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
    (openable safe_1)
    (opened cabinet_1)
    (opened cabinet_11)
    (opened cabinet_12)
    (opened cabinet_13)
    (opened cabinet_15)
    (opened cabinet_16)
    (opened cabinet_2)
    (opened cabinet_3)
    (opened cabinet_7)
    (opened cabinet_8)
    (opened cabinet_9)
    (opened drawer_1)
    (opened drawer_2)
    (opened drawer_3)
    (opened drawer_4)
    (opened fridge_1)
    (opened microwave_1)
    (opened safe_1)
  )
  (:goal (exists (?t - kettle ?r - cabinet) (and (inReceptacle ?t ?r) (isClean ?t))))
)
