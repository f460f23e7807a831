; json_2.1.1/train/look_at_obj_in_light-Pillow-None-DeskLamp-303/trial_T20190907_034855_345410/game.tw-pddl, mid: 50% of receptacles seen
(define (problem examine-07-mid)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    alarmclock_2 - alarmclock
    bed_1 - bed
    book_2 - book
    cd_1 cd_2 - cd
    cellphone_2 - cellphone
    creditcard_1 - creditcard
    desk_1 - desk
    desklamp_unseen1 - desklamp
    drawer_1 drawer_2 drawer_3 drawer_4 drawer_5 - drawer
    dresser_1 - dresser
    garbagecan_1 - garbagecan
    pillow_1 pillow_2 - pillow
    shelf_1 shelf_10 shelf_11 shelf_12 shelf_2 shelf_3 shelf_4 shelf_5 shelf_6 shelf_7 shelf_8 shelf_9 - shelf
    sidetable_1 - sidetable
    vase_1 - vase
  )
  (:init
    (atReceptacleLocation shelf_1)
    (handEmpty)
    (inReceptacle alarmclock_2 sidetable_1)
    (inReceptacle book_2 bed_1)
    (inReceptacle cd_1 drawer_1)
    (inReceptacle cd_2 drawer_5)
    (inReceptacle cellphone_2 bed_1)
    (inReceptacle creditcard_1 sidetable_1)
    (inReceptacle desklamp_unseen1 dresser_1)
    (inReceptacle pillow_1 bed_1)
    (inReceptacle pillow_2 bed_1)
    (inReceptacle vase_1 shelf_1)
    (isLight desklamp_unseen1)
    (isReceptacle bed_1)
    (isReceptacle desk_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle drawer_4)
    (isReceptacle drawer_5)
    (isReceptacle dresser_1)
    (isReceptacle garbagecan_1)
    (isReceptacle shelf_1)
    (isReceptacle shelf_10)
    (isReceptacle shelf_11)
    (isReceptacle shelf_12)
    (isReceptacle shelf_2)
    (isReceptacle shelf_3)
    (isReceptacle shelf_4)
    (isReceptacle shelf_5)
    (isReceptacle shelf_6)
    (isReceptacle shelf_7)
    (isReceptacle shelf_8)
    (isReceptacle shelf_9)
    (isReceptacle sidetable_1)
    (openable drawer_3)
    (openable drawer_4)
    (openable drawer_5)
    (opened drawer_4)
    (opened drawer_5)
  )
  (:goal (exists (?t - pillow ?l - desklamp) (and (examined ?t ?l) (holds ?t))))
)
