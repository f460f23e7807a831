; json_2.1.1/train/pick_and_place_simple-RemoteControl-None-ArmChair-223/trial_T20190908_163723_604442/game.tw-pddl, early: 25% of receptacles seen
(define (problem put-06-early)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    armchair_1 armchair_2 armchair_3 - armchair
    candle_3 - candle
    coffeetable_1 - coffeetable
    diningtable_1 diningtable_2 - diningtable
    garbagecan_1 - garbagecan
    keychain_3 - keychain
    remotecontrol_unseen1 - remotecontrol
    sofa_1 - sofa
    television_1 - television
    tvstand_1 - tvstand
  )
  (:init
    (atReceptacleLocation tvstand_1)
    (handEmpty)
    (inReceptacle candle_3 tvstand_1)
    (inReceptacle keychain_3 tvstand_1)
    (inReceptacle remotecontrol_unseen1 armchair_1)
    (inReceptacle television_1 tvstand_1)
    (isReceptacle armchair_1)
    (isReceptacle armchair_2)
    (isReceptacle armchair_3)
    (isReceptacle coffeetable_1)
    (isReceptacle diningtable_1)
    (isReceptacle diningtable_2)
    (isReceptacle garbagecan_1)
    (isReceptacle sofa_1)
    (isReceptacle tvstand_1)
  )
  (:goal (exists (?t - remotecontrol ?r - armchair) (inReceptacle ?t ?r)))
)
