; json_2.1.1/train/pick_two_obj_and_place-TissueBox-None-GarbageCan-230/trial_T20190908_050916_526395/game.tw-pddl, late: 80% of receptacles seen
(define (problem puttwo-08-late)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    armchair_1 armchair_2 - armchair
    candle_1 candle_2 candle_3 - candle
    coffeetable_1 coffeetable_2 - coffeetable
    creditcard_2 - creditcard
    diningtable_1 - diningtable
    garbagecan_1 - garbagecan
    houseplant_2 - houseplant
    keychain_1 keychain_2 - keychain
    newspaper_2 - newspaper
    remotecontrol_1 - remotecontrol
    sidetable_1 sidetable_2 - sidetable
    sofa_1 - sofa
    television_1 - television
    tissuebox_1 tissuebox_2 - tissuebox
    watch_1 watch_2 - watch
  )
  (:init
    (atReceptacleLocation sidetable_1)
    (handEmpty)
    (inReceptacle candle_1 coffeetable_2)
    (inReceptacle candle_2 sidetable_1)
    (inReceptacle candle_3 sidetable_2)
    (inReceptacle creditcard_2 sidetable_1)
    (inReceptacle houseplant_2 coffeetable_1)
    (inReceptacle keychain_1 coffeetable_1)
    (inReceptacle keychain_2 coffeetable_1)
    (inReceptacle newspaper_2 coffeetable_1)
    (inReceptacle remotecontrol_1 coffeetable_1)
    (inReceptacle television_1 coffeetable_2)
    (inReceptacle tissuebox_1 coffeetable_2)
    (inReceptacle tissuebox_2 coffeetable_2)
    (inReceptacle watch_1 coffeetable_1)
    (inReceptacle watch_2 sidetable_2)
    (isReceptacle armchair_1)
    (isReceptacle armchair_2)
    (isReceptacle coffeetable_1)
    (isReceptacle coffeetable_2)
    (isReceptacle diningtable_1)
    (isReceptacle garbagecan_1)
    (isReceptacle sidetable_1)
    (isReceptacle sidetable_2)
    (isReceptacle sofa_1)
  )
  (:goal (exists (?t1 - tissuebox ?t2 - tissuebox ?r - garbagecan) (and (inReceptacle ?t1 ?r) (inReceptacle ?t2 ?r) (not (= ?t1 ?t2)))))
)
