; json_2.1.1/train/look_at_obj_in_light-AlarmClock-None-DeskLamp-324/trial_T20190909_140222_907943/game.tw-pddl, early: 25% of receptacles seen
(define (problem examine-01-early)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    alarmclock_unseen1 - alarmclock
    bed_1 - bed
    cellphone_1 - cellphone
    creditcard_3 - creditcard
    desklamp_unseen1 - desklamp
    drawer_1 drawer_10 drawer_2 drawer_3 drawer_4 drawer_5 drawer_6 drawer_7 drawer_8 drawer_9 - drawer
    dresser_1 - dresser
    garbagecan_1 - garbagecan
    keychain_1 - keychain
    pencil_1 pencil_2 - pencil
    shelf_1 shelf_2 shelf_3 shelf_4 shelf_5 shelf_6 shelf_7 - shelf
  )
  (:init
    (atReceptacleLocation drawer_6)
    (handEmpty)
    (inReceptacle alarmclock_unseen1 shelf_2)
    (inReceptacle cellphone_1 drawer_6)
    (inReceptacle creditcard_3 shelf_4)
    (inReceptacle desklamp_unseen1 shelf_5)
    (inReceptacle keychain_1 drawer_10)
    (inReceptacle pencil_1 drawer_2)
    (inReceptacle pencil_2 drawer_2)
    (isLight desklamp_unseen1)
    (isReceptacle bed_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_10)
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
    (isReceptacle shelf_7)
    (openable drawer_1)
    (openable drawer_10)
    (openable drawer_2)
    (openable drawer_3)
    (openable drawer_4)
    (openable drawer_5)
    (openable drawer_6)
    (openable drawer_7)
    (openable drawer_8)
    (openable drawer_9)
    (opened drawer_10)
    (opened drawer_2)
    (opened drawer_6)
  )
  (:goal (exists (?t - alarmclock ?l - desklamp) (and (examined ?t ?l) (holds ?t))))
)
