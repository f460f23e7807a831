; json_2.1.1/train/pick_and_place_simple-AlarmClock-None-Desk-307/trial_T20190907_072329_828593/game.tw-pddl, start: 0% of receptacles seen
(define (problem put-00-start)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    alarmclock_unseen1 - alarmclock
    bed_1 - bed
    desk_1 - desk
    drawer_1 drawer_2 drawer_3 - drawer
    garbagecan_1 - garbagecan
    laundryhamper_1 - laundryhamper
    shelf_1 shelf_2 - shelf
    sidetable_1 - sidetable
  )
  (:init
    (handEmpty)
    (inReceptacle alarmclock_unseen1 shelf_1)
    (isReceptacle bed_1)
    (isReceptacle desk_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle garbagecan_1)
    (isReceptacle laundryhamper_1)
    (isReceptacle shelf_1)
    (isReceptacle shelf_2)
    (isReceptacle sidetable_1)
    (openable drawer_1)
    (openable drawer_2)
    (openable drawer_3)
  )
  (:goal (exists (?t - alarmclock ?r - desk) (inReceptacle ?t ?r)))
)
