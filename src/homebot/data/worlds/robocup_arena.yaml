# robocup_arena: a RoboCup@Home-style arena (five rooms, 23 placements, 44 objects in
# seven categories, ten people) for the language development set (benchmarks/language.py).
# Names follow the competition's lists (2019 and 2024 arenas); furniture stands along the
# walls, 0.05 m off them, 0.6 m apart, clear of the doors.
name: robocup_arena
speaker: jane

categories:
  - {name: object, graspable: true}
  - {name: drink, parent: object, priors: [kitchen_counter, refrigerator, bar, dining_table]}
  - {name: fruit, parent: object, priors: [dining_table, kitchen_table, refrigerator]}
  - {name: snack, parent: object, priors: [coffee_table, side_table, pantry]}
  - {name: food, parent: object, priors: [pantry, kitchen_counter, kitchen_table]}
  - {name: dish, parent: object, priors: [dishwasher, sink, kitchen_table, sideboard]}
  - {name: cleaning_supply, parent: object, priors: [sink, storage_rack, dresser]}
  - {name: toy, parent: object, priors: [bookshelf, office_shelf, bedside_table]}
  - {name: cola, parent: drink}
  - {name: milk, parent: drink}
  - {name: orange_juice, parent: drink}
  - {name: red_wine, parent: drink}
  - {name: iced_tea, parent: drink}
  - {name: tropical_juice, parent: drink}
  - {name: water, parent: drink}
  - {name: apple, parent: fruit}
  - {name: pear, parent: fruit}
  - {name: lemon, parent: fruit}
  - {name: peach, parent: fruit}
  - {name: banana, parent: fruit}
  - {name: strawberry, parent: fruit}
  - {name: plum, parent: fruit}
  - {name: crackers, parent: snack}
  - {name: pringles, parent: snack}
  - {name: cornflakes, parent: snack}
  - {name: chocolate_bar, parent: snack}
  - {name: cookies, parent: snack}
  - {name: tuna, parent: food}
  - {name: sugar, parent: food}
  - {name: tomato_soup, parent: food}
  - {name: mustard, parent: food}
  - {name: spam, parent: food}
  - {name: noodles, parent: food}
  - {name: plate, parent: dish}
  - {name: bowl, parent: dish}
  - {name: cup, parent: dish}
  - {name: fork, parent: dish}
  - {name: spoon, parent: dish}
  - {name: knife, parent: dish}
  - {name: mug, parent: dish}
  - {name: sponge, parent: cleaning_supply}
  - {name: cleanser, parent: cleaning_supply}
  - {name: soap, parent: cleaning_supply}
  - {name: brush, parent: cleaning_supply}
  - {name: rubiks_cube, parent: toy}
  - {name: soccer_ball, parent: toy}
  - {name: dice, parent: toy}
  - {name: tennis_ball, parent: toy}
  - {name: teddy_bear, parent: toy}

rooms:
  - {name: kitchen, rect: [0.0, 0.0, 6.0, 5.0]}
  - {name: dining_room, rect: [6.0, 0.0, 12.0, 5.0]}
  - {name: living_room, rect: [12.0, 0.0, 18.0, 5.0]}
  - {name: office, rect: [0.0, 5.0, 9.0, 10.0]}
  - {name: bedroom, rect: [9.0, 5.0, 18.0, 10.0]}

doors:
  - {name: kitchen_dining_room, rooms: [kitchen, dining_room], rect: [5.875, 2.0, 6.125, 3.0], state: open}
  - {name: dining_room_living_room, rooms: [dining_room, living_room], rect: [11.875, 2.0, 12.125, 3.0], state: open}
  - {name: kitchen_office, rooms: [kitchen, office], rect: [2.6, 4.875, 3.4, 5.125], state: open}
  - {name: living_room_bedroom, rooms: [living_room, bedroom], rect: [14.6, 4.875, 15.4, 5.125], state: open}
  - {name: office_bedroom, rooms: [office, bedroom], rect: [8.875, 7.0, 9.125, 8.0], state: open}

