; json_2.1.1/train/look_at_obj_in_light-Pencil-None-DeskLamp-302/trial_T20190908_101013_940730/game.tw-pddl, early: 25% of receptacles seen
(define (problem examine-06-early)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bed_1 - bed
    cd_1 - cd
    cellphone_2 - cellphone
    desk_1 - desk
    desklamp_1 - desklamp
    drawer_1 drawer_2 drawer_3 - drawer
    garbagecan_1 - garbagecan
    keychain_1 - keychain
    pencil_1 pencil_2 - pencil
    safe_1 - safe
    shelf_1 shelf_2 shelf_3 shelf_4 shelf_5 - shelf
    sidetable_1 sidetable_2 - sidetable
  )
  (:init
    (atReceptacleLocation sidetable_1)
    (handEmpty)
    (inReceptacle cd_1 sidetable_1)
    (inReceptacle cellphone_2 sidetable_1)
    (inReceptacle desklamp_1 sidetable_2)
    (inReceptacle keychain_1 sidetable_2)
    (inReceptacle pencil_1 sidetable_1)
    (inReceptacle pencil_2 sidetable_1)
    (isLight desklamp_1)
    (isReceptacle bed_1)
    (isReceptacle desk_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle garbagecan_1)
    (isReceptacle safe_1)
    (isReceptacle shelf_1)
    (isReceptacle shelf_2)
    (isReceptacle shelf_3)
    (isReceptacle shelf_4)
    (isReceptacle shelf_5)
    (isReceptacle sidetable_1)
    (isReceptacle sidetable_2)
    (openable drawer_2)
    (openable drawer_3)
    (openable safe_1)
  )
  (:goal (exists (?t - pencil ?l - desklamp) (and (examined ?t ?l) (holds ?t))))
)
