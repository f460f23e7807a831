; json_2.1.1/train/pick_two_obj_and_place-CellPhone-None-SideTable-310/trial_T20190908_123244_148243/game.tw-pddl, mid: 50% of receptacles seen
(define (problem puttwo-02-mid)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    alarmclock_1 - alarmclock
    bed_1 - bed
    book_2 - book
    box_1 - box
    cabinet_1 cabinet_2 cabinet_3 cabinet_4 - cabinet
    cellphone_unseen1 cellphone_unseen2 - cellphone
    creditcard_1 creditcard_2 - creditcard
    desk_1 - desk
    drawer_1 drawer_2 - drawer
    garbagecan_1 - garbagecan
    keychain_1 - keychain
    pen_1 pen_2 - pen
    pencil_1 pencil_2 - pencil
    shelf_1 - shelf
    sidetable_1 - sidetable
  )
  (:init
    (atReceptacleLocation desk_1)
    (handEmpty)
    (inReceptacle alarmclock_1 desk_1)
    (inReceptacle book_2 desk_1)
    (inReceptacle box_1 desk_1)
    (inReceptacle cellphone_unseen1 garbagecan_1)
    (inReceptacle cellphone_unseen2 cabinet_2)
    (inReceptacle creditcard_1 drawer_1)
    (inReceptacle creditcard_2 drawer_1)
    (inReceptacle keychain_1 sidetable_1)
    (inReceptacle pen_1 desk_1)
    (inReceptacle pen_2 desk_1)
    (inReceptacle pencil_1 sidetable_1)
    (inReceptacle pencil_2 drawer_2)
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
    (opened cabinet_3)
    (opened cabinet_4)
    (opened drawer_1)
    (opened drawer_2)
  )
  (:goal (exists (?t1 - cellphone ?t2 - cellphone ?r - sidetable) (and (inReceptacle ?t1 ?r) (inReceptacle ?t2 ?r) (not (= ?t1 ?t2)))))
)
