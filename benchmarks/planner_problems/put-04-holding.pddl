; json_2.1.1/train/pick_and_place_simple-KeyChain-None-Desk-304/trial_T20190907_192735_443407/game.tw-pddl, holding: 50% of receptacles seen
(define (problem put-04-holding)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bed_1 bed_2 - bed
    cd_2 - cd
    desk_1 - desk
    desklamp_1 - desklamp
    drawer_1 drawer_2 drawer_3 - drawer
    garbagecan_1 - garbagecan
    keychain_1 keychain_2 - keychain
    laptop_2 - laptop
    laundryhamper_1 - laundryhamper
    pen_2 - pen
    pencil_1 - pencil
    pillow_1 - pillow
    shelf_1 - shelf
    statue_1 - statue
  )
  (:init
    (atReceptacleLocation shelf_1)
    (holds keychain_1)
    (inReceptacle cd_2 shelf_1)
    (inReceptacle desklamp_1 shelf_1)
    (inReceptacle keychain_2 shelf_1)
    (inReceptacle laptop_2 bed_2)
    (inReceptacle pen_2 shelf_1)
    (inReceptacle pencil_1 garbagecan_1)
    (inReceptacle pillow_1 bed_2)
    (inReceptacle statue_1 shelf_1)
    (isLight desklamp_1)
    (isReceptacle bed_1)
    (isReceptacle bed_2)
    (isReceptacle desk_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle garbagecan_1)
    (isReceptacle laundryhamper_1)
    (isReceptacle shelf_1)
  )
  (:goal (exists (?t - keychain ?r - desk) (inReceptacle ?t ?r)))
)
