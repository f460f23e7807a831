; json_2.1.1/train/pick_heat_then_place_in_recep-Mug-None-Cabinet-11/trial_T20190908_073930_046570/game.tw-pddl, holding: 50% of receptacles seen
(define (problem heat-04-holding)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bread_1 - bread
    cabinet_1 cabinet_10 cabinet_2 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 cabinet_9 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 countertop_2 countertop_3 - countertop
    diningtable_1 - diningtable
    dishsponge_2 - dishsponge
    drawer_1 drawer_2 drawer_3 drawer_4 drawer_5 drawer_6 - drawer
    fork_2 - fork
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    knife_1 - knife
    lettuce_1 - lettuce
    microwave_1 - microwave
    mug_1 mug_4 - mug
    pan_1 - pan
    peppershaker_2 - peppershaker
    plate_2 plate_3 - plate
    pot_2 - pot
    sink_1 - sink
    sinkbasin_1 - sinkbasin
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
    tomato_1 - tomato
  )
  (:init
    (atReceptacleLocation fridge_1)
    (holds mug_4)
    (inReceptacle bread_1 countertop_3)
    (inReceptacle dishsponge_2 drawer_3)
    (inReceptacle fork_2 countertop_3)
    (inReceptacle knife_1 countertop_3)
    (inReceptacle lettuce_1 fridge_1)
    (inReceptacle mug_1 cabinet_2)
    (inReceptacle pan_1 stoveburner_4)
    (inReceptacle peppershaker_2 cabinet_6)
    (inReceptacle plate_2 cabinet_4)
    (inReceptacle plate_3 fridge_1)
    (inReceptacle pot_2 stoveburner_3)
    (inReceptacle sink_1 countertop_3)
    (inReceptacle tomato_1 fridge_1)
    (isFridge fridge_1)
    (isMicrowave microwave_1)
    (isReceptacle cabinet_1)
    (isReceptacle cabinet_10)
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
    (isReceptacle diningtable_1)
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
    (openable cabinet_1)
    (openable cabinet_10)
    (openable cabinet_2)
    (openable cabinet_3)
    (openable cabinet_4)
    (openable cabinet_5)
    (openable cabinet_6)
    (openable cabinet_7)
    (openable cabinet_8)
    (openable cabinet_9)
    (openable drawer_2)
    (openable drawer_3)
    (openable drawer_4)
    (openable drawer_5)
    (openable drawer_6)
    (openable fridge_1)
    (openable microwave_1)
    (opened cabinet_1)
    (opened cabinet_2)
    (opened cabinet_3)
    (opened cabinet_4)
    (opened cabinet_6)
    (opened cabinet_7)
    (opened cabinet_9)
    (opened drawer_3)
    (opened drawer_4)
    (opened fridge_1)
  )
  (:goal (exists (?t - mug ?r - cabinet) (and (inReceptacle ?t ?r) (isHot ?t))))
)
