; json_2.1.1/train/look_at_obj_in_light-Pillow-None-DeskLamp-328/trial_T20190908_114619_968426/game.tw-pddl, late: 80% of receptacles seen
(define (problem examine-08-late)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    alarmclock_1 - alarmclock
    bed_1 - bed
    book_1 - book
    cd_1 - cd
    cellphone_1 cellphone_2 - cellphone
    creditcard_1 creditcard_2 - creditcard
    desk_1 - desk
    desklamp_1 - desklamp
    drawer_1 drawer_2 - drawer
    garbagecan_1 - garbagecan
    keychain_1 keychain_2 keychain_3 - keychain
    laptop_1 laptop_2 laptop_3 - laptop
    mug_1 mug_2 - mug
    pen_1 - pen
    pencil_1 - pencil
    pillow_1 - pillow
    shelf_1 - shelf
    sidetable_1 - sidetable
    teddybear_1 - teddybear
    tissuebox_1 - tissuebox
  )
  (:init
    (atReceptacleLocation drawer_1)
    (handEmpty)
    (inReceptacle alarmclock_1 sidetable_1)
    (inReceptacle book_1 bed_1)
    (inReceptacle cd_1 desk_1)
    (inReceptacle cellphone_1 desk_1)
    (inReceptacle cellphone_2 bed_1)
    (inReceptacle creditcard_1 shelf_1)
    (inReceptacle creditcard_2 desk_1)
    (inReceptacle desklamp_1 desk_1)
    (inReceptacle keychain_1 shelf_1)
    (inReceptacle keychain_2 sidetable_1)
    (inReceptacle keychain_3 sidetable_1)
    (inReceptacle laptop_1 desk_1)
    (inReceptacle laptop_2 bed_1)
    (inReceptacle laptop_3 bed_1)
    (inReceptacle mug_1 desk_1)
    (inReceptacle mug_2 desk_1)
    (inReceptacle pen_1 shelf_1)
    (inReceptacle pencil_1 desk_1)
    (inReceptacle pillow_1 bed_1)
    (inReceptacle teddybear_1 bed_1)
    (inReceptacle tissuebox_1 sidetable_1)
    (isLight desklamp_1)
    (isReceptacle bed_1)
    (isReceptacle desk_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle garbagecan_1)
    (isReceptacle shelf_1)
    (isReceptacle sidetable_1)
    (openable drawer_1)
    (openable drawer_2)
    (opened drawer_1)
    (opened drawer_2)
  )
  (:goal (exists (?t - pillow ?l - desklamp) (and (examined ?t ?l) (holds ?t))))
)
