# Generated part of the language development set: do not edit by hand.
# Regenerate with scripts/make_language_devset.py (see its docstring for the
# generators, the seeds and how the expected frames are derived from the grammar).
- world: robocup_arena
  source: commandgenerator2024
  text: give me a rubiks cube from the coffee table
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, rubiks_cube, coffee_table, jane), number(1, rubiks_cube)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a dish in the office then grasp it and give it to me
  skeleton: locate a {C#0} in the {R#1} then grasp it and give it to me
  frames:
  - action(robot, find, dish, office, none), number(1, dish)
  - action(robot, get, dish, office, jane), number(1, dish)
- world: robocup_arena
  source: commandgenerator2024
  text: find a water in the office then grasp it and bring it to Adel in the office
  skeleton: find a {O#0} in the {R#1} then grasp it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, find, water, office, none), number(1, water)
  - action(robot, get, water, office, adel), number(1, water), person_room(adel, office)
- world: robocup_arena
  source: commandgenerator2024
  text: get a drink from the pantry and bring it to Simone in the office
  skeleton: get a {C#0} from the {P#1} and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, get, drink, pantry, simone), number(1, drink), person_room(simone, office)
- world: robocup_arena
  source: commandgenerator2024
  text: fetch a toy from the storage rack and bring it to Morgan in the living room
  skeleton: fetch a {C#0} from the {P#1} and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, get, toy, storage_rack, morgan), number(1, toy), person_room(morgan, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the bedroom then locate a snack and get it and bring it to me
  skeleton: go to the {R#0} then locate a {C#1} and get it and bring it to me
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, find, snack, bedroom, none), number(1, snack)
  - action(robot, get, snack, bedroom, jane), number(1, snack)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a water from the bar
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, water, bar, jane), number(1, water)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the living room then locate a pear and take it and place it on the refrigerator
  skeleton: navigate to the {R#0} then locate a {O#1} and take it and place it on the {P#2}
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, find, pear, living_room, none), number(1, pear)
  - action(robot, put, pear, living_room, refrigerator), number(1, pear)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a knife from the storage rack
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, knife, storage_rack, jane), number(1, knife)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the wardrobe then find a strawberry and take it and place it on the kitchen table
  skeleton: navigate to the {L#0} then find a {O#1} and take it and place it on the {P#2}
  frames:
  - action(robot, go, none, none, wardrobe)
  - action(robot, find, strawberry, bedroom, none), number(1, strawberry)
  - action(robot, put, strawberry, bedroom, kitchen_table), number(1, strawberry)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a food in the dining room then get it and put it on the bar
  skeleton: look for a {C#0} in the {R#1} then get it and put it on the {P#2}
  frames:
  - action(robot, find, food, dining_room, none), number(1, food)
  - action(robot, put, food, dining_room, bar), number(1, food)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the bed then look for a cornflakes and fetch it and bring it to Adel in the living room
  skeleton: navigate to the {L#0} then look for a {O#1} and fetch it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, bed)
  - action(robot, find, cornflakes, bed, none), number(1, cornflakes)
  - action(robot, get, cornflakes, bed, adel), number(1, cornflakes), person_room(adel, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the pantry then find a toy and grasp it and give it to me
  skeleton: navigate to the {L#0} then find a {C#1} and grasp it and give it to me
  frames:
  - action(robot, go, none, none, pantry)
  - action(robot, find, toy, pantry, none), number(1, toy)
  - action(robot, get, toy, pantry, jane), number(1, toy)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a rubiks cube from the dishwasher
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, rubiks_cube, dishwasher, jane), number(1, rubiks_cube)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a cookies in the office then get it and deliver it to Angel in the office
  skeleton: locate a {O#0} in the {R#1} then get it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, find, cookies, office, none), number(1, cookies)
  - action(robot, get, cookies, office, angel), number(1, cookies), person_room(angel, office)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a drink in the dining room then grasp it and bring it to Robin in the dining room
  skeleton: look for a {C#0} in the {R#1} then grasp it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, find, drink, dining_room, none), number(1, drink)
  - action(robot, get, drink, dining_room, robin), number(1, drink), person_room(robin, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the kitchen then look for a fork and get it and give it to Adel in the dining room
  skeleton: navigate to the {R#0} then look for a {O#1} and get it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, fork, kitchen, none), number(1, fork)
  - action(robot, get, fork, kitchen, adel), number(1, fork), person_room(adel, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: take a drink from the sink and give it to Paris in the living room
  skeleton: take a {C#0} from the {P#1} and give it to {N#2} in the {R#3}
  frames:
  - action(robot, get, drink, sink, paris), number(1, drink), person_room(paris, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the living room then locate a pear and grasp it and deliver it to Adel in the kitchen
  skeleton: navigate to the {R#0} then locate a {O#1} and grasp it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, find, pear, living_room, none), number(1, pear)
  - action(robot, get, pear, living_room, adel), number(1, pear), person_room(adel, kitchen)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a soccer ball from the kitchen counter
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, soccer_ball, kitchen_counter, jane), number(1, soccer_ball)
- world: robocup_arena
  source: commandgenerator2024
  text: find a red wine in the dining room then take it and bring it to Jules in the dining room
  skeleton: find a {O#0} in the {R#1} then take it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, find, red_wine, dining_room, none), number(1, red_wine)
  - action(robot, get, red_wine, dining_room, jules), number(1, red_wine), person_room(jules, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a tomato soup from the kitchen table
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, tomato_soup, kitchen_table, jane), number(1, tomato_soup)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a cleaning supply in the bedroom then fetch it and give it to Simone in the bedroom
  skeleton: look for a {C#0} in the {R#1} then fetch it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, find, cleaning_supply, bedroom, none), number(1, cleaning_supply)
  - action(robot, get, cleaning_supply, bedroom, simone), number(1, cleaning_supply), person_room(simone, bedroom)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a tuna in the bedroom then fetch it and deliver it to me
  skeleton: look for a {O#0} in the {R#1} then fetch it and deliver it to me
  frames:
  - action(robot, find, tuna, bedroom, none), number(1, tuna)
  - action(robot, get, tuna, bedroom, jane), number(1, tuna)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a noodles from the pantry
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, noodles, pantry, jane), number(1, noodles)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the refrigerator then locate a lemon and fetch it and put it on the tv stand
  skeleton: go to the {L#0} then locate a {O#1} and fetch it and put it on the {P#2}
  frames:
  - action(robot, go, none, none, refrigerator)
  - action(robot, find, lemon, refrigerator, none), number(1, lemon)
  - action(robot, put, lemon, refrigerator, tv_stand), number(1, lemon)
- world: robocup_arena
  source: commandgenerator2024
  text: give me an iced tea from the bedside table
  skeleton: give me an {O#0} from the {P#1}
  frames:
  - action(robot, get, iced_tea, bedside_table, jane), number(1, iced_tea)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a drink in the office then get it and bring it to me
  skeleton: locate a {C#0} in the {R#1} then get it and bring it to me
  frames:
  - action(robot, find, drink, office, none), number(1, drink)
  - action(robot, get, drink, office, jane), number(1, drink)
- world: robocup_arena
  source: commandgenerator2024
  text: give me an iced tea from the dining table
  skeleton: give me an {O#0} from the {P#1}
  frames:
  - action(robot, get, iced_tea, dining_table, jane), number(1, iced_tea)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the kitchen then find a drink and take it and bring it to me
  skeleton: go to the {R#0} then find a {C#1} and take it and bring it to me
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, drink, kitchen, none), number(1, drink)
  - action(robot, get, drink, kitchen, jane), number(1, drink)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a pear in the kitchen then get it and give it to me
  skeleton: locate a {O#0} in the {R#1} then get it and give it to me
  frames:
  - action(robot, find, pear, kitchen, none), number(1, pear)
  - action(robot, get, pear, kitchen, jane), number(1, pear)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a soap from the kitchen counter
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, soap, kitchen_counter, jane), number(1, soap)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a cleanser from the coffee table
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, cleanser, coffee_table, jane), number(1, cleanser)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the sideboard then locate a dish and fetch it and bring it to Adel in the living room
  skeleton: navigate to the {L#0} then locate a {C#1} and fetch it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, sideboard)
  - action(robot, find, dish, sideboard, none), number(1, dish)
  - action(robot, get, dish, sideboard, adel), number(1, dish), person_room(adel, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a bowl from the bookshelf
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, bowl, bookshelf, jane), number(1, bowl)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a teddy bear from the sink
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, teddy_bear, sink, jane), number(1, teddy_bear)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a tropical juice from the sideboard
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, tropical_juice, sideboard, jane), number(1, tropical_juice)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the bed then find a drink and take it and bring it to Robin in the kitchen
  skeleton: go to the {L#0} then find a {C#1} and take it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, bed)
  - action(robot, find, drink, bed, none), number(1, drink)
  - action(robot, get, drink, bed, robin), number(1, drink), person_room(robin, kitchen)
- world: robocup_arena
  source: commandgenerator2024
  text: look for an orange juice in the dining room then take it and bring it to me
  skeleton: look for an {O#0} in the {R#1} then take it and bring it to me
  frames:
  - action(robot, find, orange_juice, dining_room, none), number(1, orange_juice)
  - action(robot, get, orange_juice, dining_room, jane), number(1, orange_juice)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a water in the living room then get it and give it to me
  skeleton: locate a {O#0} in the {R#1} then get it and give it to me
  frames:
  - action(robot, find, water, living_room, none), number(1, water)
  - action(robot, get, water, living_room, jane), number(1, water)
- world: robocup_arena
  source: commandgenerator2024
  text: grasp a cola from the coffee table and put it on the bookshelf
  skeleton: grasp a {O#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, cola, coffee_table, bookshelf), number(1, cola)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a mustard from the storage rack
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, mustard, storage_rack, jane), number(1, mustard)
- world: robocup_arena
  source: commandgenerator2024
  text: find a drink in the office then get it and place it on the refrigerator
  skeleton: find a {C#0} in the {R#1} then get it and place it on the {P#2}
  frames:
  - action(robot, find, drink, office, none), number(1, drink)
  - action(robot, put, drink, office, refrigerator), number(1, drink)
- world: robocup_arena
  source: commandgenerator2024
  text: fetch a plate from the storage rack and bring it to me
  skeleton: fetch a {O#0} from the {P#1} and bring it to me
  frames:
  - action(robot, get, plate, storage_rack, jane), number(1, plate)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a strawberry from the dishwasher
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, strawberry, dishwasher, jane), number(1, strawberry)
- world: robocup_arena
  source: commandgenerator2024
  text: fetch a spam from the sofa and deliver it to Paris in the dining room
  skeleton: fetch a {O#0} from the {P#1} and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, get, spam, sofa, paris), number(1, spam), person_room(paris, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a fork in the kitchen then take it and bring it to me
  skeleton: look for a {O#0} in the {R#1} then take it and bring it to me
  frames:
  - action(robot, find, fork, kitchen, none), number(1, fork)
  - action(robot, get, fork, kitchen, jane), number(1, fork)
- world: robocup_arena
  source: commandgenerator2024
  text: fetch a snack from the bar and give it to Charlie in the bedroom
  skeleton: fetch a {C#0} from the {P#1} and give it to {N#2} in the {R#3}
  frames:
  - action(robot, get, snack, bar, charlie), number(1, snack), person_room(charlie, bedroom)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the office shelf then look for a tuna and get it and deliver it to Angel in the office
  skeleton: go to the {L#0} then look for a {O#1} and get it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, office_shelf)
  - action(robot, find, tuna, office_shelf, none), number(1, tuna)
  - action(robot, get, tuna, office_shelf, angel), number(1, tuna), person_room(angel, office)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a red wine from the sideboard
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, red_wine, sideboard, jane), number(1, red_wine)
- world: robocup_arena
  source: commandgenerator2024
  text: find a dish in the dining room then take it and give it to Angel in the dining room
  skeleton: find a {C#0} in the {R#1} then take it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, find, dish, dining_room, none), number(1, dish)
  - action(robot, get, dish, dining_room, angel), number(1, dish), person_room(angel, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the office then find a fruit and take it and place it on the desk
  skeleton: navigate to the {R#0} then find a {C#1} and take it and place it on the {P#2}
  frames:
  - action(robot, go, none, none, office)
  - action(robot, find, fruit, office, none), number(1, fruit)
  - action(robot, put, fruit, office, desk), number(1, fruit)
- world: robocup_arena
  source: commandgenerator2024
  text: fetch a tennis ball from the tv stand and give it to Simone in the office
  skeleton: fetch a {O#0} from the {P#1} and give it to {N#2} in the {R#3}
  frames:
  - action(robot, get, tennis_ball, tv_stand, simone), number(1, tennis_ball), person_room(simone, office)
- world: robocup_arena
  source: commandgenerator2024
  text: give me an iced tea from the refrigerator
  skeleton: give me an {O#0} from the {P#1}
  frames:
  - action(robot, get, iced_tea, refrigerator, jane), number(1, iced_tea)
- world: robocup_arena
  source: commandgenerator2024
  text: get a crackers from the bed and bring it to me
  skeleton: get a {O#0} from the {P#1} and bring it to me
  frames:
  - action(robot, get, crackers, bed, jane), number(1, crackers)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the armchair then look for a milk and fetch it and place it on the filing cabinet
  skeleton: go to the {L#0} then look for a {O#1} and fetch it and place it on the {P#2}
  frames:
  - action(robot, go, none, none, armchair)
  - action(robot, find, milk, living_room, none), number(1, milk)
  - action(robot, put, milk, living_room, filing_cabinet), number(1, milk)
- world: robocup_arena
  source: commandgenerator2024
  text: locate an iced tea in the kitchen then get it and place it on the printer table
  skeleton: locate an {O#0} in the {R#1} then get it and place it on the {P#2}
  frames:
  - action(robot, find, iced_tea, kitchen, none), number(1, iced_tea)
  - action(robot, put, iced_tea, kitchen, printer_table), number(1, iced_tea)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the living room then look for a toy and grasp it and put it on the bed
  skeleton: go to the {R#0} then look for a {C#1} and grasp it and put it on the {P#2}
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, find, toy, living_room, none), number(1, toy)
  - action(robot, put, toy, living_room, bed), number(1, toy)
- world: robocup_arena
  source: commandgenerator2024
  text: get a drink from the tv stand and deliver it to me
  skeleton: get a {C#0} from the {P#1} and deliver it to me
  frames:
  - action(robot, get, drink, tv_stand, jane), number(1, drink)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a noodles from the bedside table
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, noodles, bedside_table, jane), number(1, noodles)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a toy in the bedroom then grasp it and give it to me
  skeleton: look for a {C#0} in the {R#1} then grasp it and give it to me
  frames:
  - action(robot, find, toy, bedroom, none), number(1, toy)
  - action(robot, get, toy, bedroom, jane), number(1, toy)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a fork from the dresser
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, fork, dresser, jane), number(1, fork)
- world: robocup_arena
  source: commandgenerator2024
  text: take a food from the bookshelf and give it to Morgan in the dining room
  skeleton: take a {C#0} from the {P#1} and give it to {N#2} in the {R#3}
  frames:
  - action(robot, get, food, bookshelf, morgan), number(1, food), person_room(morgan, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: take a sugar from the dining table and deliver it to Morgan in the bedroom
  skeleton: take a {O#0} from the {P#1} and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, get, sugar, dining_table, morgan), number(1, sugar), person_room(morgan, bedroom)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a fruit in the living room then get it and bring it to me
  skeleton: locate a {C#0} in the {R#1} then get it and bring it to me
  frames:
  - action(robot, find, fruit, living_room, none), number(1, fruit)
  - action(robot, get, fruit, living_room, jane), number(1, fruit)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the bar then look for a fruit and get it and put it on the sofa
  skeleton: go to the {L#0} then look for a {C#1} and get it and put it on the {P#2}
  frames:
  - action(robot, go, none, none, bar)
  - action(robot, find, fruit, bar, none), number(1, fruit)
  - action(robot, put, fruit, bar, sofa), number(1, fruit)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a mustard from the pantry
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, mustard, pantry, jane), number(1, mustard)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a mustard from the dishwasher
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, mustard, dishwasher, jane), number(1, mustard)
- world: robocup_arena
  source: commandgenerator2024
  text: find a red wine in the dining room then get it and bring it to Jules in the dining room
  skeleton: find a {O#0} in the {R#1} then get it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, find, red_wine, dining_room, none), number(1, red_wine)
  - action(robot, get, red_wine, dining_room, jules), number(1, red_wine), person_room(jules, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a dish in the dining room then get it and bring it to Robin in the dining room
  skeleton: locate a {C#0} in the {R#1} then get it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, find, dish, dining_room, none), number(1, dish)
  - action(robot, get, dish, dining_room, robin), number(1, dish), person_room(robin, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the pantry then locate a snack and grasp it and give it to Adel in the bedroom
  skeleton: go to the {L#0} then locate a {C#1} and grasp it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, pantry)
  - action(robot, find, snack, pantry, none), number(1, snack)
  - action(robot, get, snack, pantry, adel), number(1, snack), person_room(adel, bedroom)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a red wine in the bedroom then get it and bring it to me
  skeleton: locate a {O#0} in the {R#1} then get it and bring it to me
  frames:
  - action(robot, find, red_wine, bedroom, none), number(1, red_wine)
  - action(robot, get, red_wine, bedroom, jane), number(1, red_wine)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a peach from the printer table
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, peach, printer_table, jane), number(1, peach)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the microwave then look for a drink and take it and deliver it to me
  skeleton: go to the {L#0} then look for a {C#1} and take it and deliver it to me
  frames:
  - action(robot, go, none, none, microwave)
  - action(robot, find, drink, microwave, none), number(1, drink)
  - action(robot, get, drink, microwave, jane), number(1, drink)
- world: robocup_arena
  source: commandgenerator2024
  text: take a snack from the tv stand and bring it to Axel in the kitchen
  skeleton: take a {C#0} from the {P#1} and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, get, snack, tv_stand, axel), number(1, snack), person_room(axel, kitchen)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a banana from the tv stand
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, banana, tv_stand, jane), number(1, banana)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a crackers from the side table
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, crackers, side_table, jane), number(1, crackers)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a milk from the sink
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, milk, sink, jane), number(1, milk)
- world: robocup_arena
  source: commandgenerator2024
  text: look for an apple in the bedroom then take it and place it on the sofa
  skeleton: look for an {O#0} in the {R#1} then take it and place it on the {P#2}
  frames:
  - action(robot, find, apple, bedroom, none), number(1, apple)
  - action(robot, put, apple, bedroom, sofa), number(1, apple)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a toy in the bedroom then take it and place it on the dining table
  skeleton: locate a {C#0} in the {R#1} then take it and place it on the {P#2}
  frames:
  - action(robot, find, toy, bedroom, none), number(1, toy)
  - action(robot, put, toy, bedroom, dining_table), number(1, toy)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a red wine from the desk
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, red_wine, desk, jane), number(1, red_wine)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a pear from the kitchen counter
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, pear, kitchen_counter, jane), number(1, pear)
- world: robocup_arena
  source: commandgenerator2024
  text: find a chocolate bar in the dining room then get it and bring it to me
  skeleton: find a {O#0} in the {R#1} then get it and bring it to me
  frames:
  - action(robot, find, chocolate_bar, dining_room, none), number(1, chocolate_bar)
  - action(robot, get, chocolate_bar, dining_room, jane), number(1, chocolate_bar)
- world: robocup_arena
  source: commandgenerator2024
  text: get a soccer ball from the filing cabinet and deliver it to Angel in the living room
  skeleton: get a {O#0} from the {P#1} and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, get, soccer_ball, filing_cabinet, angel), number(1, soccer_ball), person_room(angel, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: look for an orange juice in the living room then grasp it and bring it to me
  skeleton: look for an {O#0} in the {R#1} then grasp it and bring it to me
  frames:
  - action(robot, find, orange_juice, living_room, none), number(1, orange_juice)
  - action(robot, get, orange_juice, living_room, jane), number(1, orange_juice)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a pear from the bed
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, pear, bed, jane), number(1, pear)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a crackers in the kitchen then fetch it and give it to me
  skeleton: look for a {O#0} in the {R#1} then fetch it and give it to me
  frames:
  - action(robot, find, crackers, kitchen, none), number(1, crackers)
  - action(robot, get, crackers, kitchen, jane), number(1, crackers)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a plum in the bedroom then take it and deliver it to Paris in the bedroom
  skeleton: locate a {O#0} in the {R#1} then take it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, find, plum, bedroom, none), number(1, plum)
  - action(robot, get, plum, bedroom, paris), number(1, plum), person_room(paris, bedroom)
- world: robocup_arena
  source: commandgenerator2024
  text: find a crackers in the office then take it and give it to me
  skeleton: find a {O#0} in the {R#1} then take it and give it to me
  frames:
  - action(robot, find, crackers, office, none), number(1, crackers)
  - action(robot, get, crackers, office, jane), number(1, crackers)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a water in the kitchen then take it and bring it to me
  skeleton: look for a {O#0} in the {R#1} then take it and bring it to me
  frames:
  - action(robot, find, water, kitchen, none), number(1, water)
  - action(robot, get, water, kitchen, jane), number(1, water)
- world: robocup_arena
  source: commandgenerator2024
  text: fetch a water from the bookshelf and deliver it to me
  skeleton: fetch a {O#0} from the {P#1} and deliver it to me
  frames:
  - action(robot, get, water, bookshelf, jane), number(1, water)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the dining room then locate a cleaning supply and take it and deliver it to Simone in the dining room
  skeleton: navigate to the {R#0} then locate a {C#1} and take it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, dining_room)
  - action(robot, find, cleaning_supply, dining_room, none), number(1, cleaning_supply)
  - action(robot, get, cleaning_supply, dining_room, simone), number(1, cleaning_supply), person_room(simone, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a water from the bookshelf
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, water, bookshelf, jane), number(1, water)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a tennis ball from the printer table
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, tennis_ball, printer_table, jane), number(1, tennis_ball)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the kitchen table then look for an orange juice and grasp it and place it on the sink
  skeleton: navigate to the {L#0} then look for an {O#1} and grasp it and place it on the {P#2}
  frames:
  - action(robot, go, none, none, kitchen_table)
  - action(robot, find, orange_juice, kitchen_table, none), number(1, orange_juice)
  - action(robot, put, orange_juice, kitchen_table, sink), number(1, orange_juice)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the side table then look for a tennis ball and grasp it and deliver it to me
  skeleton: navigate to the {L#0} then look for a {O#1} and grasp it and deliver it to me
  frames:
  - action(robot, go, none, none, side_table)
  - action(robot, find, tennis_ball, side_table, none), number(1, tennis_ball)
  - action(robot, get, tennis_ball, side_table, jane), number(1, tennis_ball)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a plum from the sofa
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, plum, sofa, jane), number(1, plum)
- world: robocup_arena
  source: commandgenerator2024
  text: grasp a milk from the bookshelf and give it to Charlie in the kitchen
  skeleton: grasp a {O#0} from the {P#1} and give it to {N#2} in the {R#3}
  frames:
  - action(robot, get, milk, bookshelf, charlie), number(1, milk), person_room(charlie, kitchen)
- world: robocup_arena
  source: commandgenerator2024
  text: take a bowl from the dining table and give it to Angel in the dining room
  skeleton: take a {O#0} from the {P#1} and give it to {N#2} in the {R#3}
  frames:
  - action(robot, get, bowl, dining_table, angel), number(1, bowl), person_room(angel, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the armchair then locate a food and fetch it and deliver it to Adel in the living room
  skeleton: go to the {L#0} then locate a {C#1} and fetch it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, armchair)
  - action(robot, find, food, living_room, none), number(1, food)
  - action(robot, get, food, living_room, adel), number(1, food), person_room(adel, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a toy in the kitchen then fetch it and bring it to Angel in the kitchen
  skeleton: look for a {C#0} in the {R#1} then fetch it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, find, toy, kitchen, none), number(1, toy)
  - action(robot, get, toy, kitchen, angel), number(1, toy), person_room(angel, kitchen)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a pear from the bar
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, pear, bar, jane), number(1, pear)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a spam from the storage rack
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, spam, storage_rack, jane), number(1, spam)
- world: robocup_arena
  source: commandgenerator2024
  text: grasp a food from the kitchen counter and deliver it to me
  skeleton: grasp a {C#0} from the {P#1} and deliver it to me
  frames:
  - action(robot, get, food, kitchen_counter, jane), number(1, food)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the dining room then look for a lemon and fetch it and bring it to Jules in the living room
  skeleton: go to the {R#0} then look for a {O#1} and fetch it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, dining_room)
  - action(robot, find, lemon, dining_room, none), number(1, lemon)
  - action(robot, get, lemon, dining_room, jules), number(1, lemon), person_room(jules, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: find a crackers in the office then get it and bring it to me
  skeleton: find a {O#0} in the {R#1} then get it and bring it to me
  frames:
  - action(robot, find, crackers, office, none), number(1, crackers)
  - action(robot, get, crackers, office, jane), number(1, crackers)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the dining table then locate a mustard and grasp it and deliver it to me
  skeleton: navigate to the {L#0} then locate a {O#1} and grasp it and deliver it to me
  frames:
  - action(robot, go, none, none, dining_table)
  - action(robot, find, mustard, dining_table, none), number(1, mustard)
  - action(robot, get, mustard, dining_table, jane), number(1, mustard)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the desk then locate a cleanser and grasp it and deliver it to Axel in the living room
  skeleton: navigate to the {L#0} then locate a {O#1} and grasp it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, desk)
  - action(robot, find, cleanser, desk, none), number(1, cleanser)
  - action(robot, get, cleanser, desk, axel), number(1, cleanser), person_room(axel, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: take a snack from the kitchen counter and place it on the sofa
  skeleton: take a {C#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, snack, kitchen_counter, sofa), number(1, snack)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a knife from the tv stand
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, knife, tv_stand, jane), number(1, knife)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a red wine from the printer table
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, red_wine, printer_table, jane), number(1, red_wine)
- world: robocup_arena
  source: commandgenerator2024
  text: grasp a crackers from the side table and bring it to me
  skeleton: grasp a {O#0} from the {P#1} and bring it to me
  frames:
  - action(robot, get, crackers, side_table, jane), number(1, crackers)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the office then look for a drink and take it and place it on the microwave
  skeleton: go to the {R#0} then look for a {C#1} and take it and place it on the {P#2}
  frames:
  - action(robot, go, none, none, office)
  - action(robot, find, drink, office, none), number(1, drink)
  - action(robot, put, drink, office, microwave), number(1, drink)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the dining room then look for a food and grasp it and put it on the sideboard
  skeleton: go to the {R#0} then look for a {C#1} and grasp it and put it on the {P#2}
  frames:
  - action(robot, go, none, none, dining_room)
  - action(robot, find, food, dining_room, none), number(1, food)
  - action(robot, put, food, dining_room, sideboard), number(1, food)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a soccer ball from the coffee table
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, soccer_ball, coffee_table, jane), number(1, soccer_ball)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a fruit in the living room then take it and deliver it to me
  skeleton: look for a {C#0} in the {R#1} then take it and deliver it to me
  frames:
  - action(robot, find, fruit, living_room, none), number(1, fruit)
  - action(robot, get, fruit, living_room, jane), number(1, fruit)
- world: robocup_arena
  source: commandgenerator2024
  text: fetch a dish from the dining table and give it to Jane in the bedroom
  skeleton: fetch a {C#0} from the {P#1} and give it to {N#2} in the {R#3}
  frames:
  - action(robot, get, dish, dining_table, jane), number(1, dish), person_room(jane, bedroom)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the kitchen then look for a bowl and get it and bring it to Adel in the living room
  skeleton: go to the {R#0} then look for a {O#1} and get it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, bowl, kitchen, none), number(1, bowl)
  - action(robot, get, bowl, kitchen, adel), number(1, bowl), person_room(adel, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a fruit in the living room then take it and bring it to Simone in the living room
  skeleton: look for a {C#0} in the {R#1} then take it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, find, fruit, living_room, none), number(1, fruit)
  - action(robot, get, fruit, living_room, simone), number(1, fruit), person_room(simone, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: fetch a sugar from the kitchen counter and deliver it to me
  skeleton: fetch a {O#0} from the {P#1} and deliver it to me
  frames:
  - action(robot, get, sugar, kitchen_counter, jane), number(1, sugar)
- world: robocup_arena
  source: commandgenerator2024
  text: take a tropical juice from the microwave and bring it to me
  skeleton: take a {O#0} from the {P#1} and bring it to me
  frames:
  - action(robot, get, tropical_juice, microwave, jane), number(1, tropical_juice)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the dishwasher then locate a dice and fetch it and deliver it to Adel in the living room
  skeleton: go to the {L#0} then locate a {O#1} and fetch it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, dishwasher)
  - action(robot, find, dice, dishwasher, none), number(1, dice)
  - action(robot, get, dice, dishwasher, adel), number(1, dice), person_room(adel, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: find a chocolate bar in the office then get it and bring it to me
  skeleton: find a {O#0} in the {R#1} then get it and bring it to me
  frames:
  - action(robot, find, chocolate_bar, office, none), number(1, chocolate_bar)
  - action(robot, get, chocolate_bar, office, jane), number(1, chocolate_bar)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a crackers from the bar
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, crackers, bar, jane), number(1, crackers)
- world: robocup_arena
  source: commandgenerator2024
  text: take a plate from the side table and bring it to Jules in the office
  skeleton: take a {O#0} from the {P#1} and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, get, plate, side_table, jules), number(1, plate), person_room(jules, office)
- world: robocup_arena
  source: commandgenerator2024
  text: take a dice from the side table and bring it to Paris in the living room
  skeleton: take a {O#0} from the {P#1} and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, get, dice, side_table, paris), number(1, dice), person_room(paris, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: grasp a snack from the bookshelf and deliver it to Robin in the bedroom
  skeleton: grasp a {C#0} from the {P#1} and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, get, snack, bookshelf, robin), number(1, snack), person_room(robin, bedroom)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the bedside table then locate an orange juice and get it and place it on the side table
  skeleton: go to the {L#0} then locate an {O#1} and get it and place it on the {P#2}
  frames:
  - action(robot, go, none, none, bedside_table)
  - action(robot, find, orange_juice, bedside_table, none), number(1, orange_juice)
  - action(robot, put, orange_juice, bedside_table, side_table), number(1, orange_juice)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the kitchen then locate a snack and fetch it and deliver it to Jane in the office
  skeleton: navigate to the {R#0} then locate a {C#1} and fetch it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, snack, kitchen, none), number(1, snack)
  - action(robot, get, snack, kitchen, jane), number(1, snack), person_room(jane, office)
- world: robocup_arena
  source: commandgenerator2024
  text: take an iced tea from the sink and give it to Paris in the dining room
  skeleton: take an {O#0} from the {P#1} and give it to {N#2} in the {R#3}
  frames:
  - action(robot, get, iced_tea, sink, paris), number(1, iced_tea), person_room(paris, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the kitchen then find a dish and fetch it and place it on the kitchen counter
  skeleton: go to the {R#0} then find a {C#1} and fetch it and place it on the {P#2}
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, dish, kitchen, none), number(1, dish)
  - action(robot, put, dish, kitchen, kitchen_counter), number(1, dish)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the living room then find a cleaning supply and take it and place it on the pantry
  skeleton: go to the {R#0} then find a {C#1} and take it and place it on the {P#2}
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, find, cleaning_supply, living_room, none), number(1, cleaning_supply)
  - action(robot, put, cleaning_supply, living_room, pantry), number(1, cleaning_supply)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the bedroom then look for a chocolate bar and grasp it and give it to me
  skeleton: navigate to the {R#0} then look for a {O#1} and grasp it and give it to me
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, find, chocolate_bar, bedroom, none), number(1, chocolate_bar)
  - action(robot, get, chocolate_bar, bedroom, jane), number(1, chocolate_bar)
- world: robocup_arena
  source: commandgenerator2024
  text: take a plum from the office shelf and give it to Jules in the living room
  skeleton: take a {O#0} from the {P#1} and give it to {N#2} in the {R#3}
  frames:
  - action(robot, get, plum, office_shelf, jules), number(1, plum), person_room(jules, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: take an apple from the pantry and place it on the refrigerator
  skeleton: take an {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, apple, pantry, refrigerator), number(1, apple)
- world: robocup_arena
  source: commandgenerator2024
  text: take a food from the side table and give it to me
  skeleton: take a {C#0} from the {P#1} and give it to me
  frames:
  - action(robot, get, food, side_table, jane), number(1, food)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a soccer ball from the tv stand
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, soccer_ball, tv_stand, jane), number(1, soccer_ball)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the dishwasher then look for a fruit and take it and put it on the bookshelf
  skeleton: navigate to the {L#0} then look for a {C#1} and take it and put it on the {P#2}
  frames:
  - action(robot, go, none, none, dishwasher)
  - action(robot, find, fruit, dishwasher, none), number(1, fruit)
  - action(robot, put, fruit, dishwasher, bookshelf), number(1, fruit)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a food in the kitchen then fetch it and place it on the bar
  skeleton: locate a {C#0} in the {R#1} then fetch it and place it on the {P#2}
  frames:
  - action(robot, find, food, kitchen, none), number(1, food)
  - action(robot, put, food, kitchen, bar), number(1, food)
- world: robocup_arena
  source: commandgenerator2024
  text: grasp a dish from the microwave and deliver it to Simone in the living room
  skeleton: grasp a {C#0} from the {P#1} and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, get, dish, microwave, simone), number(1, dish), person_room(simone, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the sideboard then look for a cola and get it and put it on the bedside table
  skeleton: go to the {L#0} then look for a {O#1} and get it and put it on the {P#2}
  frames:
  - action(robot, go, none, none, sideboard)
  - action(robot, find, cola, sideboard, none), number(1, cola)
  - action(robot, put, cola, sideboard, bedside_table), number(1, cola)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a mug from the dining table
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, mug, dining_table, jane), number(1, mug)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a chocolate bar from the side table
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, chocolate_bar, side_table, jane), number(1, chocolate_bar)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a knife from the dining table
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, knife, dining_table, jane), number(1, knife)
- world: robocup_arena
  source: commandgenerator2024
  text: look for an iced tea in the living room then take it and bring it to me
  skeleton: look for an {O#0} in the {R#1} then take it and bring it to me
  frames:
  - action(robot, find, iced_tea, living_room, none), number(1, iced_tea)
  - action(robot, get, iced_tea, living_room, jane), number(1, iced_tea)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a chocolate bar from the dishwasher
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, chocolate_bar, dishwasher, jane), number(1, chocolate_bar)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a noodles from the sideboard
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, noodles, sideboard, jane), number(1, noodles)
- world: robocup_arena
  source: commandgenerator2024
  text: get a soccer ball from the sofa and place it on the side table
  skeleton: get a {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, soccer_ball, sofa, side_table), number(1, soccer_ball)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a pear from the kitchen table
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, pear, kitchen_table, jane), number(1, pear)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a snack in the living room then get it and deliver it to me
  skeleton: look for a {C#0} in the {R#1} then get it and deliver it to me
  frames:
  - action(robot, find, snack, living_room, none), number(1, snack)
  - action(robot, get, snack, living_room, jane), number(1, snack)
- world: robocup_arena
  source: commandgenerator2024
  text: take a food from the storage rack and put it on the dining table
  skeleton: take a {C#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, food, storage_rack, dining_table), number(1, food)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a chocolate bar from the refrigerator
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, chocolate_bar, refrigerator, jane), number(1, chocolate_bar)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a peach in the dining room then get it and bring it to me
  skeleton: look for a {O#0} in the {R#1} then get it and bring it to me
  frames:
  - action(robot, find, peach, dining_room, none), number(1, peach)
  - action(robot, get, peach, dining_room, jane), number(1, peach)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the wardrobe then locate a toy and take it and give it to Jane in the office
  skeleton: navigate to the {L#0} then locate a {C#1} and take it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, wardrobe)
  - action(robot, find, toy, bedroom, none), number(1, toy)
  - action(robot, get, toy, bedroom, jane), number(1, toy), person_room(jane, office)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the kitchen table then find a fruit and take it and place it on the desk
  skeleton: go to the {L#0} then find a {C#1} and take it and place it on the {P#2}
  frames:
  - action(robot, go, none, none, kitchen_table)
  - action(robot, find, fruit, kitchen_table, none), number(1, fruit)
  - action(robot, put, fruit, kitchen_table, desk), number(1, fruit)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a food in the kitchen then grasp it and deliver it to me
  skeleton: locate a {C#0} in the {R#1} then grasp it and deliver it to me
  frames:
  - action(robot, find, food, kitchen, none), number(1, food)
  - action(robot, get, food, kitchen, jane), number(1, food)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a mustard from the refrigerator
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, mustard, refrigerator, jane), number(1, mustard)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a red wine from the filing cabinet
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, red_wine, filing_cabinet, jane), number(1, red_wine)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the bedroom then look for a dish and take it and put it on the pantry
  skeleton: navigate to the {R#0} then look for a {C#1} and take it and put it on the {P#2}
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, find, dish, bedroom, none), number(1, dish)
  - action(robot, put, dish, bedroom, pantry), number(1, dish)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a rubiks cube from the printer table
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, rubiks_cube, printer_table, jane), number(1, rubiks_cube)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the dishwasher then locate a banana and fetch it and deliver it to Axel in the bedroom
  skeleton: go to the {L#0} then locate a {O#1} and fetch it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, dishwasher)
  - action(robot, find, banana, dishwasher, none), number(1, banana)
  - action(robot, get, banana, dishwasher, axel), number(1, banana), person_room(axel, bedroom)
- world: robocup_arena
  source: commandgenerator2024
  text: grasp a peach from the kitchen table and put it on the desk
  skeleton: grasp a {O#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, peach, kitchen_table, desk), number(1, peach)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a cleaning supply in the kitchen then get it and place it on the printer table
  skeleton: look for a {C#0} in the {R#1} then get it and place it on the {P#2}
  frames:
  - action(robot, find, cleaning_supply, kitchen, none), number(1, cleaning_supply)
  - action(robot, put, cleaning_supply, kitchen, printer_table), number(1, cleaning_supply)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a rubiks cube from the sideboard
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, rubiks_cube, sideboard, jane), number(1, rubiks_cube)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a drink in the dining room then grasp it and bring it to Jane in the dining room
  skeleton: look for a {C#0} in the {R#1} then grasp it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, find, drink, dining_room, none), number(1, drink)
  - action(robot, get, drink, dining_room, jane), number(1, drink), person_room(jane, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: find a chocolate bar in the office then grasp it and put it on the storage rack
  skeleton: find a {O#0} in the {R#1} then grasp it and put it on the {P#2}
  frames:
  - action(robot, find, chocolate_bar, office, none), number(1, chocolate_bar)
  - action(robot, put, chocolate_bar, office, storage_rack), number(1, chocolate_bar)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a peach from the refrigerator
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, peach, refrigerator, jane), number(1, peach)
- world: robocup_arena
  source: commandgenerator2024
  text: find a dish in the office then get it and put it on the tv stand
  skeleton: find a {C#0} in the {R#1} then get it and put it on the {P#2}
  frames:
  - action(robot, find, dish, office, none), number(1, dish)
  - action(robot, put, dish, office, tv_stand), number(1, dish)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a dice from the office shelf
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, dice, office_shelf, jane), number(1, dice)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a pringles from the desk
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, pringles, desk, jane), number(1, pringles)
- world: robocup_arena
  source: commandgenerator2024
  text: grasp a food from the dishwasher and give it to me
  skeleton: grasp a {C#0} from the {P#1} and give it to me
  frames:
  - action(robot, get, food, dishwasher, jane), number(1, food)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the potted plant then find a food and fetch it and deliver it to me
  skeleton: navigate to the {L#0} then find a {C#1} and fetch it and deliver it to me
  frames:
  - action(robot, go, none, none, potted_plant)
  - action(robot, find, food, office, none), number(1, food)
  - action(robot, get, food, office, jane), number(1, food)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a brush from the bed
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, brush, bed, jane), number(1, brush)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a fruit in the bedroom then take it and place it on the pantry
  skeleton: locate a {C#0} in the {R#1} then take it and place it on the {P#2}
  frames:
  - action(robot, find, fruit, bedroom, none), number(1, fruit)
  - action(robot, put, fruit, bedroom, pantry), number(1, fruit)
- world: robocup_arena
  source: commandgenerator2024
  text: get an apple from the coffee table and place it on the side table
  skeleton: get an {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, apple, coffee_table, side_table), number(1, apple)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a noodles in the living room then take it and give it to me
  skeleton: locate a {O#0} in the {R#1} then take it and give it to me
  frames:
  - action(robot, find, noodles, living_room, none), number(1, noodles)
  - action(robot, get, noodles, living_room, jane), number(1, noodles)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a snack in the kitchen then fetch it and deliver it to me
  skeleton: look for a {C#0} in the {R#1} then fetch it and deliver it to me
  frames:
  - action(robot, find, snack, kitchen, none), number(1, snack)
  - action(robot, get, snack, kitchen, jane), number(1, snack)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a crackers from the dining table
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, crackers, dining_table, jane), number(1, crackers)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the kitchen then locate a lemon and fetch it and give it to me
  skeleton: go to the {R#0} then locate a {O#1} and fetch it and give it to me
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, lemon, kitchen, none), number(1, lemon)
  - action(robot, get, lemon, kitchen, jane), number(1, lemon)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a chocolate bar in the kitchen then get it and place it on the sofa
  skeleton: locate a {O#0} in the {R#1} then get it and place it on the {P#2}
  frames:
  - action(robot, find, chocolate_bar, kitchen, none), number(1, chocolate_bar)
  - action(robot, put, chocolate_bar, kitchen, sofa), number(1, chocolate_bar)
- world: robocup_arena
  source: commandgenerator2024
  text: locate an apple in the office then fetch it and bring it to Jane in the office
  skeleton: locate an {O#0} in the {R#1} then fetch it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, find, apple, office, none), number(1, apple)
  - action(robot, get, apple, office, jane), number(1, apple), person_room(jane, office)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a knife from the dresser
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, knife, dresser, jane), number(1, knife)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a cola from the coffee table
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, cola, coffee_table, jane), number(1, cola)
- world: robocup_arena
  source: commandgenerator2024
  text: take a mug from the bed and give it to Angel in the dining room
  skeleton: take a {O#0} from the {P#1} and give it to {N#2} in the {R#3}
  frames:
  - action(robot, get, mug, bed, angel), number(1, mug), person_room(angel, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a cleanser from the bar
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, cleanser, bar, jane), number(1, cleanser)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the living room then locate a soap and take it and bring it to Charlie in the bedroom
  skeleton: go to the {R#0} then locate a {O#1} and take it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, find, soap, living_room, none), number(1, soap)
  - action(robot, get, soap, living_room, charlie), number(1, soap), person_room(charlie, bedroom)
- world: robocup_arena
  source: commandgenerator2024
  text: take a knife from the refrigerator and deliver it to Charlie in the office
  skeleton: take a {O#0} from the {P#1} and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, get, knife, refrigerator, charlie), number(1, knife), person_room(charlie, office)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a peach from the filing cabinet
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, peach, filing_cabinet, jane), number(1, peach)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a fruit in the bedroom then grasp it and place it on the kitchen table
  skeleton: locate a {C#0} in the {R#1} then grasp it and place it on the {P#2}
  frames:
  - action(robot, find, fruit, bedroom, none), number(1, fruit)
  - action(robot, put, fruit, bedroom, kitchen_table), number(1, fruit)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the dining room then find a tomato soup and fetch it and deliver it to me
  skeleton: go to the {R#0} then find a {O#1} and fetch it and deliver it to me
  frames:
  - action(robot, go, none, none, dining_room)
  - action(robot, find, tomato_soup, dining_room, none), number(1, tomato_soup)
  - action(robot, get, tomato_soup, dining_room, jane), number(1, tomato_soup)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the kitchen then find a mustard and get it and put it on the pantry
  skeleton: go to the {R#0} then find a {O#1} and get it and put it on the {P#2}
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, mustard, kitchen, none), number(1, mustard)
  - action(robot, put, mustard, kitchen, pantry), number(1, mustard)
- world: robocup_arena
  source: commandgenerator2024
  text: grasp a soap from the desk and deliver it to me
  skeleton: grasp a {O#0} from the {P#1} and deliver it to me
  frames:
  - action(robot, get, soap, desk, jane), number(1, soap)
- world: robocup_arena
  source: commandgenerator2024
  text: find a drink in the dining room then grasp it and give it to Jane in the dining room
  skeleton: find a {C#0} in the {R#1} then grasp it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, find, drink, dining_room, none), number(1, drink)
  - action(robot, get, drink, dining_room, jane), number(1, drink), person_room(jane, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a mustard from the sink
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, mustard, sink, jane), number(1, mustard)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the living room then find a food and get it and deliver it to me
  skeleton: navigate to the {R#0} then find a {C#1} and get it and deliver it to me
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, find, food, living_room, none), number(1, food)
  - action(robot, get, food, living_room, jane), number(1, food)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a fork from the tv stand
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, fork, tv_stand, jane), number(1, fork)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the filing cabinet then look for a dish and grasp it and give it to me
  skeleton: go to the {L#0} then look for a {C#1} and grasp it and give it to me
  frames:
  - action(robot, go, none, none, filing_cabinet)
  - action(robot, find, dish, filing_cabinet, none), number(1, dish)
  - action(robot, get, dish, filing_cabinet, jane), number(1, dish)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a bowl from the side table
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, bowl, side_table, jane), number(1, bowl)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a sponge from the printer table
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, sponge, printer_table, jane), number(1, sponge)
- world: robocup_arena
  source: commandgenerator2024
  text: fetch a fork from the dining table and put it on the desk
  skeleton: fetch a {O#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, fork, dining_table, desk), number(1, fork)
- world: robocup_arena
  source: commandgenerator2024
  text: give me an iced tea from the dresser
  skeleton: give me an {O#0} from the {P#1}
  frames:
  - action(robot, get, iced_tea, dresser, jane), number(1, iced_tea)
- world: robocup_arena
  source: commandgenerator2024
  text: find a snack in the living room then take it and give it to Simone in the living room
  skeleton: find a {C#0} in the {R#1} then take it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, find, snack, living_room, none), number(1, snack)
  - action(robot, get, snack, living_room, simone), number(1, snack), person_room(simone, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the bookshelf then look for a teddy bear and get it and put it on the dresser
  skeleton: navigate to the {L#0} then look for a {O#1} and get it and put it on the {P#2}
  frames:
  - action(robot, go, none, none, bookshelf)
  - action(robot, find, teddy_bear, bookshelf, none), number(1, teddy_bear)
  - action(robot, put, teddy_bear, bookshelf, dresser), number(1, teddy_bear)
- world: robocup_arena
  source: commandgenerator2024
  text: find a peach in the dining room then fetch it and deliver it to Angel in the dining room
  skeleton: find a {O#0} in the {R#1} then fetch it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, find, peach, dining_room, none), number(1, peach)
  - action(robot, get, peach, dining_room, angel), number(1, peach), person_room(angel, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a milk from the dishwasher
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, milk, dishwasher, jane), number(1, milk)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a plum from the coffee table
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, plum, coffee_table, jane), number(1, plum)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the sink then find a brush and fetch it and give it to Axel in the kitchen
  skeleton: go to the {L#0} then find a {O#1} and fetch it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, sink)
  - action(robot, find, brush, sink, none), number(1, brush)
  - action(robot, get, brush, sink, axel), number(1, brush), person_room(axel, kitchen)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a brush from the refrigerator
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, brush, refrigerator, jane), number(1, brush)
- world: robocup_arena
  source: commandgenerator2024
  text: take a food from the bar and deliver it to Charlie in the dining room
  skeleton: take a {C#0} from the {P#1} and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, get, food, bar, charlie), number(1, food), person_room(charlie, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a food in the kitchen then fetch it and put it on the filing cabinet
  skeleton: look for a {C#0} in the {R#1} then fetch it and put it on the {P#2}
  frames:
  - action(robot, find, food, kitchen, none), number(1, food)
  - action(robot, put, food, kitchen, filing_cabinet), number(1, food)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the office shelf then find a mustard and fetch it and place it on the dining table
  skeleton: go to the {L#0} then find a {O#1} and fetch it and place it on the {P#2}
  frames:
  - action(robot, go, none, none, office_shelf)
  - action(robot, find, mustard, office_shelf, none), number(1, mustard)
  - action(robot, put, mustard, office_shelf, dining_table), number(1, mustard)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a mug from the coffee table
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, mug, coffee_table, jane), number(1, mug)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a banana from the sofa
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, banana, sofa, jane), number(1, banana)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the kitchen then locate a cleaning supply and get it and deliver it to me
  skeleton: go to the {R#0} then locate a {C#1} and get it and deliver it to me
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, cleaning_supply, kitchen, none), number(1, cleaning_supply)
  - action(robot, get, cleaning_supply, kitchen, jane), number(1, cleaning_supply)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the kitchen counter then look for a dish and fetch it and give it to Jules in the office
  skeleton: navigate to the {L#0} then look for a {C#1} and fetch it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, kitchen_counter)
  - action(robot, find, dish, kitchen_counter, none), number(1, dish)
  - action(robot, get, dish, kitchen_counter, jules), number(1, dish), person_room(jules, office)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the kitchen then locate a peach and grasp it and deliver it to me
  skeleton: go to the {R#0} then locate a {O#1} and grasp it and deliver it to me
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, peach, kitchen, none), number(1, peach)
  - action(robot, get, peach, kitchen, jane), number(1, peach)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a cookies from the storage rack
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, cookies, storage_rack, jane), number(1, cookies)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a snack in the bedroom then get it and deliver it to Robin in the bedroom
  skeleton: look for a {C#0} in the {R#1} then get it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, find, snack, bedroom, none), number(1, snack)
  - action(robot, get, snack, bedroom, robin), number(1, snack), person_room(robin, bedroom)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a mug from the bed
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, mug, bed, jane), number(1, mug)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a sponge in the dining room then get it and put it on the bed
  skeleton: locate a {O#0} in the {R#1} then get it and put it on the {P#2}
  frames:
  - action(robot, find, sponge, dining_room, none), number(1, sponge)
  - action(robot, put, sponge, dining_room, bed), number(1, sponge)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the dining room then locate a pear and grasp it and bring it to me
  skeleton: go to the {R#0} then locate a {O#1} and grasp it and bring it to me
  frames:
  - action(robot, go, none, none, dining_room)
  - action(robot, find, pear, dining_room, none), number(1, pear)
  - action(robot, get, pear, dining_room, jane), number(1, pear)
- world: robocup_arena
  source: commandgenerator2024
  text: find a fruit in the bedroom then get it and put it on the sideboard
  skeleton: find a {C#0} in the {R#1} then get it and put it on the {P#2}
  frames:
  - action(robot, find, fruit, bedroom, none), number(1, fruit)
  - action(robot, put, fruit, bedroom, sideboard), number(1, fruit)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a spam in the bedroom then grasp it and bring it to me
  skeleton: look for a {O#0} in the {R#1} then grasp it and bring it to me
  frames:
  - action(robot, find, spam, bedroom, none), number(1, spam)
  - action(robot, get, spam, bedroom, jane), number(1, spam)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the microwave then look for a plate and get it and give it to Adel in the dining room
  skeleton: go to the {L#0} then look for a {O#1} and get it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, microwave)
  - action(robot, find, plate, microwave, none), number(1, plate)
  - action(robot, get, plate, microwave, adel), number(1, plate), person_room(adel, dining_room)
- world: robocup_arena
  source: commandgenerator2024
  text: fetch a cup from the sink and give it to me
  skeleton: fetch a {O#0} from the {P#1} and give it to me
  frames:
  - action(robot, get, cup, sink, jane), number(1, cup)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a snack in the living room then take it and give it to Angel in the living room
  skeleton: look for a {C#0} in the {R#1} then take it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, find, snack, living_room, none), number(1, snack)
  - action(robot, get, snack, living_room, angel), number(1, snack), person_room(angel, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: navigate to the living room then look for a toy and grasp it and give it to me
  skeleton: navigate to the {R#0} then look for a {C#1} and grasp it and give it to me
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, find, toy, living_room, none), number(1, toy)
  - action(robot, get, toy, living_room, jane), number(1, toy)
- world: robocup_arena
  source: commandgenerator2024
  text: find a cleanser in the office then take it and deliver it to Robin in the office
  skeleton: find a {O#0} in the {R#1} then take it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, find, cleanser, office, none), number(1, cleanser)
  - action(robot, get, cleanser, office, robin), number(1, cleanser), person_room(robin, office)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a food in the bedroom then take it and deliver it to me
  skeleton: locate a {C#0} in the {R#1} then take it and deliver it to me
  frames:
  - action(robot, find, food, bedroom, none), number(1, food)
  - action(robot, get, food, bedroom, jane), number(1, food)
- world: robocup_arena
  source: commandgenerator2024
  text: give me an orange juice from the dresser
  skeleton: give me an {O#0} from the {P#1}
  frames:
  - action(robot, get, orange_juice, dresser, jane), number(1, orange_juice)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a banana from the filing cabinet
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, banana, filing_cabinet, jane), number(1, banana)
- world: robocup_arena
  source: commandgenerator2024
  text: grasp a snack from the bar and bring it to Adel in the living room
  skeleton: grasp a {C#0} from the {P#1} and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, get, snack, bar, adel), number(1, snack), person_room(adel, living_room)
- world: robocup_arena
  source: commandgenerator2024
  text: go to the living room then locate a cleaning supply and take it and give it to Adel in the bedroom
  skeleton: go to the {R#0} then locate a {C#1} and take it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, find, cleaning_supply, living_room, none), number(1, cleaning_supply)
  - action(robot, get, cleaning_supply, living_room, adel), number(1, cleaning_supply), person_room(adel, bedroom)
- world: robocup_arena
  source: commandgenerator2024
  text: locate a food in the bedroom then fetch it and bring it to Morgan in the bedroom
  skeleton: locate a {C#0} in the {R#1} then fetch it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, find, food, bedroom, none), number(1, food)
  - action(robot, get, food, bedroom, morgan), number(1, food), person_room(morgan, bedroom)
- world: robocup_arena
  source: commandgenerator2024
  text: fetch a snack from the kitchen counter and bring it to Axel in the office
  skeleton: fetch a {C#0} from the {P#1} and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, get, snack, kitchen_counter, axel), number(1, snack), person_room(axel, office)
- world: robocup_arena
  source: commandgenerator2024
  text: look for a peach in the living room then take it and deliver it to me
  skeleton: look for a {O#0} in the {R#1} then take it and deliver it to me
  frames:
  - action(robot, find, peach, living_room, none), number(1, peach)
  - action(robot, get, peach, living_room, jane), number(1, peach)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a cornflakes from the dresser
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, cornflakes, dresser, jane), number(1, cornflakes)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a banana from the side table
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, banana, side_table, jane), number(1, banana)
- world: robocup_arena
  source: commandgenerator2024
  text: bring me a red wine from the tv stand
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, red_wine, tv_stand, jane), number(1, red_wine)
- world: robocup_arena
  source: commandgenerator2024
  text: give me a noodles from the storage rack
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, noodles, storage_rack, jane), number(1, noodles)
- world: kejia_home
  source: commandgenerator2024
  text: take a drink from the bed and deliver it to me
  skeleton: take a {C#0} from the {P#1} and deliver it to me
  frames:
  - action(robot, get, drink, bed, jamie), number(1, drink)
- world: kejia_home
  source: commandgenerator2024
  text: go to the kitchen table then locate a container and take it and give it to Alex in the bedroom
  skeleton: go to the {L#0} then locate a {C#1} and take it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, kitchen_table)
  - action(robot, find, container, kitchen_table, none), number(1, container)
  - action(robot, get, container, kitchen_table, alex), number(1, container), person_room(alex, bedroom)
- world: kejia_home
  source: commandgenerator2024
  text: go to the tv cabinet then locate a food and get it and bring it to Alex in the kitchen
  skeleton: go to the {L#0} then locate a {C#1} and get it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, tv_cabinet)
  - action(robot, find, food, tv_cabinet, none), number(1, food)
  - action(robot, get, food, tv_cabinet, alex), number(1, food), person_room(alex, kitchen)
- world: kejia_home
  source: commandgenerator2024
  text: bring me an apple from the bed
  skeleton: bring me an {O#0} from the {P#1}
  frames:
  - action(robot, get, apple, bed, jamie), number(1, apple)
- world: kejia_home
  source: commandgenerator2024
  text: go to the bathroom then find a drink and fetch it and place it on the tea table
  skeleton: go to the {R#0} then find a {C#1} and fetch it and place it on the {P#2}
  frames:
  - action(robot, go, none, none, bathroom)
  - action(robot, find, drink, bathroom, none), number(1, drink)
  - action(robot, put, drink, bathroom, tea_table), number(1, drink)
- world: kejia_home
  source: commandgenerator2024
  text: get a cup from the tea table and put it on the bookshelf
  skeleton: get a {O#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, cup, tea_table, bookshelf), number(1, cup)
- world: kejia_home
  source: commandgenerator2024
  text: give me a cup from the bookshelf
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, cup, bookshelf, jamie), number(1, cup)
- world: kejia_home
  source: commandgenerator2024
  text: bring me a bread from the cupboard
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, bread, cupboard, jamie), number(1, bread)
- world: kejia_home
  source: commandgenerator2024
  text: look for a container in the kitchen then take it and put it on the tea table
  skeleton: look for a {C#0} in the {R#1} then take it and put it on the {P#2}
  frames:
  - action(robot, find, container, kitchen, none), number(1, container)
  - action(robot, put, container, kitchen, tea_table), number(1, container)
- world: kejia_home
  source: commandgenerator2024
  text: get a biscuit from the tea table and deliver it to Alex in the kitchen
  skeleton: get a {O#0} from the {P#1} and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, get, biscuit, tea_table, alex), number(1, biscuit), person_room(alex, kitchen)
- world: kejia_home
  source: commandgenerator2024
  text: go to the bedroom then find a water and fetch it and put it on the dining table
  skeleton: go to the {R#0} then find a {O#1} and fetch it and put it on the {P#2}
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, find, water, bedroom, none), number(1, water)
  - action(robot, put, water, bedroom, dining_table), number(1, water)
- world: kejia_home
  source: commandgenerator2024
  text: get a biscuit from the cupboard and deliver it to Jamie in the corridor1
  skeleton: get a {O#0} from the {P#1} and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, get, biscuit, cupboard, jamie), number(1, biscuit), person_room(jamie, corridor1)
- world: kejia_home
  source: commandgenerator2024
  text: take a fruit from the kitchen table and deliver it to Jamie in the living room
  skeleton: take a {C#0} from the {P#1} and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, get, fruit, kitchen_table, jamie), number(1, fruit), person_room(jamie, living_room)
- world: kejia_home
  source: commandgenerator2024
  text: get a fruit from the tea table and give it to me
  skeleton: get a {C#0} from the {P#1} and give it to me
  frames:
  - action(robot, get, fruit, tea_table, jamie), number(1, fruit)
- world: kejia_home
  source: commandgenerator2024
  text: grasp a food from the refrigerator and bring it to me
  skeleton: grasp a {C#0} from the {P#1} and bring it to me
  frames:
  - action(robot, get, food, refrigerator, jamie), number(1, food)
- world: kejia_home
  source: commandgenerator2024
  text: grasp a banana from the refrigerator and give it to me
  skeleton: grasp a {O#0} from the {P#1} and give it to me
  frames:
  - action(robot, get, banana, refrigerator, jamie), number(1, banana)
- world: kejia_home
  source: commandgenerator2024
  text: grasp a food from the sink and deliver it to me
  skeleton: grasp a {C#0} from the {P#1} and deliver it to me
  frames:
  - action(robot, get, food, sink, jamie), number(1, food)
- world: kejia_home
  source: commandgenerator2024
  text: locate a fruit in the study then fetch it and bring it to me
  skeleton: locate a {C#0} in the {R#1} then fetch it and bring it to me
  frames:
  - action(robot, find, fruit, study, none), number(1, fruit)
  - action(robot, get, fruit, study, jamie), number(1, fruit)
- world: kejia_home
  source: commandgenerator2024
  text: locate a biscuit in the corridor1 then take it and deliver it to me
  skeleton: locate a {O#0} in the {R#1} then take it and deliver it to me
  frames:
  - action(robot, find, biscuit, corridor1, none), number(1, biscuit)
  - action(robot, get, biscuit, corridor1, jamie), number(1, biscuit)
- world: kejia_home
  source: commandgenerator2024
  text: bring me a bread from the kitchen table
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, bread, kitchen_table, jamie), number(1, bread)
- world: kejia_home
  source: commandgenerator2024
  text: give me a juice from the cupboard
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, juice, cupboard, jamie), number(1, juice)
- world: kejia_home
  source: commandgenerator2024
  text: locate a bottle in the bedroom then fetch it and place it on the desk
  skeleton: locate a {O#0} in the {R#1} then fetch it and place it on the {P#2}
  frames:
  - action(robot, find, bottle, bedroom, none), number(1, bottle)
  - action(robot, put, bottle, bedroom, desk), number(1, bottle)
- world: kejia_home
  source: commandgenerator2024
  text: bring me a banana from the tv cabinet
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, banana, tv_cabinet, jamie), number(1, banana)
- world: kejia_home
  source: commandgenerator2024
  text: navigate to the kitchen then locate a food and fetch it and put it on the tv cabinet
  skeleton: navigate to the {R#0} then locate a {C#1} and fetch it and put it on the {P#2}
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, food, kitchen, none), number(1, food)
  - action(robot, put, food, kitchen, tv_cabinet), number(1, food)
- world: kejia_home
  source: commandgenerator2024
  text: grasp a bread from the dining table and place it on the shoe cabinet
  skeleton: grasp a {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, bread, dining_table, shoe_cabinet), number(1, bread)
- world: kejia_home
  source: commandgenerator2024
  text: give me a cup from the bed
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, cup, bed, jamie), number(1, cup)
- world: kejia_home
  source: commandgenerator2024
  text: fetch an apple from the bookshelf and place it on the cupboard
  skeleton: fetch an {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, apple, bookshelf, cupboard), number(1, apple)
- world: kejia_home
  source: commandgenerator2024
  text: locate a food in the corridor1 then get it and bring it to Jamie in the corridor1
  skeleton: locate a {C#0} in the {R#1} then get it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, find, food, corridor1, none), number(1, food)
  - action(robot, get, food, corridor1, jamie), number(1, food), person_room(jamie, corridor1)
- world: kejia_home
  source: commandgenerator2024
  text: navigate to the kitchen then find a food and get it and put it on the tv cabinet
  skeleton: navigate to the {R#0} then find a {C#1} and get it and put it on the {P#2}
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, food, kitchen, none), number(1, food)
  - action(robot, put, food, kitchen, tv_cabinet), number(1, food)
- world: kejia_home
  source: commandgenerator2024
  text: give me a coke from the tv cabinet
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, coke, tv_cabinet, jamie), number(1, coke)
- world: kejia_home
  source: commandgenerator2024
  text: go to the bed then locate a drink and get it and bring it to me
  skeleton: go to the {L#0} then locate a {C#1} and get it and bring it to me
  frames:
  - action(robot, go, none, none, bed)
  - action(robot, find, drink, bed, none), number(1, drink)
  - action(robot, get, drink, bed, jamie), number(1, drink)
- world: kejia_home
  source: commandgenerator2024
  text: navigate to the study then look for a bowl and take it and bring it to me
  skeleton: navigate to the {R#0} then look for a {O#1} and take it and bring it to me
  frames:
  - action(robot, go, none, none, study)
  - action(robot, find, bowl, study, none), number(1, bowl)
  - action(robot, get, bowl, study, jamie), number(1, bowl)
- world: kejia_home
  source: commandgenerator2024
  text: give me a chips from the tea table
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, chips, tea_table, jamie), number(1, chips)
- world: kejia_home
  source: commandgenerator2024
  text: go to the study then locate a bowl and grasp it and place it on the bookshelf
  skeleton: go to the {R#0} then locate a {O#1} and grasp it and place it on the {P#2}
  frames:
  - action(robot, go, none, none, study)
  - action(robot, find, bowl, study, none), number(1, bowl)
  - action(robot, put, bowl, study, bookshelf), number(1, bowl)
- world: kejia_home
  source: commandgenerator2024
  text: look for a drink in the kitchen then grasp it and place it on the bed
  skeleton: look for a {C#0} in the {R#1} then grasp it and place it on the {P#2}
  frames:
  - action(robot, find, drink, kitchen, none), number(1, drink)
  - action(robot, put, drink, kitchen, bed), number(1, drink)
- world: kejia_home
  source: commandgenerator2024
  text: take a water from the cupboard and bring it to me
  skeleton: take a {O#0} from the {P#1} and bring it to me
  frames:
  - action(robot, get, water, cupboard, jamie), number(1, water)
- world: kejia_home
  source: commandgenerator2024
  text: go to the sofa then look for a bottle and grasp it and bring it to me
  skeleton: go to the {L#0} then look for a {O#1} and grasp it and bring it to me
  frames:
  - action(robot, go, none, none, sofa)
  - action(robot, find, bottle, living_room, none), number(1, bottle)
  - action(robot, get, bottle, living_room, jamie), number(1, bottle)
- world: kejia_home
  source: commandgenerator2024
  text: grasp a water from the cupboard and place it on the nightstand
  skeleton: grasp a {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, water, cupboard, nightstand), number(1, water)
- world: kejia_home
  source: commandgenerator2024
  text: bring me a biscuit from the desk
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, biscuit, desk, jamie), number(1, biscuit)
- world: kejia_home
  source: commandgenerator2024
  text: locate a bottle in the kitchen then take it and give it to Jamie in the kitchen
  skeleton: locate a {O#0} in the {R#1} then take it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, find, bottle, kitchen, none), number(1, bottle)
  - action(robot, get, bottle, kitchen, jamie), number(1, bottle), person_room(jamie, kitchen)
- world: kejia_home
  source: commandgenerator2024
  text: find a beer in the bedroom then get it and put it on the desk
  skeleton: find a {O#0} in the {R#1} then get it and put it on the {P#2}
  frames:
  - action(robot, find, beer, bedroom, none), number(1, beer)
  - action(robot, put, beer, bedroom, desk), number(1, beer)
- world: kejia_home
  source: commandgenerator2024
  text: grasp a cup from the bookshelf and deliver it to Jamie in the living room
  skeleton: grasp a {O#0} from the {P#1} and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, get, cup, bookshelf, jamie), number(1, cup), person_room(jamie, living_room)
- world: kejia_home
  source: commandgenerator2024
  text: give me a bowl from the cupboard
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, bowl, cupboard, jamie), number(1, bowl)
- world: kejia_home
  source: commandgenerator2024
  text: bring me a bowl from the tea table
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, bowl, tea_table, jamie), number(1, bowl)
- world: kejia_home
  source: commandgenerator2024
  text: look for a water in the dining room then take it and bring it to me
  skeleton: look for a {O#0} in the {R#1} then take it and bring it to me
  frames:
  - action(robot, find, water, dining_room, none), number(1, water)
  - action(robot, get, water, dining_room, jamie), number(1, water)
- world: kejia_home
  source: commandgenerator2024
  text: take a chips from the refrigerator and deliver it to me
  skeleton: take a {O#0} from the {P#1} and deliver it to me
  frames:
  - action(robot, get, chips, refrigerator, jamie), number(1, chips)
- world: kejia_home
  source: commandgenerator2024
  text: fetch a drink from the sink and place it on the tv cabinet
  skeleton: fetch a {C#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, drink, sink, tv_cabinet), number(1, drink)
- world: kejia_home
  source: commandgenerator2024
  text: navigate to the kitchen table then look for a chips and grasp it and put it on the refrigerator
  skeleton: navigate to the {L#0} then look for a {O#1} and grasp it and put it on the {P#2}
  frames:
  - action(robot, go, none, none, kitchen_table)
  - action(robot, find, chips, kitchen_table, none), number(1, chips)
  - action(robot, put, chips, kitchen_table, refrigerator), number(1, chips)
- world: kejia_home
  source: commandgenerator2024
  text: look for a drink in the bathroom then fetch it and bring it to me
  skeleton: look for a {C#0} in the {R#1} then fetch it and bring it to me
  frames:
  - action(robot, find, drink, bathroom, none), number(1, drink)
  - action(robot, get, drink, bathroom, jamie), number(1, drink)
- world: kejia_home
  source: commandgenerator2024
  text: look for a fruit in the living room then fetch it and give it to me
  skeleton: look for a {C#0} in the {R#1} then fetch it and give it to me
  frames:
  - action(robot, find, fruit, living_room, none), number(1, fruit)
  - action(robot, get, fruit, living_room, jamie), number(1, fruit)
- world: kejia_home
  source: commandgenerator2024
  text: bring me a bowl from the bookshelf
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, bowl, bookshelf, jamie), number(1, bowl)
- world: kejia_home
  source: commandgenerator2024
  text: give me an apple from the dining table
  skeleton: give me an {O#0} from the {P#1}
  frames:
  - action(robot, get, apple, dining_table, jamie), number(1, apple)
- world: kejia_home
  source: commandgenerator2024
  text: look for a biscuit in the bedroom then take it and put it on the bed
  skeleton: look for a {O#0} in the {R#1} then take it and put it on the {P#2}
  frames:
  - action(robot, find, biscuit, bedroom, none), number(1, biscuit)
  - action(robot, put, biscuit, bedroom, bed), number(1, biscuit)
- world: kejia_home
  source: commandgenerator2024
  text: bring me a coke from the nightstand
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, coke, nightstand, jamie), number(1, coke)
- world: kejia_home
  source: commandgenerator2024
  text: find a container in the bathroom then grasp it and deliver it to Jamie in the bathroom
  skeleton: find a {C#0} in the {R#1} then grasp it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, find, container, bathroom, none), number(1, container)
  - action(robot, get, container, bathroom, jamie), number(1, container), person_room(jamie, bathroom)
- world: kejia_home
  source: commandgenerator2024
  text: get a food from the nightstand and bring it to Jamie in the bedroom
  skeleton: get a {C#0} from the {P#1} and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, get, food, nightstand, jamie), number(1, food), person_room(jamie, bedroom)
- world: kejia_home
  source: commandgenerator2024
  text: locate a biscuit in the corridor1 then fetch it and give it to Alex in the corridor1
  skeleton: locate a {O#0} in the {R#1} then fetch it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, find, biscuit, corridor1, none), number(1, biscuit)
  - action(robot, get, biscuit, corridor1, alex), number(1, biscuit), person_room(alex, corridor1)
- world: kejia_home
  source: commandgenerator2024
  text: find a biscuit in the bathroom then fetch it and place it on the sink
  skeleton: find a {O#0} in the {R#1} then fetch it and place it on the {P#2}
  frames:
  - action(robot, find, biscuit, bathroom, none), number(1, biscuit)
  - action(robot, put, biscuit, bathroom, sink), number(1, biscuit)
- world: kejia_home
  source: commandgenerator2024
  text: get a food from the tv cabinet and give it to me
  skeleton: get a {C#0} from the {P#1} and give it to me
  frames:
  - action(robot, get, food, tv_cabinet, jamie), number(1, food)
- world: kejia_home
  source: commandgenerator2024
  text: look for a fruit in the study then fetch it and put it on the tea table
  skeleton: look for a {C#0} in the {R#1} then fetch it and put it on the {P#2}
  frames:
  - action(robot, find, fruit, study, none), number(1, fruit)
  - action(robot, put, fruit, study, tea_table), number(1, fruit)
- world: kejia_home
  source: commandgenerator2024
  text: give me a biscuit from the nightstand
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, biscuit, nightstand, jamie), number(1, biscuit)
- world: kejia_home
  source: commandgenerator2024
  text: give me a coke from the tea table
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, coke, tea_table, jamie), number(1, coke)
- world: kejia_home
  source: commandgenerator2024
  text: navigate to the oven then find a fruit and fetch it and give it to me
  skeleton: navigate to the {L#0} then find a {C#1} and fetch it and give it to me
  frames:
  - action(robot, go, none, none, oven)
  - action(robot, find, fruit, kitchen, none), number(1, fruit)
  - action(robot, get, fruit, kitchen, jamie), number(1, fruit)
- world: kejia_home
  source: commandgenerator2024
  text: navigate to the bathroom then locate a drink and get it and deliver it to me
  skeleton: navigate to the {R#0} then locate a {C#1} and get it and deliver it to me
  frames:
  - action(robot, go, none, none, bathroom)
  - action(robot, find, drink, bathroom, none), number(1, drink)
  - action(robot, get, drink, bathroom, jamie), number(1, drink)
- world: kejia_home
  source: commandgenerator2024
  text: locate a cup in the kitchen then take it and bring it to me
  skeleton: locate a {O#0} in the {R#1} then take it and bring it to me
  frames:
  - action(robot, find, cup, kitchen, none), number(1, cup)
  - action(robot, get, cup, kitchen, jamie), number(1, cup)
- world: kejia_home
  source: commandgenerator2024
  text: locate a food in the corridor1 then grasp it and deliver it to me
  skeleton: locate a {C#0} in the {R#1} then grasp it and deliver it to me
  frames:
  - action(robot, find, food, corridor1, none), number(1, food)
  - action(robot, get, food, corridor1, jamie), number(1, food)
- world: kejia_home
  source: commandgenerator2024
  text: go to the bedroom then look for a drink and fetch it and bring it to me
  skeleton: go to the {R#0} then look for a {C#1} and fetch it and bring it to me
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, find, drink, bedroom, none), number(1, drink)
  - action(robot, get, drink, bedroom, jamie), number(1, drink)
- world: kejia_home
  source: commandgenerator2024
  text: give me a coke from the desk
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, coke, desk, jamie), number(1, coke)
- world: kejia_home
  source: commandgenerator2024
  text: bring me a banana from the bookshelf
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, banana, bookshelf, jamie), number(1, banana)
- world: kejia_home
  source: commandgenerator2024
  text: bring me a banana from the desk
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, banana, desk, jamie), number(1, banana)
- world: kejia_home
  source: commandgenerator2024
  text: find an orange in the bedroom then grasp it and bring it to Alex in the bedroom
  skeleton: find an {O#0} in the {R#1} then grasp it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, find, orange, bedroom, none), number(1, orange)
  - action(robot, get, orange, bedroom, alex), number(1, orange), person_room(alex, bedroom)
- world: kejia_home
  source: commandgenerator2024
  text: bring me a bowl from the nightstand
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, bowl, nightstand, jamie), number(1, bowl)
- world: kejia_home
  source: commandgenerator2024
  text: get a bottle from the nightstand and bring it to me
  skeleton: get a {O#0} from the {P#1} and bring it to me
  frames:
  - action(robot, get, bottle, nightstand, jamie), number(1, bottle)
- world: kejia_home
  source: commandgenerator2024
  text: grasp an apple from the refrigerator and put it on the tv cabinet
  skeleton: grasp an {O#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, apple, refrigerator, tv_cabinet), number(1, apple)
- world: kejia_home
  source: commandgenerator2024
  text: navigate to the desk then look for a banana and take it and give it to me
  skeleton: navigate to the {L#0} then look for a {O#1} and take it and give it to me
  frames:
  - action(robot, go, none, none, desk)
  - action(robot, find, banana, desk, none), number(1, banana)
  - action(robot, get, banana, desk, jamie), number(1, banana)
- world: kejia_home
  source: commandgenerator2024
  text: navigate to the tea table then look for a cup and get it and deliver it to Jamie in the bathroom
  skeleton: navigate to the {L#0} then look for a {O#1} and get it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, tea_table)
  - action(robot, find, cup, tea_table, none), number(1, cup)
  - action(robot, get, cup, tea_table, jamie), number(1, cup), person_room(jamie, bathroom)
- world: kejia_home
  source: commandgenerator2024
  text: get a container from the cupboard and put it on the refrigerator
  skeleton: get a {C#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, container, cupboard, refrigerator), number(1, container)
- world: kejia_home
  source: commandgenerator2024
  text: grasp a water from the kitchen table and bring it to me
  skeleton: grasp a {O#0} from the {P#1} and bring it to me
  frames:
  - action(robot, get, water, kitchen_table, jamie), number(1, water)
- world: kejia_home
  source: commandgenerator2024
  text: take a drink from the cupboard and give it to Alex in the corridor1
  skeleton: take a {C#0} from the {P#1} and give it to {N#2} in the {R#3}
  frames:
  - action(robot, get, drink, cupboard, alex), number(1, drink), person_room(alex, corridor1)
- world: kejia_home
  source: commandgenerator2024
  text: bring me an orange from the desk
  skeleton: bring me an {O#0} from the {P#1}
  frames:
  - action(robot, get, orange, desk, jamie), number(1, orange)
- world: kejia_home
  source: commandgenerator2024
  text: look for a chips in the dining room then fetch it and bring it to Alex in the dining room
  skeleton: look for a {O#0} in the {R#1} then fetch it and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, find, chips, dining_room, none), number(1, chips)
  - action(robot, get, chips, dining_room, alex), number(1, chips), person_room(alex, dining_room)
- world: kejia_home
  source: commandgenerator2024
  text: fetch a bowl from the dining table and bring it to Alex in the study
  skeleton: fetch a {O#0} from the {P#1} and bring it to {N#2} in the {R#3}
  frames:
  - action(robot, get, bowl, dining_table, alex), number(1, bowl), person_room(alex, study)
- world: kejia_home
  source: commandgenerator2024
  text: grasp a food from the nightstand and give it to me
  skeleton: grasp a {C#0} from the {P#1} and give it to me
  frames:
  - action(robot, get, food, nightstand, jamie), number(1, food)
- world: kejia_home
  source: commandgenerator2024
  text: navigate to the dining table then look for a bottle and grasp it and deliver it to me
  skeleton: navigate to the {L#0} then look for a {O#1} and grasp it and deliver it to me
  frames:
  - action(robot, go, none, none, dining_table)
  - action(robot, find, bottle, dining_table, none), number(1, bottle)
  - action(robot, get, bottle, dining_table, jamie), number(1, bottle)
- world: kejia_home
  source: commandgenerator2024
  text: give me an apple from the sink
  skeleton: give me an {O#0} from the {P#1}
  frames:
  - action(robot, get, apple, sink, jamie), number(1, apple)
- world: kejia_home
  source: commandgenerator2024
  text: get a cup from the refrigerator and place it on the tv cabinet
  skeleton: get a {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, cup, refrigerator, tv_cabinet), number(1, cup)
- world: kejia_home
  source: commandgenerator2024
  text: go to the kitchen then look for a bread and grasp it and place it on the desk
  skeleton: go to the {R#0} then look for a {O#1} and grasp it and place it on the {P#2}
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, bread, kitchen, none), number(1, bread)
  - action(robot, put, bread, kitchen, desk), number(1, bread)
- world: kejia_home
  source: commandgenerator2024
  text: locate a biscuit in the bedroom then take it and deliver it to me
  skeleton: locate a {O#0} in the {R#1} then take it and deliver it to me
  frames:
  - action(robot, find, biscuit, bedroom, none), number(1, biscuit)
  - action(robot, get, biscuit, bedroom, jamie), number(1, biscuit)
- world: kejia_home
  source: commandgenerator2024
  text: go to the sofa then find a drink and get it and put it on the bed
  skeleton: go to the {L#0} then find a {C#1} and get it and put it on the {P#2}
  frames:
  - action(robot, go, none, none, sofa)
  - action(robot, find, drink, living_room, none), number(1, drink)
  - action(robot, put, drink, living_room, bed), number(1, drink)
- world: kejia_home
  source: commandgenerator2024
  text: find an apple in the kitchen then grasp it and put it on the cupboard
  skeleton: find an {O#0} in the {R#1} then grasp it and put it on the {P#2}
  frames:
  - action(robot, find, apple, kitchen, none), number(1, apple)
  - action(robot, put, apple, kitchen, cupboard), number(1, apple)
- world: kejia_home
  source: commandgenerator2024
  text: bring me a bread from the sink
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, bread, sink, jamie), number(1, bread)
- world: kejia_home
  source: commandgenerator2024
  text: fetch an orange from the tv cabinet and deliver it to me
  skeleton: fetch an {O#0} from the {P#1} and deliver it to me
  frames:
  - action(robot, get, orange, tv_cabinet, jamie), number(1, orange)
- world: kejia_home
  source: commandgenerator2024
  text: go to the kitchen then find a container and fetch it and give it to Alex in the living room
  skeleton: go to the {R#0} then find a {C#1} and fetch it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, container, kitchen, none), number(1, container)
  - action(robot, get, container, kitchen, alex), number(1, container), person_room(alex, living_room)
- world: kejia_home
  source: commandgenerator2024
  text: give me a bottle from the desk
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, bottle, desk, jamie), number(1, bottle)
- world: kejia_home
  source: commandgenerator2024
  text: fetch a water from the nightstand and put it on the bed
  skeleton: fetch a {O#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, water, nightstand, bed), number(1, water)
- world: kejia_home
  source: commandgenerator2024
  text: locate a chips in the corridor1 then fetch it and deliver it to Jamie in the corridor1
  skeleton: locate a {O#0} in the {R#1} then fetch it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, find, chips, corridor1, none), number(1, chips)
  - action(robot, get, chips, corridor1, jamie), number(1, chips), person_room(jamie, corridor1)
- world: kejia_home
  source: commandgenerator2024
  text: give me a cup from the tv cabinet
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, cup, tv_cabinet, jamie), number(1, cup)
- world: kejia_home
  source: commandgenerator2024
  text: give me a juice from the sink
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, juice, sink, jamie), number(1, juice)
- world: kejia_home
  source: commandgenerator2024
  text: give me a juice from the nightstand
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, juice, nightstand, jamie), number(1, juice)
- world: kejia_home
  source: commandgenerator2024
  text: fetch a juice from the tv cabinet and deliver it to me
  skeleton: fetch a {O#0} from the {P#1} and deliver it to me
  frames:
  - action(robot, get, juice, tv_cabinet, jamie), number(1, juice)
- world: kejia_home
  source: commandgenerator2024
  text: find a banana in the bathroom then take it and deliver it to Alex in the bathroom
  skeleton: find a {O#0} in the {R#1} then take it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, find, banana, bathroom, none), number(1, banana)
  - action(robot, get, banana, bathroom, alex), number(1, banana), person_room(alex, bathroom)
- world: kejia_home
  source: commandgenerator2024
  text: take a food from the dining table and put it on the nightstand
  skeleton: take a {C#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, food, dining_table, nightstand), number(1, food)
- world: kejia_home
  source: commandgenerator2024
  text: find an orange in the corridor1 then take it and give it to me
  skeleton: find an {O#0} in the {R#1} then take it and give it to me
  frames:
  - action(robot, find, orange, corridor1, none), number(1, orange)
  - action(robot, get, orange, corridor1, jamie), number(1, orange)
- world: kejia_home
  source: commandgenerator2024
  text: fetch an apple from the dining table and deliver it to Alex in the kitchen
  skeleton: fetch an {O#0} from the {P#1} and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, get, apple, dining_table, alex), number(1, apple), person_room(alex, kitchen)
- world: kejia_home
  source: commandgenerator2024
  text: navigate to the bedroom then find an orange and fetch it and place it on the nightstand
  skeleton: navigate to the {R#0} then find an {O#1} and fetch it and place it on the {P#2}
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, find, orange, bedroom, none), number(1, orange)
  - action(robot, put, orange, bedroom, nightstand), number(1, orange)
- world: kejia_home
  source: commandgenerator2024
  text: go to the kitchen table then find a food and fetch it and put it on the bed
  skeleton: go to the {L#0} then find a {C#1} and fetch it and put it on the {P#2}
  frames:
  - action(robot, go, none, none, kitchen_table)
  - action(robot, find, food, kitchen_table, none), number(1, food)
  - action(robot, put, food, kitchen_table, bed), number(1, food)
- world: kejia_home
  source: commandgenerator2024
  text: fetch a coke from the tv cabinet and place it on the kitchen table
  skeleton: fetch a {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, coke, tv_cabinet, kitchen_table), number(1, coke)
- world: kejia_home
  source: commandgenerator2024
  text: go to the kitchen table then locate a beer and grasp it and give it to Alex in the kitchen
  skeleton: go to the {L#0} then locate a {O#1} and grasp it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, kitchen_table)
  - action(robot, find, beer, kitchen_table, none), number(1, beer)
  - action(robot, get, beer, kitchen_table, alex), number(1, beer), person_room(alex, kitchen)
- world: kejia_home
  source: commandgenerator2024
  text: look for a water in the dining room then grasp it and deliver it to Jamie in the dining room
  skeleton: look for a {O#0} in the {R#1} then grasp it and deliver it to {N#2} in the {R#3}
  frames:
  - action(robot, find, water, dining_room, none), number(1, water)
  - action(robot, get, water, dining_room, jamie), number(1, water), person_room(jamie, dining_room)
- world: kejia_home
  source: commandgenerator2024
  text: give me a banana from the bed
  skeleton: give me a {O#0} from the {P#1}
  frames:
  - action(robot, get, banana, bed, jamie), number(1, banana)
- world: kejia_home
  source: commandgenerator2024
  text: navigate to the kitchen then find a drink and take it and give it to me
  skeleton: navigate to the {R#0} then find a {C#1} and take it and give it to me
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, drink, kitchen, none), number(1, drink)
  - action(robot, get, drink, kitchen, jamie), number(1, drink)
- world: kejia_home
  source: commandgenerator2024
  text: navigate to the shoe cabinet then look for a chips and fetch it and put it on the desk
  skeleton: navigate to the {L#0} then look for a {O#1} and fetch it and put it on the {P#2}
  frames:
  - action(robot, go, none, none, shoe_cabinet)
  - action(robot, find, chips, shoe_cabinet, none), number(1, chips)
  - action(robot, put, chips, shoe_cabinet, desk), number(1, chips)
- world: kejia_home
  source: commandgenerator2024
  text: bring me a banana from the nightstand
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, banana, nightstand, jamie), number(1, banana)
- world: kejia_home
  source: commandgenerator2024
  text: go to the sink then look for a drink and fetch it and give it to Alex in the dining room
  skeleton: go to the {L#0} then look for a {C#1} and fetch it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, sink)
  - action(robot, find, drink, sink, none), number(1, drink)
  - action(robot, get, drink, sink, alex), number(1, drink), person_room(alex, dining_room)
- world: kejia_home
  source: commandgenerator2024
  text: bring me a juice from the tv cabinet
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, juice, tv_cabinet, jamie), number(1, juice)
- world: kejia_home
  source: commandgenerator2024
  text: look for a bowl in the kitchen then fetch it and put it on the bed
  skeleton: look for a {O#0} in the {R#1} then fetch it and put it on the {P#2}
  frames:
  - action(robot, find, bowl, kitchen, none), number(1, bowl)
  - action(robot, put, bowl, kitchen, bed), number(1, bowl)
- world: kejia_home
  source: commandgenerator2024
  text: bring me a juice from the dining table
  skeleton: bring me a {O#0} from the {P#1}
  frames:
  - action(robot, get, juice, dining_table, jamie), number(1, juice)
- world: kejia_home
  source: commandgenerator2024
  text: take a food from the cupboard and place it on the nightstand
  skeleton: take a {C#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, food, cupboard, nightstand), number(1, food)
- world: kejia_home
  source: commandgenerator2024
  text: navigate to the bathroom then locate a container and get it and give it to Jamie in the bedroom
  skeleton: navigate to the {R#0} then locate a {C#1} and get it and give it to {N#2} in the {R#3}
  frames:
  - action(robot, go, none, none, bathroom)
  - action(robot, find, container, bathroom, none), number(1, container)
  - action(robot, get, container, bathroom, jamie), number(1, container), person_room(jamie, bedroom)
- world: kejia_home
  source: commandgenerator2024
  text: locate a biscuit in the living room then get it and deliver it to me
  skeleton: locate a {O#0} in the {R#1} then get it and deliver it to me
  frames:
  - action(robot, find, biscuit, living_room, none), number(1, biscuit)
  - action(robot, get, biscuit, living_room, jamie), number(1, biscuit)
- world: robocup_arena
  source: gpsr2019
  text: find the dishes in the living room
  skeleton: find the {CP#0} in the {R#1}
  frames:
  - action(robot, find, dish, living_room, none), number(2, dish)
- world: robocup_arena
  source: gpsr2019
  text: give me the drink
  skeleton: give me the {C#0}
  frames:
  - action(robot, get, drink, none, jane), number(1, drink)
- world: robocup_arena
  source: gpsr2019
  text: bring the tuna from the living room to the dishwasher
  skeleton: bring the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, tuna, living_room, dishwasher), number(1, tuna)
- world: robocup_arena
  source: gpsr2019
  text: take the cookies from the living room to the desk
  skeleton: take the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, cookies, living_room, desk), number(1, cookies)
- world: robocup_arena
  source: gpsr2019
  text: bring the fork to the dresser
  skeleton: bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, fork, none, dresser), number(1, fork)
- world: robocup_arena
  source: gpsr2019
  text: find the fruits in the bedroom
  skeleton: find the {CP#0} in the {R#1}
  frames:
  - action(robot, find, fruit, bedroom, none), number(2, fruit)
- world: robocup_arena
  source: gpsr2019
  text: bring me the dish
  skeleton: bring me the {C#0}
  frames:
  - action(robot, get, dish, none, jane), number(1, dish)
- world: robocup_arena
  source: gpsr2019
  text: give dish to me
  skeleton: give {C#0} to me
  frames:
  - action(robot, get, dish, none, jane), number(1, dish)
- world: robocup_arena
  source: gpsr2019
  text: go to the bedside table, find the pear, and deliver it to me
  skeleton: go to the {P#0}, find the {O#1}, and deliver it to me
  frames:
  - action(robot, go, none, none, bedside_table)
  - action(robot, find, pear, bedside_table, none), number(1, pear)
  - action(robot, get, pear, bedside_table, jane), number(1, pear)
- world: robocup_arena
  source: gpsr2019
  text: Could you please navigate to the coffee table, find the spam, and put it on the dining table
  skeleton: Could you please navigate to the {P#0}, find the {O#1}, and put it on the {P#2}
  frames:
  - action(robot, go, none, none, coffee_table)
  - action(robot, find, spam, coffee_table, none), number(1, spam)
  - action(robot, put, spam, coffee_table, dining_table), number(1, spam)
- world: robocup_arena
  source: gpsr2019
  text: give me the bowl
  skeleton: give me the {O#0}
  frames:
  - action(robot, get, bowl, none, jane), number(1, bowl)
- world: robocup_arena
  source: gpsr2019
  text: Could you please navigate to the storage rack, find the mug, and deliver it to Jules at the dishwasher
  skeleton: Could you please navigate to the {P#0}, find the {O#1}, and deliver it to {N#2} at the {L#3}
  frames:
  - action(robot, go, none, none, storage_rack)
  - action(robot, find, mug, storage_rack, none), number(1, mug)
  - action(robot, get, mug, storage_rack, jules), number(1, mug), person_room(jules, kitchen)
- world: robocup_arena
  source: gpsr2019
  text: Could you please deliver drink to me
  skeleton: Could you please deliver {C#0} to me
  frames:
  - action(robot, get, drink, none, jane), number(1, drink)
- world: robocup_arena
  source: gpsr2019
  text: look for the food in the living room
  skeleton: look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, food, living_room, none), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: deliver toy to me
  skeleton: deliver {C#0} to me
  frames:
  - action(robot, get, toy, none, jane), number(1, toy)
- world: robocup_arena
  source: gpsr2019
  text: Please bring me the crackers from the dining table
  skeleton: Please bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, crackers, dining_table, jane), number(1, crackers)
- world: robocup_arena
  source: gpsr2019
  text: Could you go to the side table, locate the tuna, and bring it to me
  skeleton: Could you go to the {P#0}, locate the {O#1}, and bring it to me
  frames:
  - action(robot, go, none, none, side_table)
  - action(robot, find, tuna, side_table, none), number(1, tuna)
  - action(robot, get, tuna, side_table, jane), number(1, tuna)
- world: robocup_arena
  source: gpsr2019
  text: Could you please take the red wine to the desk
  skeleton: Could you please take the {O#0} to the {P#1}
  frames:
  - action(robot, put, red_wine, none, desk), number(1, red_wine)
- world: robocup_arena
  source: gpsr2019
  text: grasp the spam from the tv stand and deliver it to me
  skeleton: grasp the {O#0} from the {P#1} and deliver it to me
  frames:
  - action(robot, get, spam, tv_stand, jane), number(1, spam)
- world: robocup_arena
  source: gpsr2019
  text: look for the drink in the living room
  skeleton: look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, drink, living_room, none), number(1, drink)
- world: robocup_arena
  source: gpsr2019
  text: find the snacks in the living room
  skeleton: find the {CP#0} in the {R#1}
  frames:
  - action(robot, find, snack, living_room, none), number(2, snack)
- world: robocup_arena
  source: gpsr2019
  text: give me the iced tea from the sink
  skeleton: give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, iced_tea, sink, jane), number(1, iced_tea)
- world: robocup_arena
  source: gpsr2019
  text: Could you bring me the sponge from the pantry
  skeleton: Could you bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, sponge, pantry, jane), number(1, sponge)
- world: robocup_arena
  source: gpsr2019
  text: give me the fruit
  skeleton: give me the {C#0}
  frames:
  - action(robot, get, fruit, none, jane), number(1, fruit)
- world: robocup_arena
  source: gpsr2019
  text: bring the apple to the sideboard
  skeleton: bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, apple, none, sideboard), number(1, apple)
- world: robocup_arena
  source: gpsr2019
  text: Please bring the rubiks cube from the dining room to the sink
  skeleton: Please bring the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, rubiks_cube, dining_room, sink), number(1, rubiks_cube)
- world: robocup_arena
  source: gpsr2019
  text: Please bring the soap to the filing cabinet
  skeleton: Please bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, soap, none, filing_cabinet), number(1, soap)
- world: robocup_arena
  source: gpsr2019
  text: Robot please give me the fruit
  skeleton: Robot please give me the {C#0}
  frames:
  - action(robot, get, fruit, none, jane), number(1, fruit)
- world: robocup_arena
  source: gpsr2019
  text: Could you please deliver fruit to me
  skeleton: Could you please deliver {C#0} to me
  frames:
  - action(robot, get, fruit, none, jane), number(1, fruit)
- world: robocup_arena
  source: gpsr2019
  text: bring me the toy
  skeleton: bring me the {C#0}
  frames:
  - action(robot, get, toy, none, jane), number(1, toy)
- world: robocup_arena
  source: gpsr2019
  text: Could you please locate the dishes in the dining room
  skeleton: Could you please locate the {CP#0} in the {R#1}
  frames:
  - action(robot, find, dish, dining_room, none), number(2, dish)
- world: robocup_arena
  source: gpsr2019
  text: look for the fruit in the bedroom
  skeleton: look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, fruit, bedroom, none), number(1, fruit)
- world: robocup_arena
  source: gpsr2019
  text: bring me the drink
  skeleton: bring me the {C#0}
  frames:
  - action(robot, get, drink, none, jane), number(1, drink)
- world: robocup_arena
  source: gpsr2019
  text: go to the side table, locate the peach, and place it on the coffee table
  skeleton: go to the {P#0}, locate the {O#1}, and place it on the {P#2}
  frames:
  - action(robot, go, none, none, side_table)
  - action(robot, find, peach, side_table, none), number(1, peach)
  - action(robot, put, peach, side_table, coffee_table), number(1, peach)
- world: robocup_arena
  source: gpsr2019
  text: deliver drink to me
  skeleton: deliver {C#0} to me
  frames:
  - action(robot, get, drink, none, jane), number(1, drink)
- world: robocup_arena
  source: gpsr2019
  text: give fruit to me
  skeleton: give {C#0} to me
  frames:
  - action(robot, get, fruit, none, jane), number(1, fruit)
- world: robocup_arena
  source: gpsr2019
  text: grasp the apple from the dishwasher and give it to me
  skeleton: grasp the {O#0} from the {P#1} and give it to me
  frames:
  - action(robot, get, apple, dishwasher, jane), number(1, apple)
- world: robocup_arena
  source: gpsr2019
  text: look for the fruit in the living room
  skeleton: look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, fruit, living_room, none), number(1, fruit)
- world: robocup_arena
  source: gpsr2019
  text: locate three fruits in the kitchen
  skeleton: locate three {CP#0} in the {R#1}
  frames:
  - action(robot, find, fruit, kitchen, none), number(3, fruit)
- world: robocup_arena
  source: gpsr2019
  text: look for three snacks in the dining room
  skeleton: look for three {CP#0} in the {R#1}
  frames:
  - action(robot, find, snack, dining_room, none), number(3, snack)
- world: robocup_arena
  source: gpsr2019
  text: Could you please give me the snack
  skeleton: Could you please give me the {C#0}
  frames:
  - action(robot, get, snack, none, jane), number(1, snack)
- world: robocup_arena
  source: gpsr2019
  text: put the rubiks cube on the coffee table
  skeleton: put the {O#0} on the {P#1}
  frames:
  - action(robot, put, rubiks_cube, none, coffee_table), number(1, rubiks_cube)
- world: robocup_arena
  source: gpsr2019
  text: bring fruit to me
  skeleton: bring {C#0} to me
  frames:
  - action(robot, get, fruit, none, jane), number(1, fruit)
- world: robocup_arena
  source: gpsr2019
  text: deliver food to me
  skeleton: deliver {C#0} to me
  frames:
  - action(robot, get, food, none, jane), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: Could you please give me the orange juice from the refrigerator
  skeleton: Could you please give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, orange_juice, refrigerator, jane), number(1, orange_juice)
- world: robocup_arena
  source: gpsr2019
  text: look for three cleaning supplies in the bedroom
  skeleton: look for three {CP#0} in the {R#1}
  frames:
  - action(robot, find, cleaning_supply, bedroom, none), number(3, cleaning_supply)
- world: robocup_arena
  source: gpsr2019
  text: bring me the teddy bear from the bar
  skeleton: bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, teddy_bear, bar, jane), number(1, teddy_bear)
- world: robocup_arena
  source: gpsr2019
  text: Robot please grasp the brush from the sink and place it on the pantry
  skeleton: Robot please grasp the {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, brush, sink, pantry), number(1, brush)
- world: robocup_arena
  source: gpsr2019
  text: Could you place the banana on the dresser
  skeleton: Could you place the {O#0} on the {P#1}
  frames:
  - action(robot, put, banana, none, dresser), number(1, banana)
- world: robocup_arena
  source: gpsr2019
  text: Robot please bring the pear to the sink
  skeleton: Robot please bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, pear, none, sink), number(1, pear)
- world: robocup_arena
  source: gpsr2019
  text: look for the toys in the living room
  skeleton: look for the {CP#0} in the {R#1}
  frames:
  - action(robot, find, toy, living_room, none), number(2, toy)
- world: robocup_arena
  source: gpsr2019
  text: go to the refrigerator, find the tropical juice, and bring it to me
  skeleton: go to the {P#0}, find the {O#1}, and bring it to me
  frames:
  - action(robot, go, none, none, refrigerator)
  - action(robot, find, tropical_juice, refrigerator, none), number(1, tropical_juice)
  - action(robot, get, tropical_juice, refrigerator, jane), number(1, tropical_juice)
- world: robocup_arena
  source: gpsr2019
  text: Could you please bring me the fruit
  skeleton: Could you please bring me the {C#0}
  frames:
  - action(robot, get, fruit, none, jane), number(1, fruit)
- world: robocup_arena
  source: gpsr2019
  text: find three food in the bedroom
  skeleton: find three {CP#0} in the {R#1}
  frames:
  - action(robot, find, food, bedroom, none), number(3, food)
- world: robocup_arena
  source: gpsr2019
  text: Robot please take the teddy bear from the bedroom to the dishwasher
  skeleton: Robot please take the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, teddy_bear, bedroom, dishwasher), number(1, teddy_bear)
- world: robocup_arena
  source: gpsr2019
  text: take the dice to the tv stand
  skeleton: take the {O#0} to the {P#1}
  frames:
  - action(robot, put, dice, none, tv_stand), number(1, dice)
- world: robocup_arena
  source: gpsr2019
  text: deliver fruit to me
  skeleton: deliver {C#0} to me
  frames:
  - action(robot, get, fruit, none, jane), number(1, fruit)
- world: robocup_arena
  source: gpsr2019
  text: Robot please look for three cleaning supplies in the dining room
  skeleton: Robot please look for three {CP#0} in the {R#1}
  frames:
  - action(robot, find, cleaning_supply, dining_room, none), number(3, cleaning_supply)
- world: robocup_arena
  source: gpsr2019
  text: find three snacks in the bedroom
  skeleton: find three {CP#0} in the {R#1}
  frames:
  - action(robot, find, snack, bedroom, none), number(3, snack)
- world: robocup_arena
  source: gpsr2019
  text: take the pear to the sink
  skeleton: take the {O#0} to the {P#1}
  frames:
  - action(robot, put, pear, none, sink), number(1, pear)
- world: robocup_arena
  source: gpsr2019
  text: deliver the iced tea to me
  skeleton: deliver the {O#0} to me
  frames:
  - action(robot, get, iced_tea, none, jane), number(1, iced_tea)
- world: robocup_arena
  source: gpsr2019
  text: find three fruits in the living room
  skeleton: find three {CP#0} in the {R#1}
  frames:
  - action(robot, find, fruit, living_room, none), number(3, fruit)
- world: robocup_arena
  source: gpsr2019
  text: bring the rubiks cube from the living room to the kitchen counter
  skeleton: bring the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, rubiks_cube, living_room, kitchen_counter), number(1, rubiks_cube)
- world: robocup_arena
  source: gpsr2019
  text: Please look for three fruits in the office
  skeleton: Please look for three {CP#0} in the {R#1}
  frames:
  - action(robot, find, fruit, office, none), number(3, fruit)
- world: robocup_arena
  source: gpsr2019
  text: bring me the teddy bear from the dresser
  skeleton: bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, teddy_bear, dresser, jane), number(1, teddy_bear)
- world: robocup_arena
  source: gpsr2019
  text: Could you please locate the toy in the kitchen
  skeleton: Could you please locate the {C#0} in the {R#1}
  frames:
  - action(robot, find, toy, kitchen, none), number(1, toy)
- world: robocup_arena
  source: gpsr2019
  text: locate the drinks in the kitchen
  skeleton: locate the {CP#0} in the {R#1}
  frames:
  - action(robot, find, drink, kitchen, none), number(2, drink)
- world: robocup_arena
  source: gpsr2019
  text: take the chocolate bar to the bed
  skeleton: take the {O#0} to the {P#1}
  frames:
  - action(robot, put, chocolate_bar, none, bed), number(1, chocolate_bar)
- world: robocup_arena
  source: gpsr2019
  text: Could you look for three fruits in the kitchen
  skeleton: Could you look for three {CP#0} in the {R#1}
  frames:
  - action(robot, find, fruit, kitchen, none), number(3, fruit)
- world: robocup_arena
  source: gpsr2019
  text: Could you take the water to the coffee table
  skeleton: Could you take the {O#0} to the {P#1}
  frames:
  - action(robot, put, water, none, coffee_table), number(1, water)
- world: robocup_arena
  source: gpsr2019
  text: Could you put the knife on the office shelf
  skeleton: Could you put the {O#0} on the {P#1}
  frames:
  - action(robot, put, knife, none, office_shelf), number(1, knife)
- world: robocup_arena
  source: gpsr2019
  text: take the milk to the sofa
  skeleton: take the {O#0} to the {P#1}
  frames:
  - action(robot, put, milk, none, sofa), number(1, milk)
- world: robocup_arena
  source: gpsr2019
  text: find the drink in the bedroom
  skeleton: find the {C#0} in the {R#1}
  frames:
  - action(robot, find, drink, bedroom, none), number(1, drink)
- world: robocup_arena
  source: gpsr2019
  text: Robot please look for the dishes in the bedroom
  skeleton: Robot please look for the {CP#0} in the {R#1}
  frames:
  - action(robot, find, dish, bedroom, none), number(2, dish)
- world: robocup_arena
  source: gpsr2019
  text: give drink to me
  skeleton: give {C#0} to me
  frames:
  - action(robot, get, drink, none, jane), number(1, drink)
- world: robocup_arena
  source: gpsr2019
  text: Robot please deliver toy to me
  skeleton: Robot please deliver {C#0} to me
  frames:
  - action(robot, get, toy, none, jane), number(1, toy)
- world: robocup_arena
  source: gpsr2019
  text: Please locate the snack in the bedroom
  skeleton: Please locate the {C#0} in the {R#1}
  frames:
  - action(robot, find, snack, bedroom, none), number(1, snack)
- world: robocup_arena
  source: gpsr2019
  text: take the teddy bear from the dining room to the kitchen table
  skeleton: take the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, teddy_bear, dining_room, kitchen_table), number(1, teddy_bear)
- world: robocup_arena
  source: gpsr2019
  text: bring me the fruit
  skeleton: bring me the {C#0}
  frames:
  - action(robot, get, fruit, none, jane), number(1, fruit)
- world: robocup_arena
  source: gpsr2019
  text: Robot please locate the drinks in the dining room
  skeleton: Robot please locate the {CP#0} in the {R#1}
  frames:
  - action(robot, find, drink, dining_room, none), number(2, drink)
- world: robocup_arena
  source: gpsr2019
  text: Could you bring me the fruit
  skeleton: Could you bring me the {C#0}
  frames:
  - action(robot, get, fruit, none, jane), number(1, fruit)
- world: robocup_arena
  source: gpsr2019
  text: take the iced tea from the coffee table and put it on the sofa
  skeleton: take the {O#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, iced_tea, coffee_table, sofa), number(1, iced_tea)
- world: robocup_arena
  source: gpsr2019
  text: bring the strawberry to the storage rack
  skeleton: bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, strawberry, none, storage_rack), number(1, strawberry)
- world: robocup_arena
  source: gpsr2019
  text: look for the food in the bedroom
  skeleton: look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, food, bedroom, none), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: bring me the knife from the bedside table
  skeleton: bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, knife, bedside_table, jane), number(1, knife)
- world: robocup_arena
  source: gpsr2019
  text: take the banana from the living room to the microwave
  skeleton: take the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, banana, living_room, microwave), number(1, banana)
- world: robocup_arena
  source: gpsr2019
  text: Could you locate three cleaning supplies in the kitchen
  skeleton: Could you locate three {CP#0} in the {R#1}
  frames:
  - action(robot, find, cleaning_supply, kitchen, none), number(3, cleaning_supply)
- world: robocup_arena
  source: gpsr2019
  text: bring me the food
  skeleton: bring me the {C#0}
  frames:
  - action(robot, get, food, none, jane), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: look for the snack in the living room
  skeleton: look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, snack, living_room, none), number(1, snack)
- world: robocup_arena
  source: gpsr2019
  text: look for the toy in the dining room
  skeleton: look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, toy, dining_room, none), number(1, toy)
- world: robocup_arena
  source: gpsr2019
  text: Could you look for the food in the living room
  skeleton: Could you look for the {CP#0} in the {R#1}
  frames:
  - action(robot, find, food, living_room, none), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: Could you take the dice to the kitchen table
  skeleton: Could you take the {O#0} to the {P#1}
  frames:
  - action(robot, put, dice, none, kitchen_table), number(1, dice)
- world: robocup_arena
  source: gpsr2019
  text: locate the cleaning supplies in the office
  skeleton: locate the {CP#0} in the {R#1}
  frames:
  - action(robot, find, cleaning_supply, office, none), number(2, cleaning_supply)
- world: robocup_arena
  source: gpsr2019
  text: Could you grasp the mustard from the tv stand and place it on the sideboard
  skeleton: Could you grasp the {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, mustard, tv_stand, sideboard), number(1, mustard)
- world: robocup_arena
  source: gpsr2019
  text: give me the cleaning supply
  skeleton: give me the {C#0}
  frames:
  - action(robot, get, cleaning_supply, none, jane), number(1, cleaning_supply)
- world: robocup_arena
  source: gpsr2019
  text: bring dish to me
  skeleton: bring {C#0} to me
  frames:
  - action(robot, get, dish, none, jane), number(1, dish)
- world: robocup_arena
  source: gpsr2019
  text: Could you please find the drink in the dining room
  skeleton: Could you please find the {C#0} in the {R#1}
  frames:
  - action(robot, find, drink, dining_room, none), number(1, drink)
- world: robocup_arena
  source: gpsr2019
  text: take the strawberry to the office shelf
  skeleton: take the {O#0} to the {P#1}
  frames:
  - action(robot, put, strawberry, none, office_shelf), number(1, strawberry)
- world: robocup_arena
  source: gpsr2019
  text: find the cleaning supply in the living room
  skeleton: find the {C#0} in the {R#1}
  frames:
  - action(robot, find, cleaning_supply, living_room, none), number(1, cleaning_supply)
- world: robocup_arena
  source: gpsr2019
  text: look for the soccer ball in the kitchen
  skeleton: look for the {O#0} in the {R#1}
  frames:
  - action(robot, find, soccer_ball, kitchen, none), number(1, soccer_ball)
- world: robocup_arena
  source: gpsr2019
  text: deliver the tuna to me
  skeleton: deliver the {O#0} to me
  frames:
  - action(robot, get, tuna, none, jane), number(1, tuna)
- world: robocup_arena
  source: gpsr2019
  text: give food to me
  skeleton: give {C#0} to me
  frames:
  - action(robot, get, food, none, jane), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: Please bring the soccer ball to the filing cabinet
  skeleton: Please bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, soccer_ball, none, filing_cabinet), number(1, soccer_ball)
- world: robocup_arena
  source: gpsr2019
  text: Could you take the milk to the sideboard
  skeleton: Could you take the {O#0} to the {P#1}
  frames:
  - action(robot, put, milk, none, sideboard), number(1, milk)
- world: robocup_arena
  source: gpsr2019
  text: bring the lemon to the sink
  skeleton: bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, lemon, none, sink), number(1, lemon)
- world: robocup_arena
  source: gpsr2019
  text: Could you please give me the orange juice from the sideboard
  skeleton: Could you please give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, orange_juice, sideboard, jane), number(1, orange_juice)
- world: robocup_arena
  source: gpsr2019
  text: Robot please bring the noodles from the office to the side table
  skeleton: Robot please bring the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, noodles, office, side_table), number(1, noodles)
- world: robocup_arena
  source: gpsr2019
  text: give me the peach from the kitchen table
  skeleton: give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, peach, kitchen_table, jane), number(1, peach)
- world: robocup_arena
  source: gpsr2019
  text: Please bring the cola to the side table
  skeleton: Please bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, cola, none, side_table), number(1, cola)
- world: robocup_arena
  source: gpsr2019
  text: locate the fruit in the dining room
  skeleton: locate the {C#0} in the {R#1}
  frames:
  - action(robot, find, fruit, dining_room, none), number(1, fruit)
- world: robocup_arena
  source: gpsr2019
  text: give the sugar to me
  skeleton: give the {O#0} to me
  frames:
  - action(robot, get, sugar, none, jane), number(1, sugar)
- world: robocup_arena
  source: gpsr2019
  text: look for the food in the office
  skeleton: look for the {CP#0} in the {R#1}
  frames:
  - action(robot, find, food, office, none), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: locate the fruits in the kitchen
  skeleton: locate the {CP#0} in the {R#1}
  frames:
  - action(robot, find, fruit, kitchen, none), number(2, fruit)
- world: robocup_arena
  source: gpsr2019
  text: locate the food in the living room
  skeleton: locate the {CP#0} in the {R#1}
  frames:
  - action(robot, find, food, living_room, none), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: pick up the chocolate bar from the office shelf and deliver it to Adel at the side table
  skeleton: pick up the {O#0} from the {P#1} and deliver it to {N#2} at the {L#3}
  frames:
  - action(robot, get, chocolate_bar, office_shelf, adel), number(1, chocolate_bar), person_room(adel, living_room)
- world: robocup_arena
  source: gpsr2019
  text: Could you please give me the fruit
  skeleton: Could you please give me the {C#0}
  frames:
  - action(robot, get, fruit, none, jane), number(1, fruit)
- world: robocup_arena
  source: gpsr2019
  text: Please look for three fruits in the dining room
  skeleton: Please look for three {CP#0} in the {R#1}
  frames:
  - action(robot, find, fruit, dining_room, none), number(3, fruit)
- world: robocup_arena
  source: gpsr2019
  text: give me the plum from the filing cabinet
  skeleton: give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, plum, filing_cabinet, jane), number(1, plum)
- world: robocup_arena
  source: gpsr2019
  text: take the iced tea from the sofa and bring it to Paris at the tv stand
  skeleton: take the {O#0} from the {P#1} and bring it to {N#2} at the {L#3}
  frames:
  - action(robot, get, iced_tea, sofa, paris), number(1, iced_tea), person_room(paris, living_room)
- world: robocup_arena
  source: gpsr2019
  text: Could you give me the food
  skeleton: Could you give me the {C#0}
  frames:
  - action(robot, get, food, none, jane), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: Robot please locate the drinks in the living room
  skeleton: Robot please locate the {CP#0} in the {R#1}
  frames:
  - action(robot, find, drink, living_room, none), number(2, drink)
- world: robocup_arena
  source: gpsr2019
  text: bring me the snack
  skeleton: bring me the {C#0}
  frames:
  - action(robot, get, snack, none, jane), number(1, snack)
- world: robocup_arena
  source: gpsr2019
  text: bring me the sponge from the bed
  skeleton: bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, sponge, bed, jane), number(1, sponge)
- world: robocup_arena
  source: gpsr2019
  text: look for three cleaning supplies in the dining room
  skeleton: look for three {CP#0} in the {R#1}
  frames:
  - action(robot, find, cleaning_supply, dining_room, none), number(3, cleaning_supply)
- world: robocup_arena
  source: gpsr2019
  text: Could you take the tomato soup from the side table and put it on the printer table
  skeleton: Could you take the {O#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, tomato_soup, side_table, printer_table), number(1, tomato_soup)
- world: robocup_arena
  source: gpsr2019
  text: Could you bring the teddy bear from the bedroom to the bedside table
  skeleton: Could you bring the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, teddy_bear, bedroom, bedside_table), number(1, teddy_bear)
- world: robocup_arena
  source: gpsr2019
  text: Could you find three snacks in the office
  skeleton: Could you find three {CP#0} in the {R#1}
  frames:
  - action(robot, find, snack, office, none), number(3, snack)
- world: robocup_arena
  source: gpsr2019
  text: bring me the tropical juice from the microwave
  skeleton: bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, tropical_juice, microwave, jane), number(1, tropical_juice)
- world: robocup_arena
  source: gpsr2019
  text: Could you locate three snacks in the bedroom
  skeleton: Could you locate three {CP#0} in the {R#1}
  frames:
  - action(robot, find, snack, bedroom, none), number(3, snack)
- world: robocup_arena
  source: gpsr2019
  text: bring me the teddy bear from the pantry
  skeleton: bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, teddy_bear, pantry, jane), number(1, teddy_bear)
- world: robocup_arena
  source: gpsr2019
  text: Please look for three toys in the bedroom
  skeleton: Please look for three {CP#0} in the {R#1}
  frames:
  - action(robot, find, toy, bedroom, none), number(3, toy)
- world: robocup_arena
  source: gpsr2019
  text: look for the drink in the bedroom
  skeleton: look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, drink, bedroom, none), number(1, drink)
- world: robocup_arena
  source: gpsr2019
  text: Could you locate the snack in the living room
  skeleton: Could you locate the {C#0} in the {R#1}
  frames:
  - action(robot, find, snack, living_room, none), number(1, snack)
- world: robocup_arena
  source: gpsr2019
  text: Please go to the printer table, locate the plum, and place it on the kitchen table
  skeleton: Please go to the {P#0}, locate the {O#1}, and place it on the {P#2}
  frames:
  - action(robot, go, none, none, printer_table)
  - action(robot, find, plum, printer_table, none), number(1, plum)
  - action(robot, put, plum, printer_table, kitchen_table), number(1, plum)
- world: robocup_arena
  source: gpsr2019
  text: Please grasp the tennis ball from the kitchen counter and place it on the kitchen table
  skeleton: Please grasp the {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, tennis_ball, kitchen_counter, kitchen_table), number(1, tennis_ball)
- world: robocup_arena
  source: gpsr2019
  text: Could you please bring the pringles to the dresser
  skeleton: Could you please bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, pringles, none, dresser), number(1, pringles)
- world: robocup_arena
  source: gpsr2019
  text: navigate to the storage rack, find the brush, and bring it to Angel at the coffee table
  skeleton: navigate to the {P#0}, find the {O#1}, and bring it to {N#2} at the {L#3}
  frames:
  - action(robot, go, none, none, storage_rack)
  - action(robot, find, brush, storage_rack, none), number(1, brush)
  - action(robot, get, brush, storage_rack, angel), number(1, brush), person_room(angel, living_room)
- world: robocup_arena
  source: gpsr2019
  text: Could you please bring fruit to me
  skeleton: Could you please bring {C#0} to me
  frames:
  - action(robot, get, fruit, none, jane), number(1, fruit)
- world: robocup_arena
  source: gpsr2019
  text: Robot please give me the toy
  skeleton: Robot please give me the {C#0}
  frames:
  - action(robot, get, toy, none, jane), number(1, toy)
- world: robocup_arena
  source: gpsr2019
  text: Robot please place the tuna on the refrigerator
  skeleton: Robot please place the {O#0} on the {P#1}
  frames:
  - action(robot, put, tuna, none, refrigerator), number(1, tuna)
- world: robocup_arena
  source: gpsr2019
  text: Could you please go to the pantry, find the cornflakes, and deliver it to me
  skeleton: Could you please go to the {P#0}, find the {O#1}, and deliver it to me
  frames:
  - action(robot, go, none, none, pantry)
  - action(robot, find, cornflakes, pantry, none), number(1, cornflakes)
  - action(robot, get, cornflakes, pantry, jane), number(1, cornflakes)
- world: robocup_arena
  source: gpsr2019
  text: locate the dishes in the kitchen
  skeleton: locate the {CP#0} in the {R#1}
  frames:
  - action(robot, find, dish, kitchen, none), number(2, dish)
- world: robocup_arena
  source: gpsr2019
  text: give me the toy
  skeleton: give me the {C#0}
  frames:
  - action(robot, get, toy, none, jane), number(1, toy)
- world: robocup_arena
  source: gpsr2019
  text: Could you look for the food in the kitchen
  skeleton: Could you look for the {CP#0} in the {R#1}
  frames:
  - action(robot, find, food, kitchen, none), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: get the crackers from the microwave and place it on the printer table
  skeleton: get the {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, crackers, microwave, printer_table), number(1, crackers)
- world: robocup_arena
  source: gpsr2019
  text: Please bring me the cup from the printer table
  skeleton: Please bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, cup, printer_table, jane), number(1, cup)
- world: robocup_arena
  source: gpsr2019
  text: look for the cleaning supplies in the living room
  skeleton: look for the {CP#0} in the {R#1}
  frames:
  - action(robot, find, cleaning_supply, living_room, none), number(2, cleaning_supply)
- world: robocup_arena
  source: gpsr2019
  text: Could you take the spoon to the side table
  skeleton: Could you take the {O#0} to the {P#1}
  frames:
  - action(robot, put, spoon, none, side_table), number(1, spoon)
- world: robocup_arena
  source: gpsr2019
  text: deliver dish to me
  skeleton: deliver {C#0} to me
  frames:
  - action(robot, get, dish, none, jane), number(1, dish)
- world: robocup_arena
  source: gpsr2019
  text: Could you please pick up the cup and place it on the microwave
  skeleton: Could you please pick up the {O#0} and place it on the {P#1}
  frames:
  - action(robot, put, cup, none, microwave), number(1, cup)
- world: robocup_arena
  source: gpsr2019
  text: Please locate the food in the living room
  skeleton: Please locate the {CP#0} in the {R#1}
  frames:
  - action(robot, find, food, living_room, none), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: Could you bring the water to the desk
  skeleton: Could you bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, water, none, desk), number(1, water)
- world: robocup_arena
  source: gpsr2019
  text: Could you please bring the milk to the dining table
  skeleton: Could you please bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, milk, none, dining_table), number(1, milk)
- world: robocup_arena
  source: gpsr2019
  text: go to the dining table, locate the red wine, and bring it to me
  skeleton: go to the {P#0}, locate the {O#1}, and bring it to me
  frames:
  - action(robot, go, none, none, dining_table)
  - action(robot, find, red_wine, dining_table, none), number(1, red_wine)
  - action(robot, get, red_wine, dining_table, jane), number(1, red_wine)
- world: robocup_arena
  source: gpsr2019
  text: give me the cup from the sink
  skeleton: give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, cup, sink, jane), number(1, cup)
- world: robocup_arena
  source: gpsr2019
  text: give me the snack
  skeleton: give me the {C#0}
  frames:
  - action(robot, get, snack, none, jane), number(1, snack)
- world: robocup_arena
  source: gpsr2019
  text: look for the fruits in the dining room
  skeleton: look for the {CP#0} in the {R#1}
  frames:
  - action(robot, find, fruit, dining_room, none), number(2, fruit)
- world: robocup_arena
  source: gpsr2019
  text: give me the teddy bear from the dresser
  skeleton: give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, teddy_bear, dresser, jane), number(1, teddy_bear)
- world: robocup_arena
  source: gpsr2019
  text: Could you please locate three food in the dining room
  skeleton: Could you please locate three {CP#0} in the {R#1}
  frames:
  - action(robot, find, food, dining_room, none), number(3, food)
- world: robocup_arena
  source: gpsr2019
  text: Could you bring dish to me
  skeleton: Could you bring {C#0} to me
  frames:
  - action(robot, get, dish, none, jane), number(1, dish)
- world: robocup_arena
  source: gpsr2019
  text: take the sugar from the kitchen to the bar
  skeleton: take the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, sugar, kitchen, bar), number(1, sugar)
- world: robocup_arena
  source: gpsr2019
  text: navigate to the dresser, locate the knife, and bring it to Jules at the sink
  skeleton: navigate to the {P#0}, locate the {O#1}, and bring it to {N#2} at the {L#3}
  frames:
  - action(robot, go, none, none, dresser)
  - action(robot, find, knife, dresser, none), number(1, knife)
  - action(robot, get, knife, dresser, jules), number(1, knife), person_room(jules, kitchen)
- world: robocup_arena
  source: gpsr2019
  text: Could you look for the snacks in the office
  skeleton: Could you look for the {CP#0} in the {R#1}
  frames:
  - action(robot, find, snack, office, none), number(2, snack)
- world: robocup_arena
  source: gpsr2019
  text: Please look for the cleaning supply in the dining room
  skeleton: Please look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, cleaning_supply, dining_room, none), number(1, cleaning_supply)
- world: robocup_arena
  source: gpsr2019
  text: Robot please locate the toy in the office
  skeleton: Robot please locate the {C#0} in the {R#1}
  frames:
  - action(robot, find, toy, office, none), number(1, toy)
- world: robocup_arena
  source: gpsr2019
  text: find the dish in the office
  skeleton: find the {C#0} in the {R#1}
  frames:
  - action(robot, find, dish, office, none), number(1, dish)
- world: robocup_arena
  source: gpsr2019
  text: find three food in the kitchen
  skeleton: find three {CP#0} in the {R#1}
  frames:
  - action(robot, find, food, kitchen, none), number(3, food)
- world: robocup_arena
  source: gpsr2019
  text: pick up the spoon from the pantry and put it on the sofa
  skeleton: pick up the {O#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, spoon, pantry, sofa), number(1, spoon)
- world: robocup_arena
  source: gpsr2019
  text: Robot please bring me the food
  skeleton: Robot please bring me the {C#0}
  frames:
  - action(robot, get, food, none, jane), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: Please bring drink to me
  skeleton: Please bring {C#0} to me
  frames:
  - action(robot, get, drink, none, jane), number(1, drink)
- world: robocup_arena
  source: gpsr2019
  text: Please get the cornflakes from the kitchen table and put it on the printer table
  skeleton: Please get the {O#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, cornflakes, kitchen_table, printer_table), number(1, cornflakes)
- world: robocup_arena
  source: gpsr2019
  text: Could you please give me the crackers from the tv stand
  skeleton: Could you please give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, crackers, tv_stand, jane), number(1, crackers)
- world: robocup_arena
  source: gpsr2019
  text: find the food in the bedroom
  skeleton: find the {C#0} in the {R#1}
  frames:
  - action(robot, find, food, bedroom, none), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: get the plum from the bar and place it on the microwave
  skeleton: get the {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, plum, bar, microwave), number(1, plum)
- world: robocup_arena
  source: gpsr2019
  text: locate three food in the dining room
  skeleton: locate three {CP#0} in the {R#1}
  frames:
  - action(robot, find, food, dining_room, none), number(3, food)
- world: robocup_arena
  source: gpsr2019
  text: Could you give me the plate from the refrigerator
  skeleton: Could you give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, plate, refrigerator, jane), number(1, plate)
- world: robocup_arena
  source: gpsr2019
  text: give me the dish
  skeleton: give me the {C#0}
  frames:
  - action(robot, get, dish, none, jane), number(1, dish)
- world: robocup_arena
  source: gpsr2019
  text: look for the dice in the office
  skeleton: look for the {O#0} in the {R#1}
  frames:
  - action(robot, find, dice, office, none), number(1, dice)
- world: robocup_arena
  source: gpsr2019
  text: deliver the cleanser to me
  skeleton: deliver the {O#0} to me
  frames:
  - action(robot, get, cleanser, none, jane), number(1, cleanser)
- world: robocup_arena
  source: gpsr2019
  text: Could you take the crackers from the sideboard and put it on the bedside table
  skeleton: Could you take the {O#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, crackers, sideboard, bedside_table), number(1, crackers)
- world: robocup_arena
  source: gpsr2019
  text: give me the tropical juice from the dining table
  skeleton: give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, tropical_juice, dining_table, jane), number(1, tropical_juice)
- world: robocup_arena
  source: gpsr2019
  text: give me the rubiks cube from the kitchen counter
  skeleton: give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, rubiks_cube, kitchen_counter, jane), number(1, rubiks_cube)
- world: robocup_arena
  source: gpsr2019
  text: bring the spam to the bookshelf
  skeleton: bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, spam, none, bookshelf), number(1, spam)
- world: robocup_arena
  source: gpsr2019
  text: grasp the strawberry from the side table and place it on the office shelf
  skeleton: grasp the {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, strawberry, side_table, office_shelf), number(1, strawberry)
- world: robocup_arena
  source: gpsr2019
  text: locate the cleaning supplies in the living room
  skeleton: locate the {CP#0} in the {R#1}
  frames:
  - action(robot, find, cleaning_supply, living_room, none), number(2, cleaning_supply)
- world: robocup_arena
  source: gpsr2019
  text: give me the plate
  skeleton: give me the {O#0}
  frames:
  - action(robot, get, plate, none, jane), number(1, plate)
- world: robocup_arena
  source: gpsr2019
  text: Could you please find the apple in the dining room
  skeleton: Could you please find the {O#0} in the {R#1}
  frames:
  - action(robot, find, apple, dining_room, none), number(1, apple)
- world: robocup_arena
  source: gpsr2019
  text: bring the plum from the living room to the bed
  skeleton: bring the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, plum, living_room, bed), number(1, plum)
- world: robocup_arena
  source: gpsr2019
  text: bring the pringles to the kitchen table
  skeleton: bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, pringles, none, kitchen_table), number(1, pringles)
- world: robocup_arena
  source: gpsr2019
  text: Could you take the knife from the office to the storage rack
  skeleton: Could you take the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, knife, office, storage_rack), number(1, knife)
- world: robocup_arena
  source: gpsr2019
  text: Robot please take the red wine to the coffee table
  skeleton: Robot please take the {O#0} to the {P#1}
  frames:
  - action(robot, put, red_wine, none, coffee_table), number(1, red_wine)
- world: robocup_arena
  source: gpsr2019
  text: place the mustard on the dresser
  skeleton: place the {O#0} on the {P#1}
  frames:
  - action(robot, put, mustard, none, dresser), number(1, mustard)
- world: robocup_arena
  source: gpsr2019
  text: bring the orange juice from the office to the bookshelf
  skeleton: bring the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, orange_juice, office, bookshelf), number(1, orange_juice)
- world: robocup_arena
  source: gpsr2019
  text: bring the cornflakes to the desk
  skeleton: bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, cornflakes, none, desk), number(1, cornflakes)
- world: robocup_arena
  source: gpsr2019
  text: find the cleaning supply in the kitchen
  skeleton: find the {C#0} in the {R#1}
  frames:
  - action(robot, find, cleaning_supply, kitchen, none), number(1, cleaning_supply)
- world: robocup_arena
  source: gpsr2019
  text: Could you bring food to me
  skeleton: Could you bring {C#0} to me
  frames:
  - action(robot, get, food, none, jane), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: Robot please deliver fruit to me
  skeleton: Robot please deliver {C#0} to me
  frames:
  - action(robot, get, fruit, none, jane), number(1, fruit)
- world: robocup_arena
  source: gpsr2019
  text: Please find three cleaning supplies in the dining room
  skeleton: Please find three {CP#0} in the {R#1}
  frames:
  - action(robot, find, cleaning_supply, dining_room, none), number(3, cleaning_supply)
- world: robocup_arena
  source: gpsr2019
  text: give me the cookies from the dining table
  skeleton: give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, cookies, dining_table, jane), number(1, cookies)
- world: robocup_arena
  source: gpsr2019
  text: Robot please pick up the cornflakes and place it on the storage rack
  skeleton: Robot please pick up the {O#0} and place it on the {P#1}
  frames:
  - action(robot, put, cornflakes, none, storage_rack), number(1, cornflakes)
- world: robocup_arena
  source: gpsr2019
  text: Could you navigate to the tv stand, locate the bowl, and deliver it to Adel at the pantry
  skeleton: Could you navigate to the {P#0}, locate the {O#1}, and deliver it to {N#2} at the {L#3}
  frames:
  - action(robot, go, none, none, tv_stand)
  - action(robot, find, bowl, tv_stand, none), number(1, bowl)
  - action(robot, get, bowl, tv_stand, adel), number(1, bowl), person_room(adel, kitchen)
- world: robocup_arena
  source: gpsr2019
  text: Robot please take the tropical juice from the office to the printer table
  skeleton: Robot please take the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, tropical_juice, office, printer_table), number(1, tropical_juice)
- world: robocup_arena
  source: gpsr2019
  text: give me the sponge from the pantry
  skeleton: give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, sponge, pantry, jane), number(1, sponge)
- world: robocup_arena
  source: gpsr2019
  text: Could you please look for the cleaning supplies in the dining room
  skeleton: Could you please look for the {CP#0} in the {R#1}
  frames:
  - action(robot, find, cleaning_supply, dining_room, none), number(2, cleaning_supply)
- world: robocup_arena
  source: gpsr2019
  text: look for the snack in the kitchen
  skeleton: look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, snack, kitchen, none), number(1, snack)
- world: robocup_arena
  source: gpsr2019
  text: bring me the soccer ball
  skeleton: bring me the {O#0}
  frames:
  - action(robot, get, soccer_ball, none, jane), number(1, soccer_ball)
- world: robocup_arena
  source: gpsr2019
  text: bring me the cup from the side table
  skeleton: bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, cup, side_table, jane), number(1, cup)
- world: robocup_arena
  source: gpsr2019
  text: Could you bring me the cleanser from the dresser
  skeleton: Could you bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, cleanser, dresser, jane), number(1, cleanser)
- world: robocup_arena
  source: gpsr2019
  text: Please find the toy in the kitchen
  skeleton: Please find the {C#0} in the {R#1}
  frames:
  - action(robot, find, toy, kitchen, none), number(1, toy)
- world: robocup_arena
  source: gpsr2019
  text: get the fork from the kitchen counter and put it on the printer table
  skeleton: get the {O#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, fork, kitchen_counter, printer_table), number(1, fork)
- world: robocup_arena
  source: gpsr2019
  text: Could you look for the dish in the living room
  skeleton: Could you look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, dish, living_room, none), number(1, dish)
- world: robocup_arena
  source: gpsr2019
  text: put the pear on the storage rack
  skeleton: put the {O#0} on the {P#1}
  frames:
  - action(robot, put, pear, none, storage_rack), number(1, pear)
- world: robocup_arena
  source: gpsr2019
  text: find three cleaning supplies in the office
  skeleton: find three {CP#0} in the {R#1}
  frames:
  - action(robot, find, cleaning_supply, office, none), number(3, cleaning_supply)
- world: robocup_arena
  source: gpsr2019
  text: Could you please take the cornflakes from the bar and place it on the dishwasher
  skeleton: Could you please take the {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, cornflakes, bar, dishwasher), number(1, cornflakes)
- world: robocup_arena
  source: gpsr2019
  text: Could you please bring drink to me
  skeleton: Could you please bring {C#0} to me
  frames:
  - action(robot, get, drink, none, jane), number(1, drink)
- world: robocup_arena
  source: gpsr2019
  text: Could you please deliver food to me
  skeleton: Could you please deliver {C#0} to me
  frames:
  - action(robot, get, food, none, jane), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: put the lemon on the bar
  skeleton: put the {O#0} on the {P#1}
  frames:
  - action(robot, put, lemon, none, bar), number(1, lemon)
- world: robocup_arena
  source: gpsr2019
  text: bring the peach from the dining room to the bookshelf
  skeleton: bring the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, peach, dining_room, bookshelf), number(1, peach)
- world: robocup_arena
  source: gpsr2019
  text: bring me the noodles from the filing cabinet
  skeleton: bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, noodles, filing_cabinet, jane), number(1, noodles)
- world: robocup_arena
  source: gpsr2019
  text: bring the knife from the bedroom to the pantry
  skeleton: bring the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, knife, bedroom, pantry), number(1, knife)
- world: robocup_arena
  source: gpsr2019
  text: find the cornflakes in the bedroom
  skeleton: find the {O#0} in the {R#1}
  frames:
  - action(robot, find, cornflakes, bedroom, none), number(1, cornflakes)
- world: robocup_arena
  source: gpsr2019
  text: Could you get the chocolate bar from the bed and put it on the coffee table
  skeleton: Could you get the {O#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, chocolate_bar, bed, coffee_table), number(1, chocolate_bar)
- world: robocup_arena
  source: gpsr2019
  text: locate three cleaning supplies in the dining room
  skeleton: locate three {CP#0} in the {R#1}
  frames:
  - action(robot, find, cleaning_supply, dining_room, none), number(3, cleaning_supply)
- world: robocup_arena
  source: gpsr2019
  text: bring food to me
  skeleton: bring {C#0} to me
  frames:
  - action(robot, get, food, none, jane), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: get the cookies and put it on the sink
  skeleton: get the {O#0} and put it on the {P#1}
  frames:
  - action(robot, put, cookies, none, sink), number(1, cookies)
- world: robocup_arena
  source: gpsr2019
  text: Robot please bring the pear to the microwave
  skeleton: Robot please bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, pear, none, microwave), number(1, pear)
- world: robocup_arena
  source: gpsr2019
  text: Robot please locate three toys in the bedroom
  skeleton: Robot please locate three {CP#0} in the {R#1}
  frames:
  - action(robot, find, toy, bedroom, none), number(3, toy)
- world: robocup_arena
  source: gpsr2019
  text: Could you please go to the office shelf, find the bowl, and place it on the refrigerator
  skeleton: Could you please go to the {P#0}, find the {O#1}, and place it on the {P#2}
  frames:
  - action(robot, go, none, none, office_shelf)
  - action(robot, find, bowl, office_shelf, none), number(1, bowl)
  - action(robot, put, bowl, office_shelf, refrigerator), number(1, bowl)
- world: robocup_arena
  source: gpsr2019
  text: pick up the mug from the sink and place it on the kitchen counter
  skeleton: pick up the {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, mug, sink, kitchen_counter), number(1, mug)
- world: robocup_arena
  source: gpsr2019
  text: locate the cornflakes in the living room
  skeleton: locate the {O#0} in the {R#1}
  frames:
  - action(robot, find, cornflakes, living_room, none), number(1, cornflakes)
- world: robocup_arena
  source: gpsr2019
  text: pick up the mustard and place it on the dresser
  skeleton: pick up the {O#0} and place it on the {P#1}
  frames:
  - action(robot, put, mustard, none, dresser), number(1, mustard)
- world: robocup_arena
  source: gpsr2019
  text: locate the soccer ball in the kitchen
  skeleton: locate the {O#0} in the {R#1}
  frames:
  - action(robot, find, soccer_ball, kitchen, none), number(1, soccer_ball)
- world: robocup_arena
  source: gpsr2019
  text: Robot please bring food to me
  skeleton: Robot please bring {C#0} to me
  frames:
  - action(robot, get, food, none, jane), number(1, food)
- world: robocup_arena
  source: gpsr2019
  text: Could you give me the fruit
  skeleton: Could you give me the {C#0}
  frames:
  - action(robot, get, fruit, none, jane), number(1, fruit)
- world: robocup_arena
  source: gpsr2019
  text: Robot please bring me the toy
  skeleton: Robot please bring me the {C#0}
  frames:
  - action(robot, get, toy, none, jane), number(1, toy)
- world: robocup_arena
  source: gpsr2019
  text: Please take the milk to the bedside table
  skeleton: Please take the {O#0} to the {P#1}
  frames:
  - action(robot, put, milk, none, bedside_table), number(1, milk)
- world: robocup_arena
  source: gpsr2019
  text: look for the drinks in the living room
  skeleton: look for the {CP#0} in the {R#1}
  frames:
  - action(robot, find, drink, living_room, none), number(2, drink)
- world: robocup_arena
  source: gpsr2019
  text: get the fork from the kitchen table and deliver it to me
  skeleton: get the {O#0} from the {P#1} and deliver it to me
  frames:
  - action(robot, get, fork, kitchen_table, jane), number(1, fork)
- world: robocup_arena
  source: gpsr2019
  text: Could you bring me the drink
  skeleton: Could you bring me the {C#0}
  frames:
  - action(robot, get, drink, none, jane), number(1, drink)
- world: robocup_arena
  source: gpsr2019
  text: find three dishes in the living room
  skeleton: find three {CP#0} in the {R#1}
  frames:
  - action(robot, find, dish, living_room, none), number(3, dish)
- world: kejia_home
  source: gpsr2019
  text: look for the fruits in the kitchen
  skeleton: look for the {CP#0} in the {R#1}
  frames:
  - action(robot, find, fruit, kitchen, none), number(2, fruit)
- world: kejia_home
  source: gpsr2019
  text: deliver drink to me
  skeleton: deliver {C#0} to me
  frames:
  - action(robot, get, drink, none, jamie), number(1, drink)
- world: kejia_home
  source: gpsr2019
  text: Could you please take the beer to the shoe cabinet
  skeleton: Could you please take the {O#0} to the {P#1}
  frames:
  - action(robot, put, beer, none, shoe_cabinet), number(1, beer)
- world: kejia_home
  source: gpsr2019
  text: Could you look for the chips in the corridor1
  skeleton: Could you look for the {O#0} in the {R#1}
  frames:
  - action(robot, find, chips, corridor1, none), number(1, chips)
- world: kejia_home
  source: gpsr2019
  text: bring the bowl from the study to the tv cabinet
  skeleton: bring the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, bowl, study, tv_cabinet), number(1, bowl)
- world: kejia_home
  source: gpsr2019
  text: find the drinks in the living room
  skeleton: find the {CP#0} in the {R#1}
  frames:
  - action(robot, find, drink, living_room, none), number(2, drink)
- world: kejia_home
  source: gpsr2019
  text: bring the bottle to the dining table
  skeleton: bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, bottle, none, dining_table), number(1, bottle)
- world: kejia_home
  source: gpsr2019
  text: give me the drink
  skeleton: give me the {C#0}
  frames:
  - action(robot, get, drink, none, jamie), number(1, drink)
- world: kejia_home
  source: gpsr2019
  text: Could you locate three drinks in the dining room
  skeleton: Could you locate three {CP#0} in the {R#1}
  frames:
  - action(robot, find, drink, dining_room, none), number(3, drink)
- world: kejia_home
  source: gpsr2019
  text: pick up the orange from the cupboard and deliver it to Alex at the shoe cabinet
  skeleton: pick up the {O#0} from the {P#1} and deliver it to {N#2} at the {L#3}
  frames:
  - action(robot, get, orange, cupboard, alex), number(1, orange), person_room(alex, corridor1)
- world: kejia_home
  source: gpsr2019
  text: bring me the bread from the kitchen table
  skeleton: bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, bread, kitchen_table, jamie), number(1, bread)
- world: kejia_home
  source: gpsr2019
  text: take the cup to the shoe cabinet
  skeleton: take the {O#0} to the {P#1}
  frames:
  - action(robot, put, cup, none, shoe_cabinet), number(1, cup)
- world: kejia_home
  source: gpsr2019
  text: look for the drink in the study
  skeleton: look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, drink, study, none), number(1, drink)
- world: kejia_home
  source: gpsr2019
  text: find the drinks in the dining room
  skeleton: find the {CP#0} in the {R#1}
  frames:
  - action(robot, find, drink, dining_room, none), number(2, drink)
- world: kejia_home
  source: gpsr2019
  text: Robot please go to the tea table, look for the beer, and deliver it to me
  skeleton: Robot please go to the {P#0}, look for the {O#1}, and deliver it to me
  frames:
  - action(robot, go, none, none, tea_table)
  - action(robot, find, beer, tea_table, none), number(1, beer)
  - action(robot, get, beer, tea_table, jamie), number(1, beer)
- world: kejia_home
  source: gpsr2019
  text: Robot please look for the drink in the kitchen
  skeleton: Robot please look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, drink, kitchen, none), number(1, drink)
- world: kejia_home
  source: gpsr2019
  text: bring me the fruit
  skeleton: bring me the {C#0}
  frames:
  - action(robot, get, fruit, none, jamie), number(1, fruit)
- world: kejia_home
  source: gpsr2019
  text: take the coke from the dining room to the tea table
  skeleton: take the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, coke, dining_room, tea_table), number(1, coke)
- world: kejia_home
  source: gpsr2019
  text: place the beer on the nightstand
  skeleton: place the {O#0} on the {P#1}
  frames:
  - action(robot, put, beer, none, nightstand), number(1, beer)
- world: kejia_home
  source: gpsr2019
  text: look for the bread in the bedroom
  skeleton: look for the {O#0} in the {R#1}
  frames:
  - action(robot, find, bread, bedroom, none), number(1, bread)
- world: kejia_home
  source: gpsr2019
  text: Could you please take the chips to the bed
  skeleton: Could you please take the {O#0} to the {P#1}
  frames:
  - action(robot, put, chips, none, bed), number(1, chips)
- world: kejia_home
  source: gpsr2019
  text: bring the beer to the refrigerator
  skeleton: bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, beer, none, refrigerator), number(1, beer)
- world: kejia_home
  source: gpsr2019
  text: Please go to the bed, locate the beer, and bring it to Alex at the wardrobe
  skeleton: Please go to the {P#0}, locate the {O#1}, and bring it to {N#2} at the {L#3}
  frames:
  - action(robot, go, none, none, bed)
  - action(robot, find, beer, bed, none), number(1, beer)
  - action(robot, get, beer, bed, alex), number(1, beer), person_room(alex, bedroom)
- world: kejia_home
  source: gpsr2019
  text: locate the drink in the dining room
  skeleton: locate the {C#0} in the {R#1}
  frames:
  - action(robot, find, drink, dining_room, none), number(1, drink)
- world: kejia_home
  source: gpsr2019
  text: put the cup on the dining table
  skeleton: put the {O#0} on the {P#1}
  frames:
  - action(robot, put, cup, none, dining_table), number(1, cup)
- world: kejia_home
  source: gpsr2019
  text: Could you find the bowl in the study
  skeleton: Could you find the {O#0} in the {R#1}
  frames:
  - action(robot, find, bowl, study, none), number(1, bowl)
- world: kejia_home
  source: gpsr2019
  text: Robot please bring me the coke from the bookshelf
  skeleton: Robot please bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, coke, bookshelf, jamie), number(1, coke)
- world: kejia_home
  source: gpsr2019
  text: Robot please take the coke from the shoe cabinet and bring it to Jamie at the sink
  skeleton: Robot please take the {O#0} from the {P#1} and bring it to {N#2} at the {L#3}
  frames:
  - action(robot, get, coke, shoe_cabinet, jamie), number(1, coke), person_room(jamie, bathroom)
- world: kejia_home
  source: gpsr2019
  text: bring me the bread from the bed
  skeleton: bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, bread, bed, jamie), number(1, bread)
- world: kejia_home
  source: gpsr2019
  text: Robot please take the water from the bathroom to the tea table
  skeleton: Robot please take the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, water, bathroom, tea_table), number(1, water)
- world: kejia_home
  source: gpsr2019
  text: Please locate three fruits in the dining room
  skeleton: Please locate three {CP#0} in the {R#1}
  frames:
  - action(robot, find, fruit, dining_room, none), number(3, fruit)
- world: kejia_home
  source: gpsr2019
  text: take the bowl from the corridor1 to the kitchen table
  skeleton: take the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, bowl, corridor1, kitchen_table), number(1, bowl)
- world: kejia_home
  source: gpsr2019
  text: give me the water from the refrigerator
  skeleton: give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, water, refrigerator, jamie), number(1, water)
- world: kejia_home
  source: gpsr2019
  text: Could you take the cup to the refrigerator
  skeleton: Could you take the {O#0} to the {P#1}
  frames:
  - action(robot, put, cup, none, refrigerator), number(1, cup)
- world: kejia_home
  source: gpsr2019
  text: find the bottle in the kitchen
  skeleton: find the {O#0} in the {R#1}
  frames:
  - action(robot, find, bottle, kitchen, none), number(1, bottle)
- world: kejia_home
  source: gpsr2019
  text: Robot please give me the bowl from the bookshelf
  skeleton: Robot please give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, bowl, bookshelf, jamie), number(1, bowl)
- world: kejia_home
  source: gpsr2019
  text: bring the apple to the sink
  skeleton: bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, apple, none, sink), number(1, apple)
- world: kejia_home
  source: gpsr2019
  text: locate the containers in the dining room
  skeleton: locate the {CP#0} in the {R#1}
  frames:
  - action(robot, find, container, dining_room, none), number(2, container)
- world: kejia_home
  source: gpsr2019
  text: look for the fruit in the bedroom
  skeleton: look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, fruit, bedroom, none), number(1, fruit)
- world: kejia_home
  source: gpsr2019
  text: Could you please take the coke from the corridor1 to the refrigerator
  skeleton: Could you please take the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, coke, corridor1, refrigerator), number(1, coke)
- world: kejia_home
  source: gpsr2019
  text: Could you take the bowl from the tea table and place it on the dining table
  skeleton: Could you take the {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, bowl, tea_table, dining_table), number(1, bowl)
- world: kejia_home
  source: gpsr2019
  text: bring me the container
  skeleton: bring me the {C#0}
  frames:
  - action(robot, get, container, none, jamie), number(1, container)
- world: kejia_home
  source: gpsr2019
  text: Robot please bring the orange to the bookshelf
  skeleton: Robot please bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, orange, none, bookshelf), number(1, orange)
- world: kejia_home
  source: gpsr2019
  text: find the drink in the bedroom
  skeleton: find the {C#0} in the {R#1}
  frames:
  - action(robot, find, drink, bedroom, none), number(1, drink)
- world: kejia_home
  source: gpsr2019
  text: take the bowl from the cupboard and place it on the desk
  skeleton: take the {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, bowl, cupboard, desk), number(1, bowl)
- world: kejia_home
  source: gpsr2019
  text: locate the fruits in the living room
  skeleton: locate the {CP#0} in the {R#1}
  frames:
  - action(robot, find, fruit, living_room, none), number(2, fruit)
- world: kejia_home
  source: gpsr2019
  text: Robot please give me the fruit
  skeleton: Robot please give me the {C#0}
  frames:
  - action(robot, get, fruit, none, jamie), number(1, fruit)
- world: kejia_home
  source: gpsr2019
  text: look for the containers in the bedroom
  skeleton: look for the {CP#0} in the {R#1}
  frames:
  - action(robot, find, container, bedroom, none), number(2, container)
- world: kejia_home
  source: gpsr2019
  text: Could you please go to the dining table, locate the orange, and deliver it to Alex at the oven
  skeleton: Could you please go to the {P#0}, locate the {O#1}, and deliver it to {N#2} at the {L#3}
  frames:
  - action(robot, go, none, none, dining_table)
  - action(robot, find, orange, dining_table, none), number(1, orange)
  - action(robot, get, orange, dining_table, alex), number(1, orange), person_room(alex, kitchen)
- world: kejia_home
  source: gpsr2019
  text: Please locate three drinks in the living room
  skeleton: Please locate three {CP#0} in the {R#1}
  frames:
  - action(robot, find, drink, living_room, none), number(3, drink)
- world: kejia_home
  source: gpsr2019
  text: take the apple to the sink
  skeleton: take the {O#0} to the {P#1}
  frames:
  - action(robot, put, apple, none, sink), number(1, apple)
- world: kejia_home
  source: gpsr2019
  text: Please bring me the food
  skeleton: Please bring me the {C#0}
  frames:
  - action(robot, get, food, none, jamie), number(1, food)
- world: kejia_home
  source: gpsr2019
  text: give me the bowl from the dining table
  skeleton: give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, bowl, dining_table, jamie), number(1, bowl)
- world: kejia_home
  source: gpsr2019
  text: Could you find the container in the corridor1
  skeleton: Could you find the {C#0} in the {R#1}
  frames:
  - action(robot, find, container, corridor1, none), number(1, container)
- world: kejia_home
  source: gpsr2019
  text: locate the coke in the bathroom
  skeleton: locate the {O#0} in the {R#1}
  frames:
  - action(robot, find, coke, bathroom, none), number(1, coke)
- world: kejia_home
  source: gpsr2019
  text: Could you bring the bottle to the desk
  skeleton: Could you bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, bottle, none, desk), number(1, bottle)
- world: kejia_home
  source: gpsr2019
  text: Could you please locate three food in the dining room
  skeleton: Could you please locate three {CP#0} in the {R#1}
  frames:
  - action(robot, find, food, dining_room, none), number(3, food)
- world: kejia_home
  source: gpsr2019
  text: Please bring the orange to the kitchen table
  skeleton: Please bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, orange, none, kitchen_table), number(1, orange)
- world: kejia_home
  source: gpsr2019
  text: give me the bowl from the shoe cabinet
  skeleton: give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, bowl, shoe_cabinet, jamie), number(1, bowl)
- world: kejia_home
  source: gpsr2019
  text: Please give me the coke from the refrigerator
  skeleton: Please give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, coke, refrigerator, jamie), number(1, coke)
- world: kejia_home
  source: gpsr2019
  text: Please put the apple on the refrigerator
  skeleton: Please put the {O#0} on the {P#1}
  frames:
  - action(robot, put, apple, none, refrigerator), number(1, apple)
- world: kejia_home
  source: gpsr2019
  text: locate the drinks in the study
  skeleton: locate the {CP#0} in the {R#1}
  frames:
  - action(robot, find, drink, study, none), number(2, drink)
- world: kejia_home
  source: gpsr2019
  text: take the cup to the tea table
  skeleton: take the {O#0} to the {P#1}
  frames:
  - action(robot, put, cup, none, tea_table), number(1, cup)
- world: kejia_home
  source: gpsr2019
  text: Please bring the orange to the nightstand
  skeleton: Please bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, orange, none, nightstand), number(1, orange)
- world: kejia_home
  source: gpsr2019
  text: give me the container
  skeleton: give me the {C#0}
  frames:
  - action(robot, get, container, none, jamie), number(1, container)
- world: kejia_home
  source: gpsr2019
  text: take the bowl from the tea table and deliver it to Alex at the bed
  skeleton: take the {O#0} from the {P#1} and deliver it to {N#2} at the {L#3}
  frames:
  - action(robot, get, bowl, tea_table, alex), number(1, bowl), person_room(alex, bedroom)
- world: kejia_home
  source: gpsr2019
  text: Robot please pick up the bowl from the bed and place it on the nightstand
  skeleton: Robot please pick up the {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, bowl, bed, nightstand), number(1, bowl)
- world: kejia_home
  source: gpsr2019
  text: go to the tea table, find the banana, and deliver it to me
  skeleton: go to the {P#0}, find the {O#1}, and deliver it to me
  frames:
  - action(robot, go, none, none, tea_table)
  - action(robot, find, banana, tea_table, none), number(1, banana)
  - action(robot, get, banana, tea_table, jamie), number(1, banana)
- world: kejia_home
  source: gpsr2019
  text: put the coke on the shoe cabinet
  skeleton: put the {O#0} on the {P#1}
  frames:
  - action(robot, put, coke, none, shoe_cabinet), number(1, coke)
- world: kejia_home
  source: gpsr2019
  text: Please find the drink in the kitchen
  skeleton: Please find the {C#0} in the {R#1}
  frames:
  - action(robot, find, drink, kitchen, none), number(1, drink)
- world: kejia_home
  source: gpsr2019
  text: Robot please navigate to the cupboard, find the bowl, and place it on the nightstand
  skeleton: Robot please navigate to the {P#0}, find the {O#1}, and place it on the {P#2}
  frames:
  - action(robot, go, none, none, cupboard)
  - action(robot, find, bowl, cupboard, none), number(1, bowl)
  - action(robot, put, bowl, cupboard, nightstand), number(1, bowl)
- world: kejia_home
  source: gpsr2019
  text: Could you bring me the water from the tv cabinet
  skeleton: Could you bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, water, tv_cabinet, jamie), number(1, water)
- world: kejia_home
  source: gpsr2019
  text: find the food in the living room
  skeleton: find the {C#0} in the {R#1}
  frames:
  - action(robot, find, food, living_room, none), number(1, food)
- world: kejia_home
  source: gpsr2019
  text: bring the cup to the desk
  skeleton: bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, cup, none, desk), number(1, cup)
- world: kejia_home
  source: gpsr2019
  text: Please take the juice to the dining table
  skeleton: Please take the {O#0} to the {P#1}
  frames:
  - action(robot, put, juice, none, dining_table), number(1, juice)
- world: kejia_home
  source: gpsr2019
  text: Could you please locate the drink in the living room
  skeleton: Could you please locate the {C#0} in the {R#1}
  frames:
  - action(robot, find, drink, living_room, none), number(1, drink)
- world: kejia_home
  source: gpsr2019
  text: look for the drink in the bathroom
  skeleton: look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, drink, bathroom, none), number(1, drink)
- world: kejia_home
  source: gpsr2019
  text: take the coke from the bedroom to the cupboard
  skeleton: take the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, coke, bedroom, cupboard), number(1, coke)
- world: kejia_home
  source: gpsr2019
  text: Could you please get the cup from the desk and deliver it to Alex at the kitchen table
  skeleton: Could you please get the {O#0} from the {P#1} and deliver it to {N#2} at the {L#3}
  frames:
  - action(robot, get, cup, desk, alex), number(1, cup), person_room(alex, kitchen)
- world: kejia_home
  source: gpsr2019
  text: bring me the food
  skeleton: bring me the {C#0}
  frames:
  - action(robot, get, food, none, jamie), number(1, food)
- world: kejia_home
  source: gpsr2019
  text: Please look for three food in the kitchen
  skeleton: Please look for three {CP#0} in the {R#1}
  frames:
  - action(robot, find, food, kitchen, none), number(3, food)
- world: kejia_home
  source: gpsr2019
  text: bring the banana from the study to the sink
  skeleton: bring the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, banana, study, sink), number(1, banana)
- world: kejia_home
  source: gpsr2019
  text: bring me the drink
  skeleton: bring me the {C#0}
  frames:
  - action(robot, get, drink, none, jamie), number(1, drink)
- world: kejia_home
  source: gpsr2019
  text: Robot please pick up the coke from the sink and place it on the nightstand
  skeleton: Robot please pick up the {O#0} from the {P#1} and place it on the {P#2}
  frames:
  - action(robot, put, coke, sink, nightstand), number(1, coke)
- world: kejia_home
  source: gpsr2019
  text: Could you bring me the food
  skeleton: Could you bring me the {C#0}
  frames:
  - action(robot, get, food, none, jamie), number(1, food)
- world: kejia_home
  source: gpsr2019
  text: Please find three containers in the kitchen
  skeleton: Please find three {CP#0} in the {R#1}
  frames:
  - action(robot, find, container, kitchen, none), number(3, container)
- world: kejia_home
  source: gpsr2019
  text: get the bread from the desk and put it on the kitchen table
  skeleton: get the {O#0} from the {P#1} and put it on the {P#2}
  frames:
  - action(robot, put, bread, desk, kitchen_table), number(1, bread)
- world: kejia_home
  source: gpsr2019
  text: Robot please take the water from the bathroom to the bed
  skeleton: Robot please take the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, water, bathroom, bed), number(1, water)
- world: kejia_home
  source: gpsr2019
  text: Please take the chips to the cupboard
  skeleton: Please take the {O#0} to the {P#1}
  frames:
  - action(robot, put, chips, none, cupboard), number(1, chips)
- world: kejia_home
  source: gpsr2019
  text: Robot please navigate to the sink, locate the cup, and deliver it to Jamie at the tv cabinet
  skeleton: Robot please navigate to the {P#0}, locate the {O#1}, and deliver it to {N#2} at the {L#3}
  frames:
  - action(robot, go, none, none, sink)
  - action(robot, find, cup, sink, none), number(1, cup)
  - action(robot, get, cup, sink, jamie), number(1, cup), person_room(jamie, living_room)
- world: kejia_home
  source: gpsr2019
  text: Could you please give me the food
  skeleton: Could you please give me the {C#0}
  frames:
  - action(robot, get, food, none, jamie), number(1, food)
- world: kejia_home
  source: gpsr2019
  text: take the bread from the bathroom to the bookshelf
  skeleton: take the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, bread, bathroom, bookshelf), number(1, bread)
- world: kejia_home
  source: gpsr2019
  text: bring the coke from the dining room to the dining table
  skeleton: bring the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, coke, dining_room, dining_table), number(1, coke)
- world: kejia_home
  source: gpsr2019
  text: find the food in the dining room
  skeleton: find the {CP#0} in the {R#1}
  frames:
  - action(robot, find, food, dining_room, none), number(1, food)
- world: kejia_home
  source: gpsr2019
  text: bring the water from the bedroom to the tea table
  skeleton: bring the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, water, bedroom, tea_table), number(1, water)
- world: kejia_home
  source: gpsr2019
  text: bring the beer to the sink
  skeleton: bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, beer, none, sink), number(1, beer)
- world: kejia_home
  source: gpsr2019
  text: Robot please go to the nightstand, locate the beer, and deliver it to me
  skeleton: Robot please go to the {P#0}, locate the {O#1}, and deliver it to me
  frames:
  - action(robot, go, none, none, nightstand)
  - action(robot, find, beer, nightstand, none), number(1, beer)
  - action(robot, get, beer, nightstand, jamie), number(1, beer)
- world: kejia_home
  source: gpsr2019
  text: Could you please look for the fruits in the bathroom
  skeleton: Could you please look for the {CP#0} in the {R#1}
  frames:
  - action(robot, find, fruit, bathroom, none), number(2, fruit)
- world: kejia_home
  source: gpsr2019
  text: Please locate the fruits in the corridor1
  skeleton: Please locate the {CP#0} in the {R#1}
  frames:
  - action(robot, find, fruit, corridor1, none), number(2, fruit)
- world: kejia_home
  source: gpsr2019
  text: find the containers in the dining room
  skeleton: find the {CP#0} in the {R#1}
  frames:
  - action(robot, find, container, dining_room, none), number(2, container)
- world: kejia_home
  source: gpsr2019
  text: Robot please locate the food in the dining room
  skeleton: Robot please locate the {CP#0} in the {R#1}
  frames:
  - action(robot, find, food, dining_room, none), number(1, food)
- world: kejia_home
  source: gpsr2019
  text: find the food in the corridor1
  skeleton: find the {CP#0} in the {R#1}
  frames:
  - action(robot, find, food, corridor1, none), number(1, food)
- world: kejia_home
  source: gpsr2019
  text: Please bring me the drink
  skeleton: Please bring me the {C#0}
  frames:
  - action(robot, get, drink, none, jamie), number(1, drink)
- world: kejia_home
  source: gpsr2019
  text: Could you please pick up the apple from the cupboard and deliver it to Alex at the tea table
  skeleton: Could you please pick up the {O#0} from the {P#1} and deliver it to {N#2} at the {L#3}
  frames:
  - action(robot, get, apple, cupboard, alex), number(1, apple), person_room(alex, living_room)
- world: kejia_home
  source: gpsr2019
  text: take the biscuit from the nightstand and deliver it to Jamie at the dining table
  skeleton: take the {O#0} from the {P#1} and deliver it to {N#2} at the {L#3}
  frames:
  - action(robot, get, biscuit, nightstand, jamie), number(1, biscuit), person_room(jamie, dining_room)
- world: kejia_home
  source: gpsr2019
  text: take the banana from the dining room to the dining table
  skeleton: take the {O#0} from the {R#1} to the {P#2}
  frames:
  - action(robot, put, banana, dining_room, dining_table), number(1, banana)
- world: kejia_home
  source: gpsr2019
  text: bring me the coke from the sink
  skeleton: bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, coke, sink, jamie), number(1, coke)
- world: kejia_home
  source: gpsr2019
  text: bring me the bottle
  skeleton: bring me the {O#0}
  frames:
  - action(robot, get, bottle, none, jamie), number(1, bottle)
- world: kejia_home
  source: gpsr2019
  text: give me the coke from the dining table
  skeleton: give me the {O#0} from the {P#1}
  frames:
  - action(robot, get, coke, dining_table, jamie), number(1, coke)
- world: kejia_home
  source: gpsr2019
  text: bring me the banana from the shoe cabinet
  skeleton: bring me the {O#0} from the {P#1}
  frames:
  - action(robot, get, banana, shoe_cabinet, jamie), number(1, banana)
- world: kejia_home
  source: gpsr2019
  text: take the juice to the cupboard
  skeleton: take the {O#0} to the {P#1}
  frames:
  - action(robot, put, juice, none, cupboard), number(1, juice)
- world: kejia_home
  source: gpsr2019
  text: Robot please grasp the chips and put it on the kitchen table
  skeleton: Robot please grasp the {O#0} and put it on the {P#1}
  frames:
  - action(robot, put, chips, none, kitchen_table), number(1, chips)
- world: kejia_home
  source: gpsr2019
  text: bring the apple to the tv cabinet
  skeleton: bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, apple, none, tv_cabinet), number(1, apple)
- world: kejia_home
  source: gpsr2019
  text: bring the orange to the bookshelf
  skeleton: bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, orange, none, bookshelf), number(1, orange)
- world: kejia_home
  source: gpsr2019
  text: get the coke and place it on the shoe cabinet
  skeleton: get the {O#0} and place it on the {P#1}
  frames:
  - action(robot, put, coke, none, shoe_cabinet), number(1, coke)
- world: kejia_home
  source: gpsr2019
  text: Could you look for the drink in the living room
  skeleton: Could you look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, drink, living_room, none), number(1, drink)
- world: kejia_home
  source: gpsr2019
  text: Could you please look for the food in the bathroom
  skeleton: Could you please look for the {C#0} in the {R#1}
  frames:
  - action(robot, find, food, bathroom, none), number(1, food)
- world: kejia_home
  source: gpsr2019
  text: take the cup to the dining table
  skeleton: take the {O#0} to the {P#1}
  frames:
  - action(robot, put, cup, none, dining_table), number(1, cup)
- world: kejia_home
  source: gpsr2019
  text: Could you find the food in the corridor1
  skeleton: Could you find the {CP#0} in the {R#1}
  frames:
  - action(robot, find, food, corridor1, none), number(1, food)
- world: kejia_home
  source: gpsr2019
  text: bring the bottle to the sink
  skeleton: bring the {O#0} to the {P#1}
  frames:
  - action(robot, put, bottle, none, sink), number(1, bottle)