locations:
  - {name: kitchen_table, kind: table, room: kitchen, rect: [0.30, 0.05, 1.10, 0.65], height: 0.75}
  - {name: kitchen_counter, kind: counter, room: kitchen, rect: [1.70, 0.05, 2.50, 0.65], height: 0.9}
  - {name: refrigerator, kind: refrigerator, room: kitchen, rect: [3.10, 0.05, 3.90, 0.65], height: 1.8}
  - {name: pantry, kind: cabinet, room: kitchen, rect: [4.50, 0.05, 5.30, 0.65], height: 1.8}
  - {name: dishwasher, kind: dishwasher, room: kitchen, rect: [0.30, 4.35, 1.10, 4.95], height: 0.85}
  - {name: sink, kind: sink, room: kitchen, rect: [1.70, 4.35, 2.50, 4.95], height: 0.85}
  - {name: microwave, kind: microwave, room: kitchen, rect: [4.50, 4.35, 5.30, 4.95], height: 0.3}
  - {name: dining_table, kind: table, room: dining_room, rect: [6.30, 0.05, 7.10, 0.65], height: 0.75}
  - {name: sideboard, kind: cabinet, room: dining_room, rect: [7.70, 0.05, 8.50, 0.65], height: 0.9}
  - {name: bar, kind: bar, room: dining_room, rect: [9.10, 0.05, 9.90, 0.65], height: 1.0}
  - {name: storage_rack, kind: shelf, room: dining_room, rect: [10.50, 0.05, 11.30, 0.65], height: 1.6}
  - {name: coat_rack, kind: rack, room: dining_room, rect: [6.30, 4.35, 7.10, 4.95], height: 1.8, placement: false}
  - {name: sofa, kind: sofa, room: living_room, rect: [12.30, 0.05, 13.10, 0.65], height: 0.45}
  - {name: coffee_table, kind: table, room: living_room, rect: [13.70, 0.05, 14.50, 0.65], height: 0.45}
  - {name: tv_stand, kind: cabinet, room: living_room, rect: [15.10, 0.05, 15.90, 0.65], height: 0.5}
  - {name: bookshelf, kind: shelf, room: living_room, rect: [16.50, 0.05, 17.30, 0.65], height: 1.8}
  - {name: side_table, kind: table, room: living_room, rect: [12.30, 4.35, 13.10, 4.95], height: 0.6}
  - {name: armchair, kind: chair, room: living_room, rect: [13.70, 4.35, 14.50, 4.95], height: 0.45, placement: false}
  - {name: desk, kind: desk, room: office, rect: [0.30, 5.05, 1.10, 5.65], height: 0.75}
  - {name: office_shelf, kind: shelf, room: office, rect: [1.70, 5.05, 2.50, 5.65], height: 1.8}
  - {name: filing_cabinet, kind: cabinet, room: office, rect: [4.50, 5.05, 5.30, 5.65], height: 1.0}
  - {name: printer_table, kind: table, room: office, rect: [5.90, 5.05, 6.70, 5.65], height: 0.7}
  - {name: potted_plant, kind: plant, room: office, rect: [7.30, 5.05, 8.10, 5.65], height: 1.2, placement: false}
  - {name: bed, kind: bed, room: bedroom, rect: [9.30, 5.05, 10.10, 5.65], height: 0.5}
  - {name: bedside_table, kind: table, room: bedroom, rect: [10.70, 5.05, 11.50, 5.65], height: 0.5}
  - {name: dresser, kind: cabinet, room: bedroom, rect: [12.10, 5.05, 12.90, 5.65], height: 0.9}
  - {name: wardrobe, kind: wardrobe, room: bedroom, rect: [13.50, 5.05, 14.30, 5.65], height: 2.0, placement: false}

