; json_2.1.1/train/look_at_obj_in_light-Mug-None-DeskLamp-323/trial_T20190907_041056_308386/game.tw-pddl, start: 0% of receptacles seen
(define (problem examine-05-start)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bed_1 bed_2 - bed
    desk_1 - desk
    desklamp_unseen1 - desklamp
    drawer_1 drawer_10 drawer_11 drawer_2 drawer_3 drawer_4 drawer_5 drawer_6 drawer_7 drawer_8 drawer_9 - drawer
    dresser_1 - dresser
    garbagecan_1 - garbagecan
    mug_unseen1 - mug
    safe_1 - safe
    sidetable_1 sidetable_2 - sidetable
  )
  (:init
    (handEmpty)
    (inReceptacle desklamp_unseen1 garbagecan_1)
    (inReceptacle mug_unseen1 bed_1)
    (isLight desklamp_unseen1)
    (isReceptacle bed_1)
    (isReceptacle bed_2)
    (isReceptacle desk_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_10)
    (isReceptacle drawer_11)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle drawer_4)
    (isReceptacle drawer_5)
    (isReceptacle drawer_6)
    (isReceptacle drawer_7)
    (isReceptacle drawer_8)
    (isReceptacle drawer_9)
    (isReceptacle dresser_1)
    (isReceptacle garbagecan_1)
    (isReceptacle safe_1)
    (isReceptacle sidetable_1)
    (isReceptacle sidetable_2)
    (openable drawer_1)
    (openable drawer_10)
    (openable drawer_11)
    (openable drawer_2)
    (openable drawer_3)
    (openable drawer_4)
    (openable drawer_5)
    (openable drawer_6)
    (openable drawer_7)
    (openable drawer_8)
    (openable drawer_9)
    (openable safe_1)
  )
  (:goal (exists (?t - mug ?l - desklamp) (and (examined ?t ?l) (holds ?t))))
)
