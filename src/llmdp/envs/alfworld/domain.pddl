;; The ALFWorld domain at LLM-DP's level of abstraction: receptacles are places, items sit in them.
;; Preconditions follow the game's own pddl_domain and were checked by playing the text engine:
;; take/put need an openable receptacle opened; heat/cool work with the microwave/fridge closed;
;; only sinkbasins clean; one item in hand; lamps cannot be taken, and "use" needs the lamp on the
;; receptacle the agent is at (open or not). handEmpty is internal: derived from the absence of
;; holds by llmdp.pddl.domain.derived_facts, never written by callers.
(define (domain alfred)
  (:requirements :typing :negative-preconditions :disjunctive-preconditions :equality
                 :existential-preconditions :conditional-effects :universal-preconditions)
  (:types
    receptacle item - object
    armchair bathtubbasin bed cabinet cart coffeemachine coffeetable countertop desk
    diningtable drawer dresser fridge garbagecan handtowelholder laundryhamper microwave
    ottoman paintinghanger safe shelf sidetable sinkbasin sofa stoveburner toaster toilet
    toiletpaperhanger towelholder tvstand - receptacle
    alarmclock apple baseballbat basketball bathtub blinds book boots bowl box bread
    butterknife candle cd cellphone chair cloth creditcard cup curtains desklamp dishsponge
    egg floorlamp footstool fork glassbottle handtowel houseplant kettle keychain knife ladle
    laptop laundryhamperlid lettuce lightswitch mirror mug newspaper painting pan papertowel
    papertowelroll pen pencil peppershaker pillow plate plunger poster pot potato
    remotecontrol saltshaker scrubbrush showerdoor showerglass sink soapbar soapbottle spatula
    spoon spraybottle statue stoveknob teddybear television tennisracket tissuebox toiletpaper
    toiletpaperroll tomato towel vase watch wateringcan window winebottle - item
  )
  (:predicates
    (atReceptacleLocation ?r - receptacle) ; the agent is at receptacle ?r
    (inReceptacle ?o - item ?r - receptacle) ; item ?o is in or on receptacle ?r
    (openable ?r - receptacle) ; ?r opens and closes
    (opened ?r - receptacle) ; ?r is open
    (isReceptacle ?r - receptacle) ; ?r is a fixed receptacle
    (isLight ?o - item) ; ?o is a light source
    (examined ?o - item ?l - item) ; ?o was looked at under light ?l
    (holds ?o - item) ; the agent holds ?o
    (isClean ?o - item) ; ?o was cleaned in a sink
    (isHot ?o - item) ; ?o was heated
    (isCool ?o - item) ; ?o was cooled
    (isSink ?r - receptacle) ; ?r is a sink basin
    (isMicrowave ?r - receptacle) ; ?r is a microwave
    (isFridge ?r - receptacle) ; ?r is a fridge
    (handEmpty) ; internal: the agent holds nothing
  )

  (:action GotoReceptacle
    :parameters (?r - receptacle)
    :precondition (not (atReceptacleLocation ?r))
    :effect (and (atReceptacleLocation ?r)
                 (forall (?x - receptacle)
                   (when (not (= ?x ?r)) (not (atReceptacleLocation ?x))))))

  (:action OpenReceptacle
    :parameters (?r - receptacle)
    :precondition (and (openable ?r) (atReceptacleLocation ?r) (not (opened ?r)))
    :effect (opened ?r))

  (:action CloseReceptacle
    :parameters (?r - receptacle)
    :precondition (and (openable ?r) (atReceptacleLocation ?r) (opened ?r))
    :effect (not (opened ?r)))

  (:action PickupObjectFromReceptacle
    :parameters (?o - item ?r - receptacle)
    :precondition (and (atReceptacleLocation ?r) (inReceptacle ?o ?r) (not (isLight ?o))
                       (handEmpty) (or (not (openable ?r)) (opened ?r)))
    :effect (and (not (inReceptacle ?o ?r)) (holds ?o) (not (handEmpty))))

  (:action PutObject
    :parameters (?o - item ?r - receptacle)
    :precondition (and (atReceptacleLocation ?r) (holds ?o) (or (not (openable ?r)) (opened ?r)))
    :effect (and (inReceptacle ?o ?r) (not (holds ?o)) (handEmpty)))

  (:action CleanObject
    :parameters (?o - item ?r - receptacle)
    :precondition (and (isSink ?r) (atReceptacleLocation ?r) (holds ?o))
    :effect (isClean ?o))

  (:action HeatObject
    :parameters (?o - item ?r - receptacle)
    :precondition (and (isMicrowave ?r) (atReceptacleLocation ?r) (holds ?o))
    :effect (and (isHot ?o) (not (isCool ?o))))

  (:action CoolObject
    :parameters (?o - item ?r - receptacle)
    :precondition (and (isFridge ?r) (atReceptacleLocation ?r) (holds ?o))
    :effect (and (isCool ?o) (not (isHot ?o))))

  (:action examineObjectInLight
    :parameters (?o - item ?l - item ?r - receptacle)
    :precondition (and (isLight ?l) (holds ?o) (atReceptacleLocation ?r) (inReceptacle ?l ?r)
                       (or (not (openable ?r)) (opened ?r))) ; no lamp is lit through a door
    :effect (examined ?o ?l))
)
