; json_2.1.1/train/pick_two_obj_and_place-Mug-None-Desk-313/trial_T20190910_221407_110363/game.tw-pddl, holding: 50% of receptacles seen
(define (problem puttwo-04-holding)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    alarmclock_1 - alarmclock
    bed_1 - bed
    box_1 - box
    cellphone_1 - cellphone
    desk_1 - desk
    drawer_1 drawer_2 drawer_3 drawer_4 drawer_5 drawer_6 - drawer
    garbagecan_1 - garbagecan
    houseplant_1 - houseplant
    mug_1 mug_2 - mug
    pencil_1 - pencil
    shelf_1 shelf_2 - shelf
    sidetable_1 - sidetable
  )
  (:init
    (atReceptacleLocation sidetable_1)
    (holds mug_2)
    (inReceptacle alarmclock_1 shelf_1)
    (inReceptacle box_1 shelf_1)
    (inReceptacle cellphone_1 shelf_2)
    (inReceptacle houseplant_1 shelf_1)
    (inReceptacle mug_1 sidetable_1)
    (inReceptacle pencil_1 shelf_1)
    (isReceptacle bed_1)
    (isReceptacle desk_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle drawer_4)
    (isReceptacle drawer_5)
    (isReceptacle drawer_6)
    (isReceptacle garbagecan_1)
    (isReceptacle shelf_1)
    (isReceptacle shelf_2)
    (isReceptacle sidetable_1)
    (openable drawer_1)
    (openable drawer_2)
    (openable drawer_3)
    (openable drawer_4)
    (openable drawer_5)
    (openable drawer_6)
    (opened drawer_2)
    (opened drawer_4)
  )
  (:goal (exists (?t1 - mug ?t2 - mug ?r - desk) (and (inReceptacle ?t1 ?r) (inReceptacle ?t2 ?r) (not (= ?t1 ?t2)))))
)
