; json_2.1.1/train/pick_two_obj_and_place-Spoon-None-CounterTop-23/trial_T20190908_065130_439401/game.tw-pddl, mid: 50% of receptacles seen
(define (problem puttwo-07-mid)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bowl_2 bowl_3 - bowl
    cabinet_1 cabinet_10 cabinet_2 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 cabinet_9 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 - countertop
    cup_2 - cup
    diningtable_1 - diningtable
    drawer_1 drawer_2 - drawer
    egg_3 - egg
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    lettuce_2 - lettuce
    microwave_1 - microwave
    pan_1 - pan
    plate_2 plate_3 - plate
    pot_1 - pot
    sinkbasin_1 - sinkbasin
    spoon_unseen1 spoon_unseen2 - spoon
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
    tomato_1 tomato_2 - tomato
  )
  (:init
    (atReceptacleLocation cabinet_6)
    (handEmpty)
    (inReceptacle bowl_2 fridge_1)
    (inReceptacle bowl_3 fridge_1)
    (inReceptacle cup_2 cabinet_10)
    (inReceptacle egg_3 fridge_1)
    (inReceptacle lettuce_2 fridge_1)
    (inReceptacle pan_1 stoveburner_4)
    (inReceptacle plate_2 cabinet_4)
    (inReceptacle plate_3 cabinet_6)
    (inReceptacle pot_1 stoveburner_2)
    (inReceptacle spoon_unseen1 stoveburner_3)
    (inReceptacle spoon_unseen2 diningtable_1)
    (inReceptacle tomato_1 fridge_1)
    (inReceptacle tomato_2 fridge_1)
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
    (isReceptacle diningtable_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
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
    (openable cabinet_4)
    (openable cabinet_5)
    (openable cabinet_6)
    (openable drawer_2)
    (openable fridge_1)
    (openable microwave_1)
    (opened cabinet_1)
    (opened cabinet_3)
    (opened cabinet_4)
    (opened cabinet_6)
    (opened fridge_1)
  )
  (:goal (exists (?t1 - spoon ?t2 - spoon ?r - countertop) (and (inReceptacle ?t1 ?r) (inReceptacle ?t2 ?r) (not (= ?t1 ?t2)))))
)
