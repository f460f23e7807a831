; json_2.1.1/train/pick_and_place_simple-AlarmClock-None-Desk-310/trial_T20190909_115859_563203/game.tw-pddl, the alarmclock_1 already on the desk_1
(define (problem satisfied-put)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    alarmclock_1 - alarmclock
    baseballbat_1 - baseballbat
    basketball_1 - basketball
    bed_1 - bed
    blinds_1 - blinds
    book_1 - book
    box_1 - box
    cabinet_1 cabinet_2 cabinet_3 cabinet_4 - cabinet
    cd_1 cd_2 cd_3 - cd
    cellphone_1 cellphone_2 cellphone_3 - cellphone
    chair_1 - chair
    creditcard_1 - creditcard
    desk_1 - desk
    drawer_1 drawer_2 - drawer
    garbagecan_1 - garbagecan
    keychain_1 - keychain
    laptop_1 - laptop
    lightswitch_1 - lightswitch
    mirror_1 - mirror
    pen_1 pen_2 - pen
    pencil_1 - pencil
    pillow_1 - pillow
    poster_1 - poster
    shelf_1 - shelf
    sidetable_1 - sidetable
    tennisracket_1 - tennisracket
    window_1 - window
  )
  (:init
    (handEmpty)
    (inReceptacle alarmclock_1 desk_1)
    (inReceptacle book_1 desk_1)
    (inReceptacle box_1 desk_1)
    (inReceptacle cd_1 drawer_1)
    (inReceptacle cd_2 cabinet_1)
    (inReceptacle cellphone_1 drawer_2)
    (inReceptacle cellphone_2 desk_1)
    (inReceptacle cellphone_3 shelf_1)
    (inReceptacle creditcard_1 sidetable_1)
    (inReceptacle keychain_1 drawer_2)
    (inReceptacle laptop_1 bed_1)
    (inReceptacle pen_1 desk_1)
    (inReceptacle pen_2 shelf_1)
    (inReceptacle pencil_1 sidetable_1)
    (inReceptacle pillow_1 bed_1)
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
  (:goal (exists (?t - alarmclock ?r - desk) (inReceptacle ?t ?r)))
)
