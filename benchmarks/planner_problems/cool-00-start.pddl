; json_2.1.1/train/pick_cool_then_place_in_recep-Apple-None-CounterTop-14/trial_T20190909_045026_110157/game.tw-pddl, start: 0% of receptacles seen
(define (problem cool-00-start)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    apple_unseen1 - apple
    cabinet_1 cabinet_2 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 countertop_2 - countertop
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    microwave_1 - microwave
    sinkbasin_1 - sinkbasin
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
  )
  (:init
    (handEmpty)
    (inReceptacle apple_unseen1 cabinet_8)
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
    (isReceptacle coffeemachine_1)
    (isReceptacle countertop_1)
    (isReceptacle countertop_2)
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
    (openable cabinet_3)
    (openable cabinet_4)
    (openable cabinet_5)
    (openable cabinet_8)
    (openable fridge_1)
    (openable microwave_1)
  )
  (:goal (exists (?t - apple ?r - countertop) (and (inReceptacle ?t ?r) (isCool ?t))))
)
