; json_2.1.1/train/look_at_obj_in_light-AlarmClock-None-DeskLamp-301/trial_T20190907_174127_043461/game.tw-pddl, start: 0% of receptacles seen
(define (problem examine-00-start)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    alarmclock_unseen1 - alarmclock
    bed_1 - bed
    desk_1 - desk
    desklamp_unseen1 - desklamp
    drawer_1 drawer_10 drawer_11 drawer_12 drawer_13 drawer_14 drawer_15 drawer_16 drawer_17 drawer_2 drawer_3 drawer_4 drawer_5 drawer_6 drawer_7 drawer_8 drawer_9 - drawer
    dresser_1 - dresser
    garbagecan_1 - garbagecan
    shelf_1 shelf_2 shelf_3 shelf_4 shelf_5 shelf_6 - shelf
  )
  (:init
    (handEmpty)
    (inReceptacle alarmclock_unseen1 drawer_16)
    (inReceptacle desklamp_unseen1 drawer_9)
    (isLight desklamp_unseen1)
    (isReceptacle bed_1)
    (isReceptacle desk_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_10)
    (isReceptacle drawer_11)
    (isReceptacle drawer_12)
    (isReceptacle drawer_13)
    (isReceptacle drawer_14)
    (isReceptacle drawer_15)
    (isReceptacle drawer_16)
    (isReceptacle drawer_17)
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
    (isReceptacle shelf_1)
    (isReceptacle shelf_2)
    (isReceptacle shelf_3)
    (isReceptacle shelf_4)
    (isReceptacle shelf_5)
    (isReceptacle shelf_6)
    (openable drawer_1)
    (openable drawer_2)
    (openable drawer_5)
    (openable drawer_6)
    (openable drawer_7)
    (openable drawer_8)
    (openable drawer_9)
  )
  (:goal (exists (?t - alarmclock ?l - desklamp) (and (examined ?t ?l) (holds ?t))))
)
