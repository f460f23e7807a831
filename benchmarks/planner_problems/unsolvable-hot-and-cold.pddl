; hand-made kitchen: heating undoes cooling and back
(define (problem unsolvable-hot-and-cold)
  (:domain alfred)
  (:requirements :typing :negative-preconditions :equality :existential-preconditions)
  (:objects
    apple_1 - apple
    cabinet_1 - cabinet
    countertop_1 - countertop
    fridge_1 - fridge
    microwave_1 - microwave
    sinkbasin_1 - sinkbasin
  )
  (:init
    (handEmpty)
    (inReceptacle apple_1 countertop_1)
    (isFridge fridge_1)
    (isMicrowave microwave_1)
    (isReceptacle cabinet_1)
    (isReceptacle countertop_1)
    (isReceptacle fridge_1)
    (isReceptacle microwave_1)
    (isReceptacle sinkbasin_1)
    (isSink sinkbasin_1)
    (openable cabinet_1)
    (openable fridge_1)
    (openable microwave_1)
  )
  (:goal (exists (?t - apple) (and (isHot ?t) (isCool ?t))))
)
