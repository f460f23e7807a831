; json_2.1.1/train/pick_heat_then_place_in_recep-Bread-None-CounterTop-15/trial_T20190907_000330_272060/game.tw-pddl, early: 25% of receptacles seen
(define (problem heat-01-early)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    apple_1 - apple
    bread_unseen1 - bread
    butterknife_1 - butterknife
    cabinet_1 cabinet_10 cabinet_11 cabinet_2 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 cabinet_9 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 countertop_2 - countertop
    diningtable_1 - diningtable
    dishsponge_1 - dishsponge
    drawer_1 drawer_2 drawer_3 - drawer
    egg_1 - egg
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    kettle_1 - kettle
    microwave_1 - microwave
    pan_2 - pan
    peppershaker_1 peppershaker_3 - peppershaker
    plate_1 plate_2 - plate
    potato_1 - potato
    saltshaker_2 - saltshaker
    sinkbasin_1 - sinkbasin
    soapbottle_1 - soapbottle
    spoon_1 spoon_2 spoon_3 - spoon
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
    tomato_1 - tomato
    winebottle_1 - winebottle
  )
  (:init
    (atReceptacleLocation garbagecan_1)
    (handEmpty)
    (inReceptacle apple_1 countertop_1)
    (inReceptacle bread_unseen1 cabinet_9)
    (inReceptacle butterknife_1 countertop_2)
    (inReceptacle dishsponge_1 garbagecan_1)
    (inReceptacle egg_1 countertop_1)
    (inReceptacle kettle_1 cabinet_6)
    (inReceptacle pan_2 countertop_1)
    (inReceptacle peppershaker_1 countertop_2)
    (inReceptacle peppershaker_3 countertop_1)
    (inReceptacle plate_1 countertop_1)
    (inReceptacle plate_2 countertop_1)
    (inReceptacle potato_1 countertop_2)
    (inReceptacle saltshaker_2 countertop_2)
    (inReceptacle soapbottle_1 countertop_1)
    (inReceptacle spoon_1 countertop_2)
    (inReceptacle spoon_2 countertop_2)
    (inReceptacle spoon_3 countertop_2)
    (inReceptacle tomato_1 countertop_2)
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
    (opened cabinet_4)
  )
  (:goal (exists (?t - bread ?r - countertop) (and (inReceptacle ?t ?r) (isHot ?t))))
)
