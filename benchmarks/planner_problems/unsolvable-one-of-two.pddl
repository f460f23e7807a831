; json_2.1.1/train/pick_two_obj_and_place-AlarmClock-None-Dresser-318/trial_T20190908_032459_936721/game.tw-pddl, only one alarmclock in the room
(define (problem unsolvable-one-of-two)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    alarmclock_1 - alarmclock
    armchair_1 - armchair
    bed_1 bed_2 - bed
    blinds_1 - blinds
    book_1 book_2 - book
    box_1 - box
    cabinet_1 - cabinet
    cd_1 cd_2 cd_3 - cd
    cellphone_1 - cellphone
    chair_1 chair_2 - chair
    creditcard_1 creditcard_2 - creditcard
    desk_1 desk_2 - desk
    desklamp_1 - desklamp
    drawer_1 drawer_10 drawer_11 drawer_12 drawer_13 drawer_2 drawer_3 drawer_4 drawer_5 drawer_6 drawer_7 drawer_8 drawer_9 - drawer
    dresser_1 dresser_2 - dresser
    garbagecan_1 - garbagecan
    keychain_1 keychain_2 keychain_3 - keychain
    laptop_1 laptop_2 - laptop
    lightswitch_1 - lightswitch
    mirror_1 - mirror
    mug_1 mug_2 - mug
    painting_1 - painting
    pen_1 pen_2 pen_3 - pen
    pencil_1 pencil_2 - pencil
    pillow_1 pillow_2 - pillow
    tennisracket_1 - tennisracket
    window_1 - window
  )
  (:init
    (handEmpty)
    (inReceptacle alarmclock_1 desk_1)
    (inReceptacle book_1 cabinet_1)
    (inReceptacle book_2 bed_2)
    (inReceptacle cd_1 armchair_1)
    (inReceptacle cd_2 dresser_1)
    (inReceptacle cellphone_1 desk_2)
    (inReceptacle creditcard_1 dresser_1)
    (inReceptacle creditcard_2 dresser_2)
    (inReceptacle desklamp_1 desk_1)
    (inReceptacle keychain_1 armchair_1)
    (inReceptacle keychain_2 drawer_3)
    (inReceptacle keychain_3 dresser_2)
    (inReceptacle laptop_1 dresser_2)
    (inReceptacle laptop_2 bed_1)
    (inReceptacle mug_1 desk_2)
    (inReceptacle mug_2 desk_2)
    (inReceptacle pen_1 desk_1)
    (inReceptacle pen_2 drawer_10)
    (inReceptacle pen_3 drawer_12)
    (inReceptacle pencil_1 drawer_13)
    (inReceptacle pencil_2 dresser_2)
    (inReceptacle pillow_1 bed_2)
    (inReceptacle pillow_2 bed_1)
    (isLight desklamp_1)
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
  )
  (:goal (exists (?t1 - alarmclock ?t2 - alarmclock ?r - dresser) (and (inReceptacle ?t1 ?r) (inReceptacle ?t2 ?r) (not (= ?t1 ?t2)))))
)
