; json_2.1.1/train/pick_two_obj_and_place-AlarmClock-None-Desk-304/trial_T20190910_105949_580836/game.tw-pddl, start: 0% of receptacles seen
(define (problem puttwo-00-start)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    alarmclock_unseen1 alarmclock_unseen2 - alarmclock
    bed_1 bed_2 - bed
    desk_1 - desk
    drawer_1 drawer_2 drawer_3 - drawer
    garbagecan_1 - garbagecan
    laundryhamper_1 - laundryhamper
    shelf_1 - shelf
  )
  (:init
    (handEmpty)
    (inReceptacle alarmclock_unseen1 drawer_2)
    (inReceptacle alarmclock_unseen2 drawer_1)
    (isReceptacle bed_1)
    (isReceptacle bed_2)
    (isReceptacle desk_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle garbagecan_1)
    (isReceptacle laundryhamper_1)
    (isReceptacle shelf_1)
  )
  (:goal (exists (?t1 - alarmclock ?t2 - alarmclock ?r - desk) (and (inReceptacle ?t1 ?r) (inReceptacle ?t2 ?r) (not (= ?t1 ?t2)))))
)
