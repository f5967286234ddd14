# The smoke suite: about 50 quick episodes (2 hand-written, 48 generated).
name: smoke
description: quick check of the whole evaluation path on small generated homes
planners: [asp]
seeds: 1
levels:
  none: {}
  medium:
    stale: 0.1
    doors_closed: 0.1
    door_closing: 0.05
    people_move: 0.2
    window: [0, 200]
    action_failure: {pickup: 0.1, give: 0.05, moveIn: 0.05, moveTo: 0.05}
    miss: 0.1
    false_detection: 0.02
scenarios:
  - name: demo_beer
    world: kejia_home
    command: Bring a beer from the kitchen for me
    expect: ["held(beer, jamie)"]
    kind: bring
  - name: demo_beer_misplaced
    world: kejia_home
    command: Bring a beer from the kitchen for me
    expect: ["held(beer, jamie)"]
    kind: bring
    level: medium
    uncertainty:
      misplaced: [{object: beer1, locations: {kitchen_table: 0.5}}]
      miss: 0.1
generate:
  homes: {count: 4, rooms: [4, 7], objects_per_room: [2, 3], seed: 11}
  commands: {per_home: 6}
  levels: [none, medium]
  beliefs: map_and_people
  budget: {max_sim_time: 1800, max_replans: 10, cpu_time: 60}
