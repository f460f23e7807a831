; json_2.1.1/train/pick_and_place_simple-Box-None-Sofa-205/trial_T20190907_214830_497445/game.tw-pddl, early: 25% of receptacles seen
(define (problem put-01-early)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    armchair_1 armchair_2 - armchair
    box_1 - box
    creditcard_1 - creditcard
    diningtable_1 - diningtable
    drawer_1 drawer_2 drawer_3 drawer_4 - drawer
    dresser_1 - dresser
    garbagecan_1 - garbagecan
    keychain_3 - keychain
    laptop_2 - laptop
    ottoman_1 - ottoman
    pillow_1 - pillow
    remotecontrol_2 remotecontrol_3 - remotecontrol
    sidetable_1 sidetable_2 sidetable_3 - sidetable
    sofa_1 - sofa
    statue_1 statue_2 - statue
    watch_2 watch_3 - watch
  )
  (:init
    (atReceptacleLocation sofa_1)
    (handEmpty)
    (inReceptacle box_1 diningtable_1)
    (inReceptacle creditcard_1 sofa_1)
    (inReceptacle keychain_3 drawer_4)
    (inReceptacle laptop_2 diningtable_1)
    (inReceptacle pillow_1 sofa_1)
    (inReceptacle remotecontrol_2 diningtable_1)
    (inReceptacle remotecontrol_3 diningtable_1)
    (inReceptacle statue_1 diningtable_1)
    (inReceptacle statue_2 diningtable_1)
    (inReceptacle watch_2 diningtable_1)
    (inReceptacle watch_3 diningtable_1)
    (isReceptacle armchair_1)
    (isReceptacle armchair_2)
    (isReceptacle diningtable_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle drawer_4)
    (isReceptacle dresser_1)
    (isReceptacle garbagecan_1)
    (isReceptacle ottoman_1)
    (isReceptacle sidetable_1)
    (isReceptacle sidetable_2)
    (isReceptacle sidetable_3)
    (isReceptacle sofa_1)
    (openable drawer_1)
    (openable drawer_2)
    (openable drawer_3)
    (openable drawer_4)
    (opened drawer_4)
  )
  (:goal (exists (?t - box ?r - sofa) (inReceptacle ?t ?r)))
)
