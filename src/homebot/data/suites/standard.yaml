# The standard suite: 1000 episodes over 50 generated homes (4 to 24 rooms),
# 5 GPSR-style commands each, at four graded uncertainty levels; 'all' switches
# every uncertainty on (the robustness run uses it: bench(..., level="all")).
name: standard
description: generated homes and GPSR-style commands with graded uncertainty
planners: [asp]
seeds: 1
levels:
  none: {}
  low:
    stale: 0.05
    doors_closed: 0.05
    window: [0, 300]
    action_failure: {pickup: 0.05, give: 0.02, moveIn: 0.02, moveTo: 0.02}
    miss: 0.05
  medium:
    stale: 0.1
    doors_closed: 0.1
    door_closing: 0.05
    people_move: 0.2
    window: [0, 300]
    action_failure: {pickup: 0.1, give: 0.05, moveIn: 0.05, moveTo: 0.05}
    miss: 0.1
    false_detection: 0.02
  high:
    stale: 0.2
    doors_closed: 0.2
    doors_locked: 0.05
    door_closing: 0.1
    people_move: 0.5
    window: [0, 300]
    action_failure: {pickup: 0.2, give: 0.1, moveIn: 0.1, moveTo: 0.1, findObj: 0.05, open: 0.1}
    miss: 0.2
    false_detection: 0.05
  all:
    stale: 0.3
    doors_closed: 0.3
    doors_locked: 0.1
    door_closing: 0.2
    people_move: 0.7
    window: [0, 400]
    action_failure:
      {pickup: 0.25, putdown: 0.1, give: 0.15, moveIn: 0.15, moveTo: 0.15,
       findObj: 0.1, findPerson: 0.1, open: 0.2}
    miss: 0.3
    false_detection: 0.1
generate:
  homes: {count: 50, rooms: [4, 24], objects_per_room: [1, 3], seed: 2024}
  commands: {per_home: 5}
  levels: [none, low, medium, high]
  beliefs: map_and_people
  budget: {max_sim_time: 2400, max_replans: 12, cpu_time: 600}
