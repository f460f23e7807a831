; json_2.1.1/train/pick_clean_then_place_in_recep-Knife-None-SideTable-21/trial_T20190907_155305_725488/game.tw-pddl, holding: 50% of receptacles seen
(define (problem clean-04-holding)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    bowl_1 - bowl
    bread_1 bread_2 - bread
    butterknife_3 - butterknife
    cabinet_1 cabinet_2 cabinet_3 cabinet_4 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 - countertop
    diningtable_1 diningtable_2 diningtable_3 - diningtable
    dishsponge_2 - dishsponge
    drawer_1 - drawer
    egg_2 - egg
    fork_2 - fork
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    knife_2 knife_3 - knife
    lettuce_1 lettuce_2 - lettuce
    microwave_1 - microwave
    pan_1 - pan
    peppershaker_1 - peppershaker
    plate_2 - plate
    pot_1 - pot
    potato_2 - potato
    saltshaker_1 saltshaker_2 - saltshaker
    sidetable_1 - sidetable
    sinkbasin_1 - sinkbasin
    soapbottle_3 - soapbottle
    spoon_2 - spoon
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
  )
  (:init
    (atReceptacleLocation diningtable_3)
    (holds knife_3)
    (inReceptacle bowl_1 cabinet_1)
    (inReceptacle bread_1 diningtable_3)
    (inReceptacle bread_2 diningtable_3)
    (inReceptacle butterknife_3 diningtable_3)
    (inReceptacle dishsponge_2 cabinet_4)
    (inReceptacle egg_2 diningtable_1)
    (inReceptacle fork_2 diningtable_3)
    (inReceptacle knife_2 diningtable_3)
    (inReceptacle lettuce_1 sinkbasin_1)
    (inReceptacle lettuce_2 diningtable_3)
    (inReceptacle pan_1 cabinet_4)
    (inReceptacle peppershaker_1 cabinet_3)
    (inReceptacle plate_2 diningtable_3)
    (inReceptacle pot_1 stoveburner_4)
    (inReceptacle potato_2 sinkbasin_1)
    (inReceptacle saltshaker_1 cabinet_2)
    (inReceptacle saltshaker_2 diningtable_3)
    (inReceptacle soapbottle_3 diningtable_3)
    (inReceptacle spoon_2 sinkbasin_1)
    (isFridge fridge_1)
    (isMicrowave microwave_1)
    (isReceptacle cabinet_1)
    (isReceptacle cabinet_2)
    (isReceptacle cabinet_3)
    (isReceptacle cabinet_4)
    (isReceptacle coffeemachine_1)
    (isReceptacle countertop_1)
    (isReceptacle diningtable_1)
    (isReceptacle diningtable_2)
    (isReceptacle diningtable_3)
    (isReceptacle drawer_1)
    (isReceptacle fridge_1)
    (isReceptacle garbagecan_1)
    (isReceptacle microwave_1)
    (isReceptacle sidetable_1)
    (isReceptacle sinkbasin_1)
    (isReceptacle stoveburner_1)
    (isReceptacle stoveburner_2)
    (isReceptacle stoveburner_3)
    (isReceptacle stoveburner_4)
    (isReceptacle toaster_1)
    (isSink sinkbasin_1)
    (openable cabinet_1)
    (openable cabinet_2)
    (openable cabinet_3)
    (openable cabinet_4)
    (openable drawer_1)
    (openable fridge_1)
    (openable microwave_1)
    (opened cabinet_1)
    (opened cabinet_2)
    (opened cabinet_3)
    (opened cabinet_4)
  )
  (:goal (exists (?t - knife ?r - sidetable) (and (inReceptacle ?t ?r) (isClean ?t))))
)
