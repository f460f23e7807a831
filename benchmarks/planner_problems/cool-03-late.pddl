; json_2.1.1/train/pick_cool_then_place_in_recep-Egg-None-CounterTop-27/trial_T20190909_002151_489665/game.tw-pddl, late: 80% of receptacles seen
(define (problem cool-03-late)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    apple_3 - apple
    bowl_1 bowl_2 - bowl
    bread_1 - bread
    cabinet_1 cabinet_10 cabinet_11 cabinet_12 cabinet_2 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 cabinet_9 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 countertop_2 - countertop
    diningtable_1 - diningtable
    dishsponge_2 - dishsponge
    drawer_1 drawer_2 drawer_3 - drawer
    egg_1 - egg
    fork_3 - fork
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    knife_3 - knife
    ladle_1 ladle_2 - ladle
    microwave_1 - microwave
    mug_1 - mug
    pan_2 - pan
    plate_1 plate_2 - plate
    pot_1 pot_2 - pot
    sinkbasin_1 - sinkbasin
    spoon_1 - spoon
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
    tomato_2 - tomato
  )
  (:init
    (atReceptacleLocation cabinet_10)
    (handEmpty)
    (inReceptacle apple_3 diningtable_1)
    (inReceptacle bowl_1 cabinet_3)
    (inReceptacle bowl_2 cabinet_4)
    (inReceptacle bread_1 diningtable_1)
    (inReceptacle dishsponge_2 diningtable_1)
    (inReceptacle egg_1 diningtable_1)
    (inReceptacle fork_3 diningtable_1)
    (inReceptacle knife_3 diningtable_1)
    (inReceptacle ladle_1 drawer_1)
    (inReceptacle ladle_2 drawer_3)
    (inReceptacle mug_1 diningtable_1)
    (inReceptacle pan_2 cabinet_10)
    (inReceptacle plate_1 cabinet_2)
    (inReceptacle plate_2 cabinet_8)
    (inReceptacle pot_1 stoveburner_3)
    (inReceptacle pot_2 diningtable_1)
    (inReceptacle spoon_1 diningtable_1)
    (inReceptacle tomato_2 diningtable_1)
    (isFridge fridge_1)
    (isMicrowave microwave_1)
    (isReceptacle cabinet_1)
    (isReceptacle cabinet_10)
    (isReceptacle cabinet_11)
    (isReceptacle cabinet_12)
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
    (openable cabinet_10)
    (openable cabinet_11)
    (openable cabinet_12)
    (openable cabinet_3)
    (openable cabinet_4)
    (openable cabinet_5)
    (openable cabinet_6)
    (openable cabinet_8)
    (openable cabinet_9)
    (openable drawer_1)
    (openable drawer_2)
    (openable drawer_3)
    (openable fridge_1)
    (openable microwave_1)
    (opened cabinet_10)
    (opened cabinet_11)
    (opened cabinet_12)
    (opened cabinet_3)
    (opened cabinet_4)
    (opened cabinet_5)
    (opened cabinet_6)
    (opened cabinet_8)
    (opened cabinet_9)
    (opened drawer_1)
    (opened drawer_3)
    (opened microwave_1)
  )
  (:goal (exists (?t - egg ?r - countertop) (and (inReceptacle ?t ?r) (isCool ?t))))
)
