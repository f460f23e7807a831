; json_2.1.1/train/pick_cool_then_place_in_recep-Bowl-None-Cabinet-25/trial_T20190908_073559_391749/game.tw-pddl, early: 25% of receptacles seen
(define (problem cool-01-early)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    apple_2 - apple
    bowl_unseen1 - bowl
    cabinet_1 cabinet_10 cabinet_11 cabinet_12 cabinet_13 cabinet_2 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 cabinet_9 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 - countertop
    drawer_1 drawer_2 drawer_3 drawer_4 drawer_5 - drawer
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    ladle_1 - ladle
    microwave_1 - microwave
    sinkbasin_1 - sinkbasin
    spoon_1 - spoon
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
  )
  (:init
    (atReceptacleLocation stoveburner_2)
    (handEmpty)
    (inReceptacle apple_2 microwave_1)
    (inReceptacle bowl_unseen1 drawer_5)
    (inReceptacle ladle_1 cabinet_7)
    (inReceptacle spoon_1 drawer_2)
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
    (opened cabinet_2)
    (opened cabinet_7)
    (opened drawer_2)
    (opened microwave_1)
  )
  (:goal (exists (?t - bowl ?r - cabinet) (and (inReceptacle ?t ?r) (isCool ?t))))
)
