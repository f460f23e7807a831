; json_2.1.1/train/pick_clean_then_place_in_recep-Lettuce-None-SideTable-21/trial_T20190907_101041_316873/game.tw-pddl, start: 0% of receptacles seen
(define (problem clean-05-start)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    cabinet_1 cabinet_2 cabinet_3 cabinet_4 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 - countertop
    diningtable_1 diningtable_2 diningtable_3 - diningtable
    drawer_1 - drawer
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    lettuce_unseen1 - lettuce
    microwave_1 - microwave
    sidetable_1 - sidetable
    sinkbasin_1 - sinkbasin
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
  )
  (:init
    (handEmpty)
    (inReceptacle lettuce_unseen1 cabinet_1)
    (isFridge fridge_1)
    (isMicrowave microwave_1)
    (isReceptacle cabinet_1)
    (isReceptacle cabinet_2)
    (isReceptacle cabinet_3)
    (isReceptacle cabinet_4)
    (isReceptacle coffeemachine_1)
    (isReceptacle countertop_1)
    (isReceptacle diningtable_1)
    (isReceptacle diningtable_2)
    (isReceptacle diningtable_3)
    (isReceptacle drawer_1)
    (isReceptacle fridge_1)
    (isReceptacle garbagecan_1)
    (isReceptacle microwave_1)
    (isReceptacle sidetable_1)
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
    (openable drawer_1)
    (openable fridge_1)
    (openable microwave_1)
  )
  (:goal (exists (?t - lettuce ?r - sidetable) (and (inReceptacle ?t ?r) (isClean ?t))))
)
