; json_2.1.1/train/pick_cool_then_place_in_recep-Pot-None-Shelf-7/trial_T20190907_025034_867100/game.tw-pddl, mid: 50% of receptacles seen
(define (problem cool-07-mid)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    book_1 - book
    bowl_1 - bowl
    bread_1 - bread
    cabinet_1 cabinet_10 cabinet_11 cabinet_12 cabinet_13 cabinet_2 cabinet_3 cabinet_4 cabinet_5 cabinet_6 cabinet_7 cabinet_8 cabinet_9 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 countertop_2 - countertop
    cup_1 - cup
    diningtable_1 - diningtable
    dishsponge_2 - dishsponge
    drawer_1 drawer_2 drawer_3 drawer_4 - drawer
    egg_1 - egg
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    microwave_1 - microwave
    pan_2 - pan
    plate_2 - plate
    pot_1 - pot
    potato_1 - potato
    saltshaker_1 saltshaker_2 - saltshaker
    shelf_1 shelf_2 shelf_3 - shelf
    sink_1 - sink
    sinkbasin_1 - sinkbasin
    statue_1 statue_2 - statue
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    toaster_1 - toaster
    tomato_1 - tomato
    vase_2 - vase
    winebottle_1 - winebottle
  )
  (:init
    (atReceptacleLocation countertop_2)
    (handEmpty)
    (inReceptacle book_1 countertop_2)
    (inReceptacle bowl_1 countertop_2)
    (inReceptacle bread_1 countertop_2)
    (inReceptacle cup_1 cabinet_7)
    (inReceptacle dishsponge_2 garbagecan_1)
    (inReceptacle egg_1 countertop_2)
    (inReceptacle pan_2 stoveburner_4)
    (inReceptacle plate_2 cabinet_5)
    (inReceptacle pot_1 countertop_2)
    (inReceptacle potato_1 microwave_1)
    (inReceptacle saltshaker_1 cabinet_1)
    (inReceptacle saltshaker_2 countertop_1)
    (inReceptacle sink_1 countertop_2)
    (inReceptacle statue_1 countertop_2)
    (inReceptacle statue_2 countertop_2)
    (inReceptacle tomato_1 countertop_1)
    (inReceptacle vase_2 cabinet_13)
    (inReceptacle winebottle_1 cabinet_12)
    (isFridge fridge_1)
    (isMicrowave microwave_1)
    (isReceptacle cabinet_1)
    (isReceptacle cabinet_10)
    (isReceptacle cabinet_11)
    (isReceptacle cabinet_12)
    (isReceptacle cabinet_13)
    (isReceptacle cabinet_2)
    (isReceptacle cabinet_3)
    (isReceptacle cabinet_4)
    (isReceptacle cabinet_5)
    (isReceptacle cabinet_6)
    (isReceptacle cabinet_7)
    (isReceptacle cabinet_8)
    (isReceptacle cabinet_9)
    (isReceptacle coffeemachine_1)
    (isReceptacle countertop_1)
    (isReceptacle countertop_2)
    (isReceptacle diningtable_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle drawer_4)
    (isReceptacle fridge_1)
    (isReceptacle garbagecan_1)
    (isReceptacle microwave_1)
    (isReceptacle shelf_1)
    (isReceptacle shelf_2)
    (isReceptacle shelf_3)
    (isReceptacle sinkbasin_1)
    (isReceptacle stoveburner_1)
    (isReceptacle stoveburner_2)
    (isReceptacle stoveburner_3)
    (isReceptacle stoveburner_4)
    (isReceptacle toaster_1)
    (isSink sinkbasin_1)
    (openable cabinet_1)
    (openable cabinet_10)
    (openable cabinet_11)
    (openable cabinet_12)
    (openable cabinet_13)
    (openable cabinet_2)
    (openable cabinet_3)
    (openable cabinet_4)
    (openable cabinet_5)
    (openable cabinet_6)
    (openable cabinet_7)
    (openable cabinet_8)
    (openable cabinet_9)
    (openable drawer_1)
    (openable drawer_2)
    (openable drawer_3)
    (openable drawer_4)
    (openable fridge_1)
    (openable microwave_1)
    (opened cabinet_1)
    (opened cabinet_10)
    (opened cabinet_12)
    (opened cabinet_13)
    (opened cabinet_3)
    (opened cabinet_4)
    (opened cabinet_5)
    (opened cabinet_7)
    (opened cabinet_9)
    (opened drawer_1)
    (opened drawer_2)
    (opened microwave_1)
  )
  (:goal (exists (?t - pot ?r - shelf) (and (inReceptacle ?t ?r) (isCool ?t))))
)
