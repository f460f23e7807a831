; json_2.1.1/train/look_at_obj_in_light-Book-None-DeskLamp-324/trial_T20190907_014417_271891/game.tw-pddl, mid: 50% of receptacles seen
(define (problem examine-02-mid)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bed_1 - bed
    book_1 - book
    cd_1 cd_2 cd_3 - cd
    cellphone_1 - cellphone
    creditcard_2 - creditcard
    desklamp_1 - desklamp
    drawer_1 drawer_10 drawer_2 drawer_3 drawer_4 drawer_5 drawer_6 drawer_7 drawer_8 drawer_9 - drawer
    dresser_1 - dresser
    garbagecan_1 - garbagecan
    keychain_3 - keychain
    laptop_1 - laptop
    mug_1 mug_2 - mug
    pen_1 - pen
    pencil_1 - pencil
    pillow_1 pillow_2 - pillow
    shelf_1 shelf_2 shelf_3 shelf_4 shelf_5 shelf_6 shelf_7 - shelf
  )
  (:init
    (atReceptacleLocation drawer_10)
    (handEmpty)
    (inReceptacle book_1 bed_1)
    (inReceptacle cd_1 drawer_5)
    (inReceptacle cd_2 drawer_7)
    (inReceptacle cd_3 drawer_10)
    (inReceptacle cellphone_1 drawer_7)
    (inReceptacle creditcard_2 dresser_1)
    (inReceptacle desklamp_1 dresser_1)
    (inReceptacle keychain_3 dresser_1)
    (inReceptacle laptop_1 dresser_1)
    (inReceptacle mug_1 dresser_1)
    (inReceptacle mug_2 dresser_1)
    (inReceptacle pen_1 drawer_10)
    (inReceptacle pencil_1 dresser_1)
    (inReceptacle pillow_1 bed_1)
    (inReceptacle pillow_2 bed_1)
    (isLight desklamp_1)
    (isReceptacle bed_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_10)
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
    (isReceptacle shelf_1)
    (isReceptacle shelf_2)
    (isReceptacle shelf_3)
    (isReceptacle shelf_4)
    (isReceptacle shelf_5)
    (isReceptacle shelf_6)
    (isReceptacle shelf_7)
    (openable drawer_1)
    (openable drawer_10)
    (openable drawer_2)
    (openable drawer_3)
    (openable drawer_4)
    (openable drawer_5)
    (openable drawer_6)
    (openable drawer_7)
    (openable drawer_8)
    (openable drawer_9)
    (opened drawer_10)
    (opened drawer_3)
    (opened drawer_5)
    (opened drawer_7)
  )
  (:goal (exists (?t - book ?l - desklamp) (and (examined ?t ?l) (holds ?t))))
)
