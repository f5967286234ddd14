# kejia_home: the seven-room home of the seed paper (figure 1), in metres.
#
# The only shortest route from the study to the kitchen is
# study -> corridor1 -> living_room -> kitchen (three doors); a longer one runs
# through the dining_room. Furniture stands 5 cm off the walls, keeps at least
# 0.8 m of free floor in front and 0.9 m between pieces, and leaves every door
# opening clear. The category catalogue below is also the one the home
# generator (homebot.eval.homes) uses.
name: kejia_home
speaker: jamie

categories:
  - {name: object, graspable: true}
  - {name: food, parent: object, priors: [cupboard, kitchen_table, dining_table]}
  - {name: drink, parent: object, priors: [kitchen_table, cupboard, refrigerator, dining_table, tea_table]}
  - {name: fruit, parent: object, priors: [dining_table, kitchen_table, refrigerator]}
  - {name: container, parent: object, priors: [kitchen_table, cupboard, sink, dining_table]}
  - {name: bread, parent: food}
  - {name: biscuit, parent: food}
  - {name: chips, parent: food}
  - {name: beer, parent: drink}
  - {name: coke, parent: drink}
  - {name: juice, parent: drink}
  - {name: water, parent: drink}
  - {name: apple, parent: fruit}
  - {name: orange, parent: fruit}
  - {name: banana, parent: fruit}
  - {name: cup, parent: container}
  - {name: bottle, parent: container}
  - {name: bowl, parent: container}
  - {name: plate, parent: container}

rooms:
  - {name: kitchen, rect: [-8.5, -1.3, -5.5, 4.35]}
  - {name: living_room, rect: [-5.5, -1.3, 0.0, 4.35]}
  - {name: corridor1, rect: [0.0, -4.0, 1.5, 4.35]}
  - {name: study, rect: [1.5, 0.5, 5.5, 4.35]}
  - {name: bedroom, rect: [1.5, -4.0, 5.5, 0.5]}
  - {name: dining_room, rect: [-5.5, -4.0, 0.0, -1.3]}
  - {name: bathroom, rect: [-8.5, -4.0, -5.5, -1.3]}

# Each door is 0.25 m thick and straddles the wall it opens.
doors:
  - {name: study_corridor1, rooms: [corridor1, study], rect: [1.375, 2.2, 1.625, 3.4], state: open}
  - {name: bedroom_corridor1, rooms: [bedroom, corridor1], rect: [1.375, -2.2, 1.625, -1.0], state: open}
  - {name: living_room_corridor1, rooms: [corridor1, living_room], rect: [-0.125, 1.0, 0.125, 2.2], state: open}
  # as in the paper's map-editor example
  - {name: living_room_kitchen, rooms: [kitchen, living_room], rect: [-5.55, 0.8, -5.3, 2.05], state: open}
  - {name: living_room_dining_room, rooms: [dining_room, living_room], rect: [-3.0, -1.425, -1.8, -1.175], state: open}
  - {name: dining_room_corridor1, rooms: [corridor1, dining_room], rect: [-0.125, -3.2, 0.125, -2.0], state: open}
  - {name: bathroom_dining_room, rooms: [bathroom, dining_room], rect: [-5.625, -3.2, -5.375, -2.0], state: open}

