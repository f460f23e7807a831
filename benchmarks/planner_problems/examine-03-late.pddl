; json_2.1.1/train/look_at_obj_in_light-CD-None-DeskLamp-305/trial_T20190909_132423_909909/game.tw-pddl, late: 80% of receptacles seen
(define (problem examine-03-late)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    alarmclock_1 alarmclock_2 - alarmclock
    bed_1 - bed
    book_2 - book
    bowl_1 - bowl
    cd_1 - cd
    cellphone_1 - cellphone
    creditcard_1 - creditcard
    desk_1 - desk
    desklamp_1 - desklamp
    drawer_1 drawer_2 drawer_3 drawer_4 drawer_5 - drawer
    dresser_1 - dresser
    garbagecan_1 - garbagecan
    keychain_1 keychain_2 - keychain
    laundryhamper_1 - laundryhamper
    mug_1 mug_2 - mug
    pen_1 - pen
    shelf_1 - shelf
  )
  (:init
    (atReceptacleLocation drawer_5)
    (handEmpty)
    (inReceptacle alarmclock_1 desk_1)
    (inReceptacle alarmclock_2 desk_1)
    (inReceptacle book_2 desk_1)
    (inReceptacle bowl_1 desk_1)
    (inReceptacle cd_1 dresser_1)
    (inReceptacle cellphone_1 shelf_1)
    (inReceptacle creditcard_1 shelf_1)
    (inReceptacle desklamp_1 dresser_1)
    (inReceptacle keychain_1 shelf_1)
    (inReceptacle keychain_2 desk_1)
    (inReceptacle mug_1 shelf_1)
    (inReceptacle mug_2 desk_1)
    (inReceptacle pen_1 shelf_1)
    (isLight desklamp_1)
    (isReceptacle bed_1)
    (isReceptacle desk_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle drawer_4)
    (isReceptacle drawer_5)
    (isReceptacle dresser_1)
    (isReceptacle garbagecan_1)
    (isReceptacle laundryhamper_1)
    (isReceptacle shelf_1)
    (openable drawer_1)
    (openable drawer_2)
    (openable drawer_3)
    (opened drawer_1)
    (opened drawer_2)
    (opened drawer_3)
  )
  (:goal (exists (?t - cd ?l - desklamp) (and (examined ?t ?l) (holds ?t))))
)
