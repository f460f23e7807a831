; json_2.1.1/train/pick_clean_then_place_in_recep-Apple-None-DiningTable-4/trial_T20190908_104413_450768/game.tw-pddl, the apple_1 already clean in place
(define (problem satisfied-clean)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    apple_1 apple_2 apple_3 apple_4 - apple
    bowl_1 - bowl
    bread_1 - bread
    butterknife_1 butterknife_2 butterknife_3 - butterknife
    cabinet_1 cabinet_2 - cabinet
    coffeemachine_1 - coffeemachine
    countertop_1 countertop_2 countertop_3 - countertop
    cup_1 cup_2 - cup
    diningtable_1 - diningtable
    dishsponge_1 - dishsponge
    drawer_1 drawer_2 drawer_3 drawer_4 drawer_5 drawer_6 - drawer
    egg_1 egg_2 - egg
    fork_1 fork_2 - fork
    fridge_1 - fridge
    garbagecan_1 - garbagecan
    houseplant_1 - houseplant
    knife_1 - knife
    ladle_1 - ladle
    lettuce_1 - lettuce
    lightswitch_1 - lightswitch
    microwave_1 - microwave
    mug_1 - mug
    pan_1 - pan
    peppershaker_1 - peppershaker
    plate_1 plate_2 plate_3 - plate
    pot_1 pot_2 pot_3 - pot
    potato_1 - potato
    saltshaker_1 - saltshaker
    sink_1 - sink
    sinkbasin_1 - sinkbasin
    soapbottle_1 soapbottle_2 - soapbottle
    spatula_1 spatula_2 spatula_3 - spatula
    spoon_1 spoon_2 - spoon
    stoveburner_1 stoveburner_2 stoveburner_3 stoveburner_4 - stoveburner
    stoveknob_1 stoveknob_2 stoveknob_3 stoveknob_4 - stoveknob
    toaster_1 - toaster
    tomato_1 - tomato
    window_1 window_2 - window
  )
  (:init
    (handEmpty)
    (inReceptacle apple_1 diningtable_1)
    (inReceptacle apple_2 fridge_1)
    (inReceptacle apple_3 fridge_1)
    (inReceptacle apple_4 microwave_1)
    (inReceptacle bowl_1 cabinet_1)
    (inReceptacle bread_1 diningtable_1)
    (inReceptacle butterknife_1 countertop_2)
    (inReceptacle butterknife_2 diningtable_1)
    (inReceptacle butterknife_3 countertop_3)
    (inReceptacle cup_1 fridge_1)
    (inReceptacle cup_2 sinkbasin_1)
    (inReceptacle dishsponge_1 countertop_2)
    (inReceptacle egg_1 garbagecan_1)
    (inReceptacle egg_2 microwave_1)
    (inReceptacle fork_1 countertop_2)
    (inReceptacle fork_2 diningtable_1)
    (inReceptacle houseplant_1 countertop_2)
    (inReceptacle knife_1 sinkbasin_1)
    (inReceptacle ladle_1 countertop_2)
    (inReceptacle lettuce_1 diningtable_1)
    (inReceptacle mug_1 diningtable_1)
    (inReceptacle pan_1 diningtable_1)
    (inReceptacle peppershaker_1 drawer_1)
    (inReceptacle plate_1 fridge_1)
    (inReceptacle plate_2 diningtable_1)
    (inReceptacle plate_3 diningtable_1)
    (inReceptacle pot_1 fridge_1)
    (inReceptacle pot_2 stoveburner_3)
    (inReceptacle pot_3 cabinet_2)
    (inReceptacle potato_1 sinkbasin_1)
    (inReceptacle saltshaker_1 cabinet_2)
    (inReceptacle soapbottle_2 diningtable_1)
    (inReceptacle spatula_1 sinkbasin_1)
    (inReceptacle spatula_2 sinkbasin_1)
    (inReceptacle spatula_3 diningtable_1)
    (inReceptacle spoon_1 sinkbasin_1)
    (inReceptacle spoon_2 countertop_3)
    (inReceptacle tomato_1 diningtable_1)
    (isClean apple_1)
    (isFridge fridge_1)
    (isMicrowave microwave_1)
    (isReceptacle cabinet_1)
    (isReceptacle cabinet_2)
    (isReceptacle coffeemachine_1)
    (isReceptacle countertop_1)
    (isReceptacle countertop_2)
    (isReceptacle countertop_3)
    (isReceptacle diningtable_1)
    (isReceptacle drawer_1)
    (isReceptacle drawer_2)
    (isReceptacle drawer_3)
    (isReceptacle drawer_4)
    (isReceptacle drawer_5)
    (isReceptacle drawer_6)
    (isReceptacle fridge_1)
    (isReceptacle garbagecan_1)
    (isReceptacle microwave_1)
    (isReceptacle sinkbasin_1)
    (isReceptacle stoveburner_1)
    (isReceptacle stoveburner_2)
    (isReceptacle stoveburner_3)
    (isReceptacle stoveburner_4)
    (isReceptacle toaster_1)
    (isSink sinkbasin_1)
    (openable cabinet_1)
    (openable cabinet_2)
    (openable drawer_1)
    (openable drawer_2)
    (openable drawer_3)
    (openable drawer_4)
    (openable drawer_5)
    (openable drawer_6)
    (openable fridge_1)
    (openable microwave_1)
  )
  (:goal (exists (?t - apple ?r - diningtable) (and (inReceptacle ?t ?r) (isClean ?t))))
)