locations:
  # kitchen
  - {name: kitchen_table, kind: table, room: kitchen, rect: [-7.4, -0.5, -6.2, 0.3], height: 0.75}
  - {name: cupboard, kind: cupboard, room: kitchen, rect: [-8.45, 2.95, -7.75, 4.1], height: 0.9}
  - {name: refrigerator, kind: refrigerator, room: kitchen, rect: [-8.45, 1.3, -7.75, 2.0], height: 1.8}
  - {name: oven, kind: oven, room: kitchen, rect: [-6.75, 3.65, -6.15, 4.3], height: 0.9, placement: false}
  # living room
  - {name: sofa, kind: sofa, room: living_room, rect: [-4.0, 3.45, -2.0, 4.3], height: 0.45, placement: false}
  - {name: tea_table, kind: tea_table, room: living_room, rect: [-3.5, 1.8, -2.5, 2.4], height: 0.45}
  - {name: tv_cabinet, kind: cabinet, room: living_room, rect: [-5.0, -1.25, -3.6, -0.8], height: 0.5}
  # dining room
  - {name: dining_table, kind: table, room: dining_room, rect: [-3.4, -3.1, -1.8, -2.2], height: 0.75}
  # study
  - {name: desk, kind: desk, room: study, rect: [3.2, 3.7, 4.4, 4.3], height: 0.75}
  - {name: bookshelf, kind: shelf, room: study, rect: [5.1, 1.9, 5.45, 2.8], height: 1.8}
  # bedroom
  - {name: bed, kind: bed, room: bedroom, rect: [3.45, -2.0, 5.45, -0.4], height: 0.5}
  - {name: wardrobe, kind: wardrobe, room: bedroom, rect: [1.9, -3.95, 3.1, -3.35], height: 2.0, placement: false}
  - {name: nightstand, kind: nightstand, room: bedroom, rect: [5.0, -3.45, 5.45, -2.95], height: 0.5}
  # bathroom
  - {name: sink, kind: sink, room: bathroom, rect: [-7.3, -1.8, -6.7, -1.35], height: 0.85}
  - {name: bathtub, kind: bathtub, room: bathroom, rect: [-8.45, -3.95, -6.75, -3.2], height: 0.55, placement: false}
  # corridor
  - {name: shoe_cabinet, kind: cabinet, room: corridor1, rect: [0.1, 3.9, 1.3, 4.3], height: 1.0}

# Offsets are from the centre of the location's top; sizes are [w, d, h].
objects:
  # the kitchen table of the paper: one cup, one bottle, one bowl - no beer
  - {name: cup1, category: cup, location: kitchen_table, size: [0.08, 0.08, 0.1], offset: [-0.3, 0.1]}
  - {name: bottle1, category: bottle, location: kitchen_table, size: [0.07, 0.07, 0.25], offset: [0.0, -0.1]}
  - {name: bowl1, category: bowl, location: kitchen_table, size: [0.15, 0.15, 0.07], offset: [0.3, 0.1]}
  # the cupboard of the paper: two cokes and one beer
  - {name: coke1, category: coke, location: cupboard, size: [0.066, 0.066, 0.12], offset: [0.0, -0.3]}
  - {name: coke2, category: coke, location: cupboard, size: [0.066, 0.066, 0.12], offset: [0.0, 0.0]}
  - {name: beer1, category: beer, location: cupboard, size: [0.066, 0.066, 0.12], offset: [0.0, 0.3]}
  - {name: juice1, category: juice, location: refrigerator, size: [0.095, 0.06, 0.2], offset: [0.0, 0.0]}
  - {name: apple1, category: apple, location: dining_table, size: [0.08, 0.08, 0.08], offset: [-0.5, 0.1]}
  - {name: orange1, category: orange, location: dining_table, size: [0.08, 0.08, 0.08], offset: [-0.3, -0.1]}
  # wider than the 0.16 m gripper opening
  - {name: plate1, category: plate, location: dining_table, size: [0.22, 0.22, 0.02], offset: [0.1, 0.0]}
  - {name: bread1, category: bread, location: dining_table, size: [0.25, 0.12, 0.1], offset: [0.5, 0.15]}
  - {name: biscuit1, category: biscuit, location: tea_table, size: [0.2, 0.06, 0.05], offset: [-0.2, 0.0]}
  - {name: chips1, category: chips, location: tea_table, size: [0.15, 0.08, 0.22], offset: [0.2, 0.0]}
  - {name: water1, category: water, location: desk, size: [0.065, 0.065, 0.22], offset: [0.4, 0.0]}
  - {name: banana1, category: banana, location: nightstand, size: [0.18, 0.04, 0.04], offset: [0.0, 0.0]}

people:
  # standing in free floor, facing the study door
  - {name: jamie, room: study, pose: [4.3, 1.5, 2.71]}
  - {name: alex, room: bedroom, pose: [2.2, -0.1, 0.0]}

robot: {room: study, pose: [2.5, 3.6, 0.0]}
