; json_2.1.1/train/pick_and_place_simple-Pen-None-Desk-310/trial_T20190908_030223_620154/game.tw-pddl, start: 0% of receptacles seen
(define (problem put-05-start)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bed_1 - bed
    cabinet_1 cabinet_2 cabinet_3 cabinet_4 - cabinet
    desk_1 - desk
    drawer_1 drawer_2 - drawer
    garbagecan_1 - garbagecan
    pen_unseen1 - pen
    shelf_1 - shelf
    sidetable_1 - sidetable
  )
  (:init
    (handEmpty)
    (inReceptacle pen_unseen1 shelf_1)
    (isReceptacle bed_1)
    (isReceptacle cabinet_1)
    (isReceptacle cabinet_2)
    (isReceptacle cabinet_3)
    (isReceptacle cabinet_4)
    (isReceptacle desk_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle garbagecan_1)
    (isReceptacle shelf_1)
    (isReceptacle sidetable_1)
    (openable cabinet_1)
    (openable cabinet_2)
    (openable cabinet_3)
    (openable cabinet_4)
    (openable drawer_1)
    (openable drawer_2)
  )
  (:goal (exists (?t - pen ?r - desk) (inReceptacle ?t ?r)))
)