# Offsets are from the centre of the location's top; sizes are [w, d, h].
objects:
  - {name: cola1, category: cola, location: bar, size: [0.07, 0.07, 0.12], offset: [-0.25, 0.0]}
  - {name: milk1, category: milk, location: refrigerator, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: orange_juice1, category: orange_juice, location: refrigerator, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: red_wine1, category: red_wine, location: sideboard, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: iced_tea1, category: iced_tea, location: kitchen_counter, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: tropical_juice1, category: tropical_juice, location: dining_table, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: water1, category: water, location: desk, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: apple1, category: apple, location: dining_table, size: [0.07, 0.07, 0.12], offset: [-0.25, 0.0]}
  - {name: pear1, category: pear, location: kitchen_table, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: lemon1, category: lemon, location: refrigerator, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: peach1, category: peach, location: coffee_table, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: banana1, category: banana, location: bedside_table, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: strawberry1, category: strawberry, location: dining_table, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: plum1, category: plum, location: kitchen_table, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: crackers1, category: crackers, location: coffee_table, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: pringles1, category: pringles, location: side_table, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: cornflakes1, category: cornflakes, location: pantry, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: chocolate_bar1, category: chocolate_bar, location: tv_stand, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: cookies1, category: cookies, location: desk, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: tuna1, category: tuna, location: pantry, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: sugar1, category: sugar, location: kitchen_counter, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: tomato_soup1, category: tomato_soup, location: pantry, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: mustard1, category: mustard, location: kitchen_table, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: spam1, category: spam, location: storage_rack, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: noodles1, category: noodles, location: microwave, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: plate1, category: plate, location: dishwasher, size: [0.14, 0.14, 0.03], offset: [-0.20, 0.0]}
  - {name: bowl1, category: bowl, location: sink, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: cup1, category: cup, location: kitchen_table, size: [0.07, 0.07, 0.12], offset: [-0.25, 0.0]}
  - {name: fork1, category: fork, location: sideboard, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: spoon1, category: spoon, location: dining_table, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: knife1, category: knife, location: dishwasher, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: mug1, category: mug, location: printer_table, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: sponge1, category: sponge, location: sink, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: cleanser1, category: cleanser, location: storage_rack, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: soap1, category: soap, location: dresser, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: brush1, category: brush, location: filing_cabinet, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: rubiks_cube1, category: rubiks_cube, location: office_shelf, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: soccer_ball1, category: soccer_ball, location: bed, size: [0.15, 0.15, 0.15], offset: [-0.20, 0.0]}
  - {name: dice1, category: dice, location: bookshelf, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: tennis_ball1, category: tennis_ball, location: sofa, size: [0.07, 0.07, 0.12], offset: [-0.20, 0.0]}
  - {name: teddy_bear1, category: teddy_bear, location: bed, size: [0.15, 0.1, 0.2], offset: [-0.20, 0.0]}
  - {name: apple2, category: apple, location: kitchen_table, size: [0.07, 0.07, 0.12], offset: [0.25, 0.0]}
  - {name: cola2, category: cola, location: refrigerator, size: [0.07, 0.07, 0.12], offset: [0.25, 0.0]}
  - {name: cup2, category: cup, location: dishwasher, size: [0.07, 0.07, 0.12], offset: [0.25, 0.0]}

people:
  - {name: jane, room: office, pose: [4.0, 7.5, 0.0]}
  - {name: adel, room: kitchen, pose: [3.0, 2.5, 0.0]}
  - {name: angel, room: dining_room, pose: [9.0, 2.5, 0.0]}
  - {name: axel, room: living_room, pose: [15.0, 2.5, 0.0]}
  - {name: charlie, room: bedroom, pose: [13.0, 7.5, 0.0]}
  - {name: jules, room: office, pose: [6.0, 7.5, 0.0]}
  - {name: morgan, room: bedroom, pose: [16.0, 7.5, 0.0]}
  - {name: paris, room: living_room, pose: [13.5, 2.0, 0.0]}
  - {name: robin, room: kitchen, pose: [1.5, 2.5, 0.0]}
  - {name: simone, room: dining_room, pose: [7.5, 2.5, 0.0]}

robot: {room: office, pose: [2.0, 7.5, 0.0]}
