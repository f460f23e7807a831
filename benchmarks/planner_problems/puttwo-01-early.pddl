; json_2.1.1/train/pick_two_obj_and_place-CD-None-Safe-317/trial_T20190906_221813_316812/game.tw-pddl, early: 25% of receptacles seen
(define (problem puttwo-01-early)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bed_1 - bed
    cd_1 cd_unseen1 - cd
    cellphone_1 cellphone_2 - cellphone
    creditcard_1 - creditcard
    desklamp_1 - desklamp
    drawer_1 drawer_10 drawer_11 drawer_2 drawer_3 drawer_4 drawer_5 drawer_6 drawer_7 drawer_8 drawer_9 - drawer
    dresser_1 - dresser
    garbagecan_1 - garbagecan
    laundryhamper_1 - laundryhamper
    pen_1 - pen
    safe_1 - safe
    sidetable_1 - sidetable
  )
  (:init
    (atReceptacleLocation drawer_5)
    (handEmpty)
    (inReceptacle cd_1 sidetable_1)
    (inReceptacle cd_unseen1 dresser_1)
    (inReceptacle cellphone_1 sidetable_1)
    (inReceptacle cellphone_2 safe_1)
    (inReceptacle creditcard_1 sidetable_1)
    (inReceptacle desklamp_1 sidetable_1)
    (inReceptacle pen_1 sidetable_1)
    (isLight desklamp_1)
    (isReceptacle bed_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_10)
    (isReceptacle drawer_11)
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
    (isReceptacle laundryhamper_1)
    (isReceptacle safe_1)
    (isReceptacle sidetable_1)
    (openable drawer_1)
    (openable drawer_10)
    (openable drawer_11)
    (openable drawer_2)
    (openable drawer_3)
    (openable drawer_4)
    (openable drawer_5)
    (openable drawer_6)
    (openable drawer_7)
    (openable drawer_8)
    (openable drawer_9)
    (openable safe_1)
    (opened drawer_5)
    (opened safe_1)
  )
  (:goal (exists (?t1 - cd ?t2 - cd ?r - safe) (and (inReceptacle ?t1 ?r) (inReceptacle ?t2 ?r) (not (= ?t1 ?t2)))))
)
