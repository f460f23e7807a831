; json_2.1.1/train/pick_two_obj_and_place-SaltShaker-None-Cabinet-21/trial_T20190909_020743_399842/game.tw-pddl, early: 25% of receptacles seen
(define (problem puttwo-06-early)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bowl_1 - bowl
    bread_1 - bread
    butterknife_1 - butterknife
    cabinet_1 cabinet_2 cabinet_3 cabinet_4 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 - countertop
    diningtable_1 diningtable_2 diningtable_3 - diningtable
    drawer_1 - drawer
    egg_2 - egg
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    lettuce_2 - lettuce
    microwave_1 - microwave
    peppershaker_1 - peppershaker
    pot_2 - pot
    potato_3 - potato
    saltshaker_2 saltshaker_unseen1 - saltshaker
    sidetable_1 - sidetable
    sinkbasin_1 - sinkbasin
    spatula_2 - spatula
    spoon_2 - spoon
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
  )
  (:init
    (atReceptacleLocation cabinet_2)
    (handEmpty)
    (inReceptacle bowl_1 cabinet_2)
    (inReceptacle bread_1 diningtable_3)
    (inReceptacle butterknife_1 diningtable_3)
    (inReceptacle egg_2 diningtable_3)
    (inReceptacle lettuce_2 diningtable_3)
    (inReceptacle peppershaker_1 diningtable_3)
    (inReceptacle pot_2 stoveburner_4)
    (inReceptacle potato_3 garbagecan_1)
    (inReceptacle saltshaker_2 diningtable_3)
    (inReceptacle saltshaker_unseen1 cabinet_4)
    (inReceptacle spatula_2 diningtable_3)
    (inReceptacle spoon_2 diningtable_3)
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
    (opened cabinet_2)
  )
  (:goal (exists (?t1 - saltshaker ?t2 - saltshaker ?r - cabinet) (and (inReceptacle ?t1 ?r) (inReceptacle ?t2 ?r) (not (= ?t1 ?t2)))))
)
