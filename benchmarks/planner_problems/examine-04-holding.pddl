; json_2.1.1/train/look_at_obj_in_light-CellPhone-None-DeskLamp-318/trial_T20190909_005934_726946/game.tw-pddl, holding: 50% of receptacles seen
(define (problem examine-04-holding)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    armchair_1 - armchair
    bed_1 bed_2 - bed
    cabinet_1 - cabinet
    cd_1 cd_3 - cd
    cellphone_2 - cellphone
    desk_1 desk_2 - desk
    desklamp_unseen1 - desklamp
    drawer_1 drawer_10 drawer_11 drawer_12 drawer_13 drawer_2 drawer_3 drawer_4 drawer_5 drawer_6 drawer_7 drawer_8 drawer_9 - drawer
    dresser_1 dresser_2 - dresser
    garbagecan_1 - garbagecan
    keychain_1 keychain_2 - keychain
    laptop_1 laptop_2 - laptop
    mug_2 - mug
    pencil_1 pencil_2 - pencil
    pillow_1 pillow_2 - pillow
  )
  (:init
    (atReceptacleLocation armchair_1)
    (holds cellphone_2)
    (inReceptacle cd_1 drawer_6)
    (inReceptacle cd_3 dresser_1)
    (inReceptacle desklamp_unseen1 drawer_7)
    (inReceptacle keychain_1 armchair_1)
    (inReceptacle keychain_2 dresser_1)
    (inReceptacle laptop_1 armchair_1)
    (inReceptacle laptop_2 bed_1)
    (inReceptacle mug_2 cabinet_1)
    (inReceptacle pencil_1 dresser_1)
    (inReceptacle pencil_2 dresser_1)
    (inReceptacle pillow_1 bed_2)
    (inReceptacle pillow_2 bed_2)
    (isLight desklamp_unseen1)
    (isReceptacle armchair_1)
    (isReceptacle bed_1)
    (isReceptacle bed_2)
    (isReceptacle cabinet_1)
    (isReceptacle desk_1)
    (isReceptacle desk_2)
    (isReceptacle drawer_1)
    (isReceptacle drawer_10)
    (isReceptacle drawer_11)
    (isReceptacle drawer_12)
    (isReceptacle drawer_13)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle drawer_4)
    (isReceptacle drawer_5)
    (isReceptacle drawer_6)
    (isReceptacle drawer_7)
    (isReceptacle drawer_8)
    (isReceptacle drawer_9)
    (isReceptacle dresser_1)
    (isReceptacle dresser_2)
    (isReceptacle garbagecan_1)
    (openable cabinet_1)
    (openable drawer_1)
    (openable drawer_10)
    (openable drawer_11)
    (openable drawer_12)
    (openable drawer_13)
    (openable drawer_2)
    (openable drawer_3)
    (openable drawer_4)
    (openable drawer_5)
    (openable drawer_6)
    (opened cabinet_1)
    (opened drawer_10)
    (opened drawer_2)
    (opened drawer_3)
    (opened drawer_6)
  )
  (:goal (exists (?t - cellphone ?l - desklamp) (and (examined ?t ?l) (holds ?t))))
)
