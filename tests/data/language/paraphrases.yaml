# Hand-written paraphrases of the language development set, by the six families of
# issue #13 (leading_go, person_room, verbs, relative, vague, crowd). Written by hand,
# frames by the convention of docs/language.md; not produced by the parser.
- world: robocup_arena
  family: leading_go
  text: Go to the bedroom, look for a pear and bring it to me
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, find, pear, bedroom, none), number(1, pear)
  - action(robot, get, pear, bedroom, jane), number(1, pear)
- world: robocup_arena
  family: leading_go
  text: Navigate to the living room, locate Paris, and bring her a cola
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, find, paris, living_room, none)
  - action(robot, get, cola, none, paris), number(1, cola)
- world: robocup_arena
  family: leading_go
  text: go to the kitchen and bring me a milk
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, get, milk, kitchen, jane), number(1, milk)
- world: robocup_arena
  family: leading_go
  text: Go to the kitchen table, grab the cup and put it on the desk
  frames:
  - action(robot, go, none, none, kitchen_table)
  - action(robot, put, cup, kitchen_table, desk), number(1, cup)
- world: robocup_arena
  family: leading_go
  text: Head to the office and find the mug
  frames:
  - action(robot, go, none, none, office)
  - action(robot, find, mug, office, none), number(1, mug)
- world: robocup_arena
  family: leading_go
  text: Go to the dining room then find the spoon and give it to Simone
  frames:
  - action(robot, go, none, none, dining_room)
  - action(robot, find, spoon, dining_room, none), number(1, spoon)
  - action(robot, get, spoon, dining_room, simone), number(1, spoon)
- world: robocup_arena
  family: leading_go
  text: Walk to the pantry, pick up the tuna and place it on the kitchen table
  frames:
  - action(robot, go, none, none, pantry)
  - action(robot, put, tuna, pantry, kitchen_table), number(1, tuna)
- world: robocup_arena
  family: leading_go
  text: Go to the bedroom and look for Charlie
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, find, charlie, bedroom, none)
- world: robocup_arena
  family: leading_go
  text: First go to the sideboard, then take the fork and bring it to me
  frames:
  - action(robot, go, none, none, sideboard)
  - action(robot, get, fork, sideboard, jane), number(1, fork)
- world: robocup_arena
  family: leading_go
  text: Navigate to the bookshelf and bring me the dice
  frames:
  - action(robot, go, none, none, bookshelf)
  - action(robot, get, dice, bookshelf, jane), number(1, dice)
- world: robocup_arena
  family: leading_go
  text: Go into the living room and fetch me the crackers
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, get, crackers, living_room, jane), number(1, crackers)
- world: robocup_arena
  family: leading_go
  text: Move to the bar, find a cola and deliver it to Axel
  frames:
  - action(robot, go, none, none, bar)
  - action(robot, find, cola, bar, none), number(1, cola)
  - action(robot, get, cola, bar, axel), number(1, cola)
- world: robocup_arena
  family: leading_go
  text: Proceed to the office, get the cookies and put them on the bedside table
  frames:
  - action(robot, go, none, none, office)
  - action(robot, put, cookies, office, bedside_table), number(1, cookies)
- world: robocup_arena
  family: leading_go
  text: Go to the storage rack and grab the cleanser, then place it on the sink
  frames:
  - action(robot, go, none, none, storage_rack)
  - action(robot, put, cleanser, storage_rack, sink), number(1, cleanser)
- world: robocup_arena
  family: leading_go
  text: Navigate to the dining room, locate Angel and give him the tropical juice
  frames:
  - action(robot, go, none, none, dining_room)
  - action(robot, find, angel, dining_room, none)
  - action(robot, get, tropical_juice, none, angel), number(1, tropical_juice)
- world: robocup_arena
  family: leading_go
  text: Go to the kitchen. Find the sponge and put it in the dishwasher
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, sponge, kitchen, none), number(1, sponge)
  - action(robot, put, sponge, kitchen, dishwasher), number(1, sponge)
- world: robocup_arena
  family: leading_go
  text: Go to the coffee table and pick up the peach
  frames:
  - action(robot, go, none, none, coffee_table)
  - action(robot, get, peach, coffee_table, none), number(1, peach)
- world: robocup_arena
  family: leading_go
  text: Head over to the bedroom, find the teddy bear and bring it here
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, find, teddy_bear, bedroom, none), number(1, teddy_bear)
  - action(robot, get, teddy_bear, bedroom, jane), number(1, teddy_bear)
- world: robocup_arena
  family: leading_go
  text: Go to the refrigerator, take out the milk and give it to Robin
  frames:
  - action(robot, go, none, none, refrigerator)
  - action(robot, get, milk, refrigerator, robin), number(1, milk)
- world: robocup_arena
  family: leading_go
  text: Drive to the office and search for Jules
  frames:
  - action(robot, go, none, none, office)
  - action(robot, find, jules, office, none)
- world: robocup_arena
  family: leading_go
  text: go to the living room find the tennis ball and bring it to me
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, find, tennis_ball, living_room, none), number(1, tennis_ball)
  - action(robot, get, tennis_ball, living_room, jane), number(1, tennis_ball)
- world: robocup_arena
  family: leading_go
  text: Go to the dining table, find an apple, and deliver it to Morgan
  frames:
  - action(robot, go, none, none, dining_table)
  - action(robot, find, apple, dining_table, none), number(1, apple)
  - action(robot, get, apple, dining_table, morgan), number(1, apple)
- world: kejia_home
  family: leading_go
  text: Go to the bedroom, look for a banana and bring it to me
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, find, banana, bedroom, none), number(1, banana)
  - action(robot, get, banana, bedroom, jamie), number(1, banana)
- world: kejia_home
  family: leading_go
  text: Navigate to the study, locate Jamie, and give her the water
  frames:
  - action(robot, go, none, none, study)
  - action(robot, find, jamie, study, none)
  - action(robot, get, water, none, jamie), number(1, water)
- world: kejia_home
  family: leading_go
  text: Go to the kitchen and bring me a beer
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, get, beer, kitchen, jamie), number(1, beer)
- world: kejia_home
  family: leading_go
  text: Go to the cupboard, take a coke and put it on the tea table
  frames:
  - action(robot, go, none, none, cupboard)
  - action(robot, put, coke, cupboard, tea_table), number(1, coke)
- world: kejia_home
  family: leading_go
  text: Go to the living room then find the chips and give them to alex
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, find, chips, living_room, none), number(1, chips)
  - action(robot, get, chips, living_room, alex), number(1, chips)
- world: kejia_home
  family: leading_go
  text: Head to the dining room and grab me an orange
  frames:
  - action(robot, go, none, none, dining_room)
  - action(robot, get, orange, dining_room, jamie), number(1, orange)
- world: kejia_home
  family: leading_go
  text: Go to the bedroom and find alex
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, find, alex, bedroom, none)
- world: kejia_home
  family: leading_go
  text: Go to the study, take the water and place it on the nightstand
  frames:
  - action(robot, go, none, none, study)
  - action(robot, put, water, study, nightstand), number(1, water)
- world: robocup_arena
  family: person_room
  text: Take the cola from the bar and deliver it to Axel in the living room
  frames:
  - action(robot, get, cola, bar, axel), number(1, cola), person_room(axel, living_room)
- world: robocup_arena
  family: person_room
  text: Bring the apple to Charlie in the bedroom
  frames:
  - action(robot, get, apple, none, charlie), number(1, apple), person_room(charlie, bedroom)
- world: robocup_arena
  family: person_room
  text: Give the mug to Jules who is in the office
  frames:
  - action(robot, get, mug, none, jules), number(1, mug), person_room(jules, office)
- world: robocup_arena
  family: person_room
  text: Grab the soap from the dresser and hand it to Morgan in the bedroom
  frames:
  - action(robot, get, soap, dresser, morgan), number(1, soap), person_room(morgan, bedroom)
- world: robocup_arena
  family: person_room
  text: Deliver a drink to Adel in the kitchen
  frames:
  - action(robot, get, drink, none, adel), number(1, drink), person_room(adel, kitchen)
- world: robocup_arena
  family: person_room
  text: Bring a bowl to Simone at the dining table
  frames:
  - action(robot, get, bowl, none, simone), number(1, bowl), person_room(simone, dining_room)
- world: robocup_arena
  family: person_room
  text: Fetch the pringles from the side table and give them to Paris in the living room
  frames:
  - action(robot, get, pringles, side_table, paris), number(1, pringles), person_room(paris, living_room)
- world: robocup_arena
  family: person_room
  text: Take the pear from the kitchen table and bring it to Robin, who is in the kitchen
  frames:
  - action(robot, get, pear, kitchen_table, robin), number(1, pear), person_room(robin, kitchen)
- world: robocup_arena
  family: person_room
  text: Could you bring the dice to Angel in the dining room?
  frames:
  - action(robot, get, dice, none, angel), number(1, dice), person_room(angel, dining_room)
- world: robocup_arena
  family: person_room
  text: Carry the lemon from the refrigerator to Jules in the office
  frames:
  - action(robot, get, lemon, refrigerator, jules), number(1, lemon), person_room(jules, office)
- world: robocup_arena
  family: person_room
  text: Get the spoon and give it to Axel in the living room
  frames:
  - action(robot, get, spoon, none, axel), number(1, spoon), person_room(axel, living_room)
- world: robocup_arena
  family: person_room
  text: Bring two apples to Simone in the dining room
  frames:
  - action(robot, get, apple, none, simone), number(2, apple), person_room(simone, dining_room)
- world: robocup_arena
  family: person_room
  text: Pick up the sugar from the kitchen counter and deliver it to Charlie at the bed
  frames:
  - action(robot, get, sugar, kitchen_counter, charlie), number(1, sugar), person_room(charlie, bedroom)
- world: robocup_arena
  family: person_room
  text: Take the noodles from the microwave and hand them over to Adel in the kitchen
  frames:
  - action(robot, get, noodles, microwave, adel), number(1, noodles), person_room(adel, kitchen)
- world: robocup_arena
  family: person_room
  text: Give Morgan in the bedroom the teddy bear
  frames:
  - action(robot, get, teddy_bear, none, morgan), number(1, teddy_bear), person_room(morgan, bedroom)
- world: robocup_arena
  family: person_room
  text: Bring the iced tea to Paris in the living room please
  frames:
  - action(robot, get, iced_tea, none, paris), number(1, iced_tea), person_room(paris, living_room)
- world: robocup_arena
  family: person_room
  text: Find the brush in the office and give it to Jules in the office
  frames:
  - action(robot, find, brush, office, none), number(1, brush)
  - action(robot, get, brush, office, jules), number(1, brush), person_room(jules, office)
- world: robocup_arena
  family: person_room
  text: Serve the red wine to Robin in the kitchen
  frames:
  - action(robot, get, red_wine, none, robin), number(1, red_wine), person_room(robin, kitchen)
- world: kejia_home
  family: person_room
  text: Take the cup from the kitchen table and deliver it to alex in the living room
  frames:
  - action(robot, get, cup, kitchen_table, alex), number(1, cup), person_room(alex, living_room)
- world: kejia_home
  family: person_room
  text: Bring the juice to jamie in the study
  frames:
  - action(robot, get, juice, none, jamie), number(1, juice), person_room(jamie, study)
- world: kejia_home
  family: person_room
  text: Give the apple to alex who is in the bedroom
  frames:
  - action(robot, get, apple, none, alex), number(1, apple), person_room(alex, bedroom)
- world: kejia_home
  family: person_room
  text: Fetch the biscuit from the tea table and give it to alex in the dining room
  frames:
  - action(robot, get, biscuit, tea_table, alex), number(1, biscuit), person_room(alex, dining_room)
- world: kejia_home
  family: person_room
  text: Hand the bottle to jamie in the kitchen
  frames:
  - action(robot, get, bottle, none, jamie), number(1, bottle), person_room(jamie, kitchen)
- world: kejia_home
  family: person_room
  text: Bring two cokes to alex in the bedroom
  frames:
  - action(robot, get, coke, none, alex), number(2, coke), person_room(alex, bedroom)
- world: kejia_home
  family: person_room
  text: Deliver the banana to alex at the bed
  frames:
  - action(robot, get, banana, none, alex), number(1, banana), person_room(alex, bedroom)
- world: robocup_arena
  family: verbs
  text: Move the cup to the desk
  frames:
  - action(robot, put, cup, none, desk), number(1, cup)
- world: robocup_arena
  family: verbs
  text: Relocate the bowl to the dishwasher
  frames:
  - action(robot, put, bowl, none, dishwasher), number(1, bowl)
- world: robocup_arena
  family: verbs
  text: Place the fork on the dining table
  frames:
  - action(robot, put, fork, none, dining_table), number(1, fork)
- world: robocup_arena
  family: verbs
  text: Set the plate on the kitchen table
  frames:
  - action(robot, put, plate, none, kitchen_table), number(1, plate)
- world: robocup_arena
  family: verbs
  text: Put away the cleanser in the storage rack
  frames:
  - action(robot, put, cleanser, none, storage_rack), number(1, cleanser)
- world: robocup_arena
  family: verbs
  text: Drop off the soccer ball at the bookshelf
  frames:
  - action(robot, put, soccer_ball, none, bookshelf), number(1, soccer_ball)
- world: robocup_arena
  family: verbs
  text: Pass me the mustard
  frames:
  - action(robot, get, mustard, none, jane), number(1, mustard)
- world: robocup_arena
  family: verbs
  text: Hand over the sponge to Robin
  frames:
  - action(robot, get, sponge, none, robin), number(1, sponge)
- world: robocup_arena
  family: verbs
  text: Offer a cola to Axel
  frames:
  - action(robot, get, cola, none, axel), number(1, cola)
- world: robocup_arena
  family: verbs
  text: Pinpoint the rubiks cube
  frames:
  - action(robot, find, rubiks_cube, none, none), number(1, rubiks_cube)
- world: robocup_arena
  family: verbs
  text: Spot the tennis ball in the living room
  frames:
  - action(robot, find, tennis_ball, living_room, none), number(1, tennis_ball)
- world: robocup_arena
  family: verbs
  text: Search for the knife in the kitchen
  frames:
  - action(robot, find, knife, kitchen, none), number(1, knife)
- world: robocup_arena
  family: verbs
  text: Look for the soap in the bedroom
  frames:
  - action(robot, find, soap, bedroom, none), number(1, soap)
- world: robocup_arena
  family: verbs
  text: Transport the milk from the refrigerator to the bar
  frames:
  - action(robot, put, milk, refrigerator, bar), number(1, milk)
- world: robocup_arena
  family: verbs
  text: Retrieve the dice from the bookshelf for me
  frames:
  - action(robot, get, dice, bookshelf, jane), number(1, dice)
- world: robocup_arena
  family: verbs
  text: Grab me a peach
  frames:
  - action(robot, get, peach, none, jane), number(1, peach)
- world: robocup_arena
  family: verbs
  text: Carry the sugar to the pantry
  frames:
  - action(robot, put, sugar, none, pantry), number(1, sugar)
- world: robocup_arena
  family: verbs
  text: Deposit the spoon in the sink
  frames:
  - action(robot, put, spoon, none, sink), number(1, spoon)
- world: robocup_arena
  family: verbs
  text: Locate the chocolate bar
  frames:
  - action(robot, find, chocolate_bar, none, none), number(1, chocolate_bar)
- world: robocup_arena
  family: verbs
  text: Obtain the tuna from the pantry and bring it to me
  frames:
  - action(robot, get, tuna, pantry, jane), number(1, tuna)
- world: robocup_arena
  family: verbs
  text: Detect the teddy bear in the bedroom
  frames:
  - action(robot, find, teddy_bear, bedroom, none), number(1, teddy_bear)
- world: robocup_arena
  family: verbs
  text: Lay the brush on the desk
  frames:
  - action(robot, put, brush, none, desk), number(1, brush)
- world: robocup_arena
  family: verbs
  text: Stow the cornflakes in the pantry
  frames:
  - action(robot, put, cornflakes, none, pantry), number(1, cornflakes)
- world: robocup_arena
  family: verbs
  text: Seek the lemon in the kitchen
  frames:
  - action(robot, find, lemon, kitchen, none), number(1, lemon)
- world: robocup_arena
  family: verbs
  text: Collect the mug from the printer table and put it on the sink
  frames:
  - action(robot, put, mug, printer_table, sink), number(1, mug)
- world: robocup_arena
  family: verbs
  text: Identify the strawberry on the dining table
  frames:
  - action(robot, find, strawberry, dining_table, none), number(1, strawberry)
- world: robocup_arena
  family: verbs
  text: Provide Charlie with the teddy bear
  frames:
  - action(robot, get, teddy_bear, none, charlie), number(1, teddy_bear)
- world: robocup_arena
  family: verbs
  text: Travel to the bedroom
  frames:
  - action(robot, go, none, none, bedroom)
- world: robocup_arena
  family: verbs
  text: Enter the kitchen
  frames:
  - action(robot, go, none, none, kitchen)
- world: robocup_arena
  family: verbs
  text: Move to the living room
  frames:
  - action(robot, go, none, none, living_room)
- world: robocup_arena
  family: verbs
  text: Position the bowl on the coffee table
  frames:
  - action(robot, put, bowl, none, coffee_table), number(1, bowl)
- world: robocup_arena
  family: verbs
  text: Give Jules the knife from the dishwasher
  frames:
  - action(robot, get, knife, dishwasher, jules), number(1, knife)
- world: kejia_home
  family: verbs
  text: Move the cup to the desk
  frames:
  - action(robot, put, cup, none, desk), number(1, cup)
- world: kejia_home
  family: verbs
  text: Relocate the bottle to the tea table
  frames:
  - action(robot, put, bottle, none, tea_table), number(1, bottle)
- world: kejia_home
  family: verbs
  text: Pass me the chips
  frames:
  - action(robot, get, chips, none, jamie), number(1, chips)
- world: kejia_home
  family: verbs
  text: Hand over the coke to alex
  frames:
  - action(robot, get, coke, none, alex), number(1, coke)
- world: kejia_home
  family: verbs
  text: Offer the biscuit to jamie
  frames:
  - action(robot, get, biscuit, none, jamie), number(1, biscuit)
- world: kejia_home
  family: verbs
  text: Spot the banana in the bedroom
  frames:
  - action(robot, find, banana, bedroom, none), number(1, banana)
- world: kejia_home
  family: verbs
  text: Pinpoint the apple
  frames:
  - action(robot, find, apple, none, none), number(1, apple)
- world: kejia_home
  family: verbs
  text: Drop off the bowl at the sink
  frames:
  - action(robot, put, bowl, none, sink), number(1, bowl)
- world: kejia_home
  family: verbs
  text: Put away the juice in the refrigerator
  frames:
  - action(robot, put, juice, none, refrigerator), number(1, juice)
- world: kejia_home
  family: verbs
  text: Transport the beer from the cupboard to the dining table
  frames:
  - action(robot, put, beer, cupboard, dining_table), number(1, beer)
- world: kejia_home
  family: verbs
  text: Search for alex in the bedroom
  frames:
  - action(robot, find, alex, bedroom, none)
- world: robocup_arena
  family: relative
  text: Get me the apple that is on the kitchen counter
  frames:
  - action(robot, get, apple, kitchen_counter, jane), number(1, apple)
- world: robocup_arena
  family: relative
  text: Bring me the cup which is in the kitchen
  frames:
  - action(robot, get, cup, kitchen, jane), number(1, cup)
- world: robocup_arena
  family: relative
  text: From the refrigerator bring me a milk
  frames:
  - action(robot, get, milk, refrigerator, jane), number(1, milk)
- world: robocup_arena
  family: relative
  text: From the pantry, fetch the tomato soup and give it to Adel
  frames:
  - action(robot, get, tomato_soup, pantry, adel), number(1, tomato_soup)
- world: robocup_arena
  family: relative
  text: Take the fork that is on the sideboard and put it on the dining table
  frames:
  - action(robot, put, fork, sideboard, dining_table), number(1, fork)
- world: robocup_arena
  family: relative
  text: Bring me the banana that's on the bedside table
  frames:
  - action(robot, get, banana, bedside_table, jane), number(1, banana)
- world: robocup_arena
  family: relative
  text: In the living room, find the dice
  frames:
  - action(robot, find, dice, living_room, none), number(1, dice)
- world: robocup_arena
  family: relative
  text: Give Paris the crackers that are on the coffee table
  frames:
  - action(robot, get, crackers, coffee_table, paris), number(1, crackers)
- world: robocup_arena
  family: relative
  text: The mug on the printer table, bring it to me
  frames:
  - action(robot, get, mug, printer_table, jane), number(1, mug)
- world: robocup_arena
  family: relative
  text: Put the bowl that is in the sink on the kitchen table
  frames:
  - action(robot, put, bowl, sink, kitchen_table), number(1, bowl)
- world: robocup_arena
  family: relative
  text: Fetch the cola which you will find on the bar
  frames:
  - action(robot, get, cola, bar, jane), number(1, cola)
- world: robocup_arena
  family: relative
  text: Bring Axel the peach lying on the coffee table
  frames:
  - action(robot, get, peach, coffee_table, axel), number(1, peach)
- world: robocup_arena
  family: relative
  text: From the office shelf grab the rubiks cube and put it on the desk
  frames:
  - action(robot, put, rubiks_cube, office_shelf, desk), number(1, rubiks_cube)
- world: robocup_arena
  family: relative
  text: Find the spoon that is on the dining table and bring it to me
  frames:
  - action(robot, find, spoon, dining_table, none), number(1, spoon)
  - action(robot, get, spoon, dining_table, jane), number(1, spoon)
- world: robocup_arena
  family: relative
  text: On the desk there is a water, bring it to me
  frames:
  - action(robot, get, water, desk, jane), number(1, water)
- world: robocup_arena
  family: relative
  text: There is a sponge in the sink, put it on the storage rack
  frames:
  - action(robot, put, sponge, sink, storage_rack), number(1, sponge)
- world: robocup_arena
  family: relative
  text: Get the plate that is in the dishwasher and place it on the sideboard
  frames:
  - action(robot, put, plate, dishwasher, sideboard), number(1, plate)
- world: robocup_arena
  family: relative
  text: Bring me the soap which is located on the dresser
  frames:
  - action(robot, get, soap, dresser, jane), number(1, soap)
- world: robocup_arena
  family: relative
  text: The knife in the dishwasher, put it in the sink
  frames:
  - action(robot, put, knife, dishwasher, sink), number(1, knife)
- world: robocup_arena
  family: relative
  text: Out of the refrigerator, bring me the orange juice
  frames:
  - action(robot, get, orange_juice, refrigerator, jane), number(1, orange_juice)
- world: robocup_arena
  family: relative
  text: Bring me the pear from the table in the kitchen
  frames:
  - action(robot, get, pear, kitchen_table, jane), number(1, pear)
- world: robocup_arena
  family: relative
  text: Take the tuna that is in the pantry to Robin
  frames:
  - action(robot, get, tuna, pantry, robin), number(1, tuna)
- world: kejia_home
  family: relative
  text: Get me the apple that is on the dining table
  frames:
  - action(robot, get, apple, dining_table, jamie), number(1, apple)
- world: kejia_home
  family: relative
  text: Bring me the cup which is in the kitchen
  frames:
  - action(robot, get, cup, kitchen, jamie), number(1, cup)
- world: kejia_home
  family: relative
  text: From the fridge bring me a juice
  frames:
  - action(robot, get, juice, refrigerator, jamie), number(1, juice)
- world: kejia_home
  family: relative
  text: From the cupboard, take a coke and give it to alex
  frames:
  - action(robot, get, coke, cupboard, alex), number(1, coke)
- world: kejia_home
  family: relative
  text: The water on the desk, bring it to me
  frames:
  - action(robot, get, water, desk, jamie), number(1, water)
- world: kejia_home
  family: relative
  text: Give alex the chips that are on the tea table
  frames:
  - action(robot, get, chips, tea_table, alex), number(1, chips)
- world: kejia_home
  family: relative
  text: In the bedroom, look for the banana
  frames:
  - action(robot, find, banana, bedroom, none), number(1, banana)
- world: kejia_home
  family: relative
  text: Take the bowl that is on the kitchen table and put it in the sink
  frames:
  - action(robot, put, bowl, kitchen_table, sink), number(1, bowl)
- world: robocup_arena
  family: vague
  text: Fetch me something to drink
  frames:
  - action(robot, get, drink, none, jane), number(1, drink)
- world: robocup_arena
  family: vague
  text: Bring me a snack
  frames:
  - action(robot, get, snack, none, jane), number(1, snack)
- world: robocup_arena
  family: vague
  text: Get me some fruit
  frames:
  - action(robot, get, fruit, none, jane), number(1, fruit)
- world: robocup_arena
  family: vague
  text: Bring me something to eat
  frames:
  - action(robot, get, food, none, jane), number(1, food)
- world: robocup_arena
  family: vague
  text: Give Paris a drink
  frames:
  - action(robot, get, drink, none, paris), number(1, drink)
- world: robocup_arena
  family: vague
  text: Bring me some fruits from the kitchen
  frames:
  - action(robot, get, fruit, kitchen, jane), number(2, fruit)
- world: robocup_arena
  family: vague
  text: Could you get me anything to drink from the kitchen
  frames:
  - action(robot, get, drink, kitchen, jane), number(1, drink)
- world: robocup_arena
  family: vague
  text: Bring me a toy from the living room
  frames:
  - action(robot, get, toy, living_room, jane), number(1, toy)
- world: robocup_arena
  family: vague
  text: Find a cleaning supply in the bedroom
  frames:
  - action(robot, find, cleaning_supply, bedroom, none), number(1, cleaning_supply)
- world: robocup_arena
  family: vague
  text: Take a dish from the dishwasher and put it on the kitchen table
  frames:
  - action(robot, put, dish, dishwasher, kitchen_table), number(1, dish)
- world: robocup_arena
  family: vague
  text: Bring me something from the pantry
  frames:
  - action(robot, get, object, pantry, jane), number(1, object)
- world: robocup_arena
  family: vague
  text: Bring me two snacks
  frames:
  - action(robot, get, snack, none, jane), number(2, snack)
- world: robocup_arena
  family: vague
  text: Fetch three drinks for Axel
  frames:
  - action(robot, get, drink, none, axel), number(3, drink)
- world: robocup_arena
  family: vague
  text: Find me a snack in the living room
  frames:
  - action(robot, find, snack, living_room, none), number(1, snack)
- world: robocup_arena
  family: vague
  text: Bring Charlie something to drink
  frames:
  - action(robot, get, drink, none, charlie), number(1, drink)
- world: robocup_arena
  family: vague
  text: Get me a beverage
  frames:
  - action(robot, get, drink, none, jane), number(1, drink)
- world: robocup_arena
  family: vague
  text: Please bring me some food
  frames:
  - action(robot, get, food, none, jane), number(1, food)
- world: robocup_arena
  family: vague
  text: Grab a piece of fruit for me
  frames:
  - action(robot, get, fruit, none, jane), number(1, fruit)
- world: robocup_arena
  family: vague
  text: Bring me something to drink from the refrigerator
  frames:
  - action(robot, get, drink, refrigerator, jane), number(1, drink)
- world: robocup_arena
  family: vague
  text: Put a toy on the bed
  frames:
  - action(robot, put, toy, none, bed), number(1, toy)
- world: robocup_arena
  family: vague
  text: Deliver some snacks to Jules in the office
  frames:
  - action(robot, get, snack, none, jules), number(2, snack), person_room(jules, office)
- world: robocup_arena
  family: vague
  text: bring me a couple of drinks
  frames:
  - action(robot, get, drink, none, jane), number(2, drink)
- world: kejia_home
  family: vague
  text: Fetch me something to drink
  frames:
  - action(robot, get, drink, none, jamie), number(1, drink)
- world: kejia_home
  family: vague
  text: Bring me a snack
  frames:
  - action(robot, get, food, none, jamie), number(1, food)
- world: kejia_home
  family: vague
  text: Get me some fruit
  frames:
  - action(robot, get, fruit, none, jamie), number(1, fruit)
- world: kejia_home
  family: vague
  text: Bring me something to eat
  frames:
  - action(robot, get, food, none, jamie), number(1, food)
- world: kejia_home
  family: vague
  text: Bring alex a drink from the kitchen
  frames:
  - action(robot, get, drink, kitchen, alex), number(1, drink)
- world: kejia_home
  family: vague
  text: Find a container in the kitchen
  frames:
  - action(robot, find, container, kitchen, none), number(1, container)
- world: kejia_home
  family: vague
  text: Bring me something from the tea table
  frames:
  - action(robot, get, object, tea_table, jamie), number(1, object)
- world: kejia_home
  family: vague
  text: Bring me two fruits from the dining room
  frames:
  - action(robot, get, fruit, dining_room, jamie), number(2, fruit)
- world: robocup_arena
  family: crowd
  text: bring me the dice fro the bookshelf
  frames:
  - action(robot, get, dice, bookshelf, jane), number(1, dice)
- world: robocup_arena
  family: crowd
  text: go to the kitchn and bring me the milk
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, get, milk, kitchen, jane), number(1, milk)
- world: robocup_arena
  family: crowd
  text: Bring  me   the cola
  frames:
  - action(robot, get, cola, none, jane), number(1, cola)
- world: robocup_arena
  family: crowd
  text: bring me apple from kitchen
  frames:
  - action(robot, get, apple, kitchen, jane), number(1, apple)
- world: robocup_arena
  family: crowd
  text: BRING ME A PEACH!!!
  frames:
  - action(robot, get, peach, none, jane), number(1, peach)
- world: robocup_arena
  family: crowd
  text: put the cup on teh desk.
  frames:
  - action(robot, put, cup, none, desk), number(1, cup)
- world: robocup_arena
  family: crowd
  text: find the mug in the ofice
  frames:
  - action(robot, find, mug, office, none), number(1, mug)
- world: robocup_arena
  family: crowd
  text: take the fork from the sidebord and give it to simone
  frames:
  - action(robot, get, fork, sideboard, simone), number(1, fork)
- world: robocup_arena
  family: crowd
  text: pls bring me the tennis ball
  frames:
  - action(robot, get, tennis_ball, none, jane), number(1, tennis_ball)
- world: robocup_arena
  family: crowd
  text: give teh cookies to charlie in the bedrom
  frames:
  - action(robot, get, cookies, none, charlie), number(1, cookies), person_room(charlie, bedroom)
- world: robocup_arena
  family: crowd
  text: bring me a pear from the kitchen tabel
  frames:
  - action(robot, get, pear, kitchen_table, jane), number(1, pear)
- world: robocup_arena
  family: crowd
  text: Find the rubiks cube in the office...
  frames:
  - action(robot, find, rubiks_cube, office, none), number(1, rubiks_cube)
- world: robocup_arena
  family: crowd
  text: can u bring me the iced tea?
  frames:
  - action(robot, get, iced_tea, none, jane), number(1, iced_tea)
- world: robocup_arena
  family: crowd
  text: grab the banana from bedside table and bring it to me
  frames:
  - action(robot, get, banana, bedside_table, jane), number(1, banana)
- world: robocup_arena
  family: crowd
  text: bring the spoon to the dinning table
  frames:
  - action(robot, put, spoon, none, dining_table), number(1, spoon)
- world: robocup_arena
  family: crowd
  text: go to livingroom and find paris
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, find, paris, living_room, none)
- world: robocup_arena
  family: crowd
  text: Bring me teh orange juice from the refridgerator
  frames:
  - action(robot, get, orange_juice, refrigerator, jane), number(1, orange_juice)
- world: robocup_arena
  family: crowd
  text: look for the strawbery
  frames:
  - action(robot, find, strawberry, none, none), number(1, strawberry)
- world: robocup_arena
  family: crowd
  text: take cleanser to sink
  frames:
  - action(robot, put, cleanser, none, sink), number(1, cleanser)
- world: robocup_arena
  family: crowd
  text: Fetch the soap,from the dresser
  frames:
  - action(robot, get, soap, dresser, jane), number(1, soap)
- world: robocup_arena
  family: crowd
  text: bring jules the mustrad
  frames:
  - action(robot, get, mustard, none, jules), number(1, mustard)
- world: robocup_arena
  family: crowd
  text: put the sponge in the dishwaser
  frames:
  - action(robot, put, sponge, none, dishwasher), number(1, sponge)
- world: robocup_arena
  family: crowd
  text: navigate to the bed room
  frames:
  - action(robot, go, none, none, bedroom)
- world: robocup_arena
  family: crowd
  text: Bring me the cola , please .
  frames:
  - action(robot, get, cola, none, jane), number(1, cola)
- world: kejia_home
  family: crowd
  text: bring me a coke fro the kitchen
  frames:
  - action(robot, get, coke, kitchen, jamie), number(1, coke)
- world: kejia_home
  family: crowd
  text: go to the kitchn and get me a beer
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, get, beer, kitchen, jamie), number(1, beer)
- world: kejia_home
  family: crowd
  text: Bring  me  the  juice
  frames:
  - action(robot, get, juice, none, jamie), number(1, juice)
- world: kejia_home
  family: crowd
  text: bring me banana from bedroom
  frames:
  - action(robot, get, banana, bedroom, jamie), number(1, banana)
- world: kejia_home
  family: crowd
  text: put the cup on teh desk!!
  frames:
  - action(robot, put, cup, none, desk), number(1, cup)
- world: kejia_home
  family: crowd
  text: find the bowl in the kitchen?
  frames:
  - action(robot, find, bowl, kitchen, none), number(1, bowl)
- world: kejia_home
  family: crowd
  text: give the apple to alex in the bedrom
  frames:
  - action(robot, get, apple, none, alex), number(1, apple), person_room(alex, bedroom)
- world: kejia_home
  family: crowd
  text: bring me the chips from the tea tabel
  frames:
  - action(robot, get, chips, tea_table, jamie), number(1, chips)
- world: kejia_home
  family: crowd
  text: take the bottle from the cuboard and put it on the desk
  frames:
  - action(robot, put, bottle, cupboard, desk), number(1, bottle)
- world: kejia_home
  family: crowd
  text: get me a water from the studdy
  frames:
  - action(robot, get, water, study, jamie), number(1, water)
# Held-out paraphrases (session 5): written with their frames before the parser saw them,
# by a developer who had not written the parser; 5 of the first 65 failed then (wishes such
# as "I'd like a cola", "would you mind bringing", "Rubik's cube") and were fixed after.
# Left out: "Bring three drinks to the living room" (robocup_arena). It parses right
# (put(drink, none, living_room), number 3), but the ASP planner cannot prove the
# shortest plan for three objects put into a room within minutes (issue 14: its length
# bounds cover isHeld/isPlaced goals, not inRoom), so the end-to-end test could not run it.
- world: robocup_arena
  family: heldout
  text: Could you fetch me the mustard from the kitchen table?
  frames:
  - action(robot, get, mustard, kitchen_table, jane), number(1, mustard)
- world: robocup_arena
  family: heldout
  text: I'd like a cola from the bar
  frames:
  - action(robot, get, cola, bar, jane), number(1, cola)
- world: robocup_arena
  family: heldout
  text: Please carry the teddy bear to the sofa
  frames:
  - action(robot, put, teddy_bear, none, sofa), number(1, teddy_bear)
- world: robocup_arena
  family: heldout
  text: Take the dice from the bookshelf to Axel
  frames:
  - action(robot, get, dice, bookshelf, axel), number(1, dice)
- world: robocup_arena
  family: heldout
  text: Bring two apples to Simone
  frames:
  - action(robot, get, apple, none, simone), number(2, apple)
- world: robocup_arena
  family: heldout
  text: Hand the sponge that is in the sink to Robin
  frames:
  - action(robot, get, sponge, sink, robin), number(1, sponge)
- world: robocup_arena
  family: heldout
  text: Go to the office and give Jules the water from the desk
  frames:
  - action(robot, go, none, none, office)
  - action(robot, get, water, desk, jules), number(1, water)
- world: robocup_arena
  family: heldout
  text: Put the spoon from the dining table in the sink
  frames:
  - action(robot, put, spoon, dining_table, sink), number(1, spoon)
- world: robocup_arena
  family: heldout
  text: Move the Rubik's cube to the desk
  frames:
  - action(robot, put, rubiks_cube, none, desk), number(1, rubiks_cube)
- world: robocup_arena
  family: heldout
  text: Locate the tennis ball in the living room
  frames:
  - action(robot, find, tennis_ball, living_room, none), number(1, tennis_ball)
- world: robocup_arena
  family: heldout
  text: Look for Morgan in the bedroom
  frames:
  - action(robot, find, morgan, bedroom, none)
- world: robocup_arena
  family: heldout
  text: Find Charlie
  frames:
  - action(robot, find, charlie, none, none)
- world: robocup_arena
  family: heldout
  text: Get me something to drink from the refrigerator
  frames:
  - action(robot, get, drink, refrigerator, jane), number(1, drink)
- world: robocup_arena
  family: heldout
  text: I need a piece of fruit
  frames:
  - action(robot, get, fruit, none, jane), number(1, fruit)
- world: robocup_arena
  family: heldout
  text: Bring the peach lying on the coffee table to Paris in the living room
  frames:
  - action(robot, get, peach, coffee_table, paris), number(1, peach), person_room(paris, living_room)
- world: robocup_arena
  family: heldout
  text: From the pantry, take the tuna and put it on the dining table
  frames:
  - action(robot, put, tuna, pantry, dining_table), number(1, tuna)
- world: robocup_arena
  family: heldout
  text: Navigate to the kitchen counter, grasp the sugar, and deliver it to Adel
  frames:
  - action(robot, go, none, none, kitchen_counter)
  - action(robot, get, sugar, kitchen_counter, adel), number(1, sugar)
- world: robocup_arena
  family: heldout
  text: Could you please go to the dining room and find Angel
  frames:
  - action(robot, go, none, none, dining_room)
  - action(robot, find, angel, dining_room, none)
- world: robocup_arena
  family: heldout
  text: Take the knife out of the dishwasher and place it on the kitchen counter
  frames:
  - action(robot, put, knife, dishwasher, kitchen_counter), number(1, knife)
- world: robocup_arena
  family: heldout
  text: Pick up the banana from the bedside table and bring it to Morgan who is in the bedroom
  frames:
  - action(robot, get, banana, bedside_table, morgan), number(1, banana), person_room(morgan, bedroom)
- world: robocup_arena
  family: heldout
  text: bring jane 3 colas
  frames:
  - action(robot, get, cola, none, jane), number(3, cola)
- world: robocup_arena
  family: heldout
  text: Fetch a couple of plums from the kitchen table
  frames:
  - action(robot, get, plum, kitchen_table, jane), number(2, plum)
- world: robocup_arena
  family: heldout
  text: Search the office for the mug
  frames:
  - action(robot, find, mug, office, none), number(1, mug)
- world: robocup_arena
  family: heldout
  text: Get the cup out of the dishwasher and give it to Robin
  frames:
  - action(robot, get, cup, dishwasher, robin), number(1, cup)
- world: robocup_arena
  family: heldout
  text: Grab a drink for me
  frames:
  - action(robot, get, drink, none, jane), number(1, drink)
- world: robocup_arena
  family: heldout
  text: Bring something to eat to Axel
  frames:
  - action(robot, get, food, none, axel), number(1, food)
- world: robocup_arena
  family: heldout
  text: Take the soccer ball from the bed to the living room
  frames:
  - action(robot, put, soccer_ball, bed, living_room), number(1, soccer_ball)
- world: robocup_arena
  family: heldout
  text: Deliver a cola to Simone at the dining table
  frames:
  - action(robot, get, cola, none, simone), number(1, cola), person_room(simone, dining_room)
- world: robocup_arena
  family: heldout
  text: Bring the milk which is in the refrigerator to Adel
  frames:
  - action(robot, get, milk, refrigerator, adel), number(1, milk)
- world: robocup_arena
  family: heldout
  text: In the bedroom, find the soap
  frames:
  - action(robot, find, soap, bedroom, none), number(1, soap)
- world: robocup_arena
  family: heldout
  text: There is a plate in the dishwasher, put it on the dining table
  frames:
  - action(robot, put, plate, dishwasher, dining_table), number(1, plate)
- world: robocup_arena
  family: heldout
  text: Take the fork and the spoon from the sideboard to the kitchen
  frames:
  - action(robot, put, fork, sideboard, kitchen), number(1, fork)
  - action(robot, put, spoon, sideboard, kitchen), number(1, spoon)
- world: robocup_arena
  family: heldout
  text: Bring me the lemon and the milk from the refrigerator
  frames:
  - action(robot, get, lemon, refrigerator, jane), number(1, lemon)
  - action(robot, get, milk, refrigerator, jane), number(1, milk)
- world: robocup_arena
  family: heldout
  text: Go get the mug from the printer table
  frames:
  - action(robot, get, mug, printer_table, jane), number(1, mug)
- world: robocup_arena
  family: heldout
  text: Would you mind bringing me a tropical juice?
  frames:
  - action(robot, get, tropical_juice, none, jane), number(1, tropical_juice)
- world: robocup_arena
  family: heldout
  text: Can you put the cup on the kitchen counter, please?
  frames:
  - action(robot, put, cup, none, kitchen_counter), number(1, cup)
- world: robocup_arena
  family: heldout
  text: Robot, take the strawberry from the dining table and give it to Angel
  frames:
  - action(robot, get, strawberry, dining_table, angel), number(1, strawberry)
- world: robocup_arena
  family: heldout
  text: Please bring the orange juice from the fridge to Robin in the kitchen
  frames:
  - action(robot, get, orange_juice, refrigerator, robin), number(1, orange_juice), person_room(robin, kitchen)
- world: robocup_arena
  family: heldout
  text: Fetch the chocolate bar from the TV stand
  frames:
  - action(robot, get, chocolate_bar, tv_stand, jane), number(1, chocolate_bar)
- world: robocup_arena
  family: heldout
  text: Put the iced tea on the bar
  frames:
  - action(robot, put, iced_tea, none, bar), number(1, iced_tea)
- world: kejia_home
  family: heldout
  text: Bring me a beer
  frames:
  - action(robot, get, beer, none, jamie), number(1, beer)
- world: kejia_home
  family: heldout
  text: Get the juice out of the refrigerator for Alex
  frames:
  - action(robot, get, juice, refrigerator, alex), number(1, juice)
- world: kejia_home
  family: heldout
  text: Carry the cup from the kitchen table to the desk
  frames:
  - action(robot, put, cup, kitchen_table, desk), number(1, cup)
- world: kejia_home
  family: heldout
  text: Go to the living room, pick up the biscuit and bring it to me
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, get, biscuit, living_room, jamie), number(1, biscuit)
- world: kejia_home
  family: heldout
  text: Take the orange that is on the dining table to Alex in the bedroom
  frames:
  - action(robot, get, orange, dining_table, alex), number(1, orange), person_room(alex, bedroom)
- world: kejia_home
  family: heldout
  text: Put the bottle from the kitchen table on the dining table
  frames:
  - action(robot, put, bottle, kitchen_table, dining_table), number(1, bottle)
- world: kejia_home
  family: heldout
  text: Find the banana in the bedroom
  frames:
  - action(robot, find, banana, bedroom, none), number(1, banana)
- world: kejia_home
  family: heldout
  text: Look for Alex
  frames:
  - action(robot, find, alex, none, none)
- world: kejia_home
  family: heldout
  text: Please bring two cokes to Alex
  frames:
  - action(robot, get, coke, none, alex), number(2, coke)
- world: kejia_home
  family: heldout
  text: Fetch the water from the desk and hand it to Alex
  frames:
  - action(robot, get, water, desk, alex), number(1, water)
- world: kejia_home
  family: heldout
  text: Move the plate to the kitchen table
  frames:
  - action(robot, put, plate, none, kitchen_table), number(1, plate)
- world: kejia_home
  family: heldout
  text: Bring me something to eat from the tea table
  frames:
  - action(robot, get, food, tea_table, jamie), number(1, food)
- world: kejia_home
  family: heldout
  text: Go to the kitchen then take the bowl and place it on the dining table
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, put, bowl, kitchen, dining_table), number(1, bowl)
- world: kejia_home
  family: heldout
  text: From the cupboard, bring a beer to Alex
  frames:
  - action(robot, get, beer, cupboard, alex), number(1, beer)
- world: kejia_home
  family: heldout
  text: Could you take the apple from the dining table and put it in the kitchen
  frames:
  - action(robot, put, apple, dining_table, kitchen), number(1, apple)
- world: kejia_home
  family: heldout
  text: pls bring me teh bread from the dinning table
  frames:
  - action(robot, get, bread, dining_table, jamie), number(1, bread)
- world: kejia_home
  family: heldout
  text: BRING THE JUICE TO ALEX
  frames:
  - action(robot, get, juice, none, alex), number(1, juice)
- world: kejia_home
  family: heldout
  text: Give Alex the apple
  frames:
  - action(robot, get, apple, none, alex), number(1, apple)
- world: kejia_home
  family: heldout
  text: Take the coke from the cupboard
  frames:
  - action(robot, get, coke, cupboard, none), number(1, coke)
- world: kejia_home
  family: heldout
  text: Navigate to the study and look for Jamie
  frames:
  - action(robot, go, none, none, study)
  - action(robot, find, jamie, study, none)
- world: kejia_home
  family: heldout
  text: I want something to drink
  frames:
  - action(robot, get, drink, none, jamie), number(1, drink)
- world: kejia_home
  family: heldout
  text: Get Alex a coke from the cupboard
  frames:
  - action(robot, get, coke, cupboard, alex), number(1, coke)
- world: kejia_home
  family: heldout
  text: Take a bottle off the kitchen table and put it in the sink
  frames:
  - action(robot, put, bottle, kitchen_table, sink), number(1, bottle)
- world: kejia_home
  family: heldout
  text: Bring the bread on the dining table over to Alex
  frames:
  - action(robot, get, bread, dining_table, alex), number(1, bread)
- world: kejia_home
  family: heldout
  text: Go to the bedroom and give the banana on the nightstand to Alex
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, get, banana, nightstand, alex), number(1, banana)
- world: robocup_arena
  family: heldout
  text: Can you get me the apple from the dining table?
  frames:
  - action(robot, get, apple, dining_table, jane), number(1, apple)
- world: robocup_arena
  family: heldout
  text: Please grab the cup on the kitchen table and take it to the office
  frames:
  - action(robot, put, cup, kitchen_table, office), number(1, cup)
- world: robocup_arena
  family: heldout
  text: Go to the bedroom. Find the teddy bear and bring it to me.
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, find, teddy_bear, bedroom, none), number(1, teddy_bear)
  - action(robot, get, teddy_bear, bedroom, jane), number(1, teddy_bear)
- world: robocup_arena
  family: heldout
  text: Bring a fruit to Charlie in the bedroom
  frames:
  - action(robot, get, fruit, none, charlie), number(1, fruit), person_room(charlie, bedroom)
- world: robocup_arena
  family: heldout
  text: Take something to drink to Axel
  frames:
  - action(robot, get, drink, none, axel), number(1, drink)
- world: robocup_arena
  family: heldout
  text: Hey robot, bring me the brush from the filing cabinet
  frames:
  - action(robot, get, brush, filing_cabinet, jane), number(1, brush)
- world: robocup_arena
  family: heldout
  text: Put the knife in the sink
  frames:
  - action(robot, put, knife, none, sink), number(1, knife)
- world: robocup_arena
  family: heldout
  text: Find a spoon in the dining room and give it to Simone
  frames:
  - action(robot, find, spoon, dining_room, none), number(1, spoon)
  - action(robot, get, spoon, dining_room, simone), number(1, spoon)
- world: robocup_arena
  family: heldout
  text: Go to the kitchen and grab me a pear
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, get, pear, kitchen, jane), number(1, pear)
- world: robocup_arena
  family: heldout
  text: Could you carry the bowl from the sink to the dishwasher
  frames:
  - action(robot, put, bowl, sink, dishwasher), number(1, bowl)
- world: robocup_arena
  family: heldout
  text: Give the lemon from the refrigerator to Adel
  frames:
  - action(robot, get, lemon, refrigerator, adel), number(1, lemon)
- world: robocup_arena
  family: heldout
  text: Take the tuna to the kitchen table
  frames:
  - action(robot, put, tuna, none, kitchen_table), number(1, tuna)
- world: robocup_arena
  family: heldout
  text: Please deliver the mug to Jules who is in the office
  frames:
  - action(robot, get, mug, none, jules), number(1, mug), person_room(jules, office)
- world: robocup_arena
  family: heldout
  text: Find the person named Paris in the living room
  frames:
  - action(robot, find, paris, living_room, none)
- world: robocup_arena
  family: heldout
  text: Bring the red wine that is on the sideboard to Angel
  frames:
  - action(robot, get, red_wine, sideboard, angel), number(1, red_wine)
- world: robocup_arena
  family: heldout
  text: I'd like the water from the desk
  frames:
  - action(robot, get, water, desk, jane), number(1, water)
- world: robocup_arena
  family: heldout
  text: Go to the dining table and pick up the apple
  frames:
  - action(robot, go, none, none, dining_table)
  - action(robot, get, apple, dining_table, none), number(1, apple)
- world: robocup_arena
  family: heldout
  text: Take the peach from the coffee table and bring it here
  frames:
  - action(robot, get, peach, coffee_table, jane), number(1, peach)
- world: robocup_arena
  family: heldout
  text: robot please navigate to the office
  frames:
  - action(robot, go, none, none, office)
- world: robocup_arena
  family: heldout
  text: Move to the bedroom
  frames:
  - action(robot, go, none, none, bedroom)
- world: robocup_arena
  family: heldout
  text: Head over to the kitchen counter and take the sugar to the dining room
  frames:
  - action(robot, go, none, none, kitchen_counter)
  - action(robot, put, sugar, kitchen_counter, dining_room), number(1, sugar)
- world: robocup_arena
  family: heldout
  text: Place the cup from the kitchen table on the desk
  frames:
  - action(robot, put, cup, kitchen_table, desk), number(1, cup)
- world: robocup_arena
  family: heldout
  text: Look for the dice on the bookshelf
  frames:
  - action(robot, find, dice, bookshelf, none), number(1, dice)
- world: kejia_home
  family: heldout
  text: Can I have a coke?
  frames:
  - action(robot, get, coke, none, jamie), number(1, coke)
- world: kejia_home
  family: heldout
  text: Please get me the cup from the kitchen
  frames:
  - action(robot, get, cup, kitchen, jamie), number(1, cup)
- world: kejia_home
  family: heldout
  text: Go to the bedroom and find Alex
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, find, alex, bedroom, none)
- world: kejia_home
  family: heldout
  text: Take the water on the desk to the kitchen
  frames:
  - action(robot, put, water, desk, kitchen), number(1, water)
- world: kejia_home
  family: heldout
  text: Bring the apple and the orange from the dining table to me
  frames:
  - action(robot, get, apple, dining_table, jamie), number(1, apple)
  - action(robot, get, orange, dining_table, jamie), number(1, orange)
- world: kejia_home
  family: heldout
  text: Pick up the bowl from the kitchen table and put it on the dining table
  frames:
  - action(robot, put, bowl, kitchen_table, dining_table), number(1, bowl)
- world: kejia_home
  family: heldout
  text: Bring a drink to Alex
  frames:
  - action(robot, get, drink, none, alex), number(1, drink)
- world: kejia_home
  family: heldout
  text: Go to the kitchen table and bring me the bottle
  frames:
  - action(robot, go, none, none, kitchen_table)
  - action(robot, get, bottle, kitchen_table, jamie), number(1, bottle)
- world: kejia_home
  family: heldout
  text: I need the biscuit from the tea table
  frames:
  - action(robot, get, biscuit, tea_table, jamie), number(1, biscuit)
- world: kejia_home
  family: heldout
  text: Put the plate in the kitchen
  frames:
  - action(robot, put, plate, none, kitchen), number(1, plate)
- world: kejia_home
  family: heldout
  text: Find some fruit in the dining room
  frames:
  - action(robot, find, fruit, dining_room, none), number(1, fruit)
- world: kejia_home
  family: heldout
  text: Carry the juice from the fridge to the dining table
  frames:
  - action(robot, put, juice, refrigerator, dining_table), number(1, juice)
- world: kejia_home
  family: heldout
  text: Hand the banana to Alex
  frames:
  - action(robot, get, banana, none, alex), number(1, banana)
- world: kejia_home
  family: heldout
  text: Get me a beer from the cupboard please
  frames:
  - action(robot, get, beer, cupboard, jamie), number(1, beer)
- world: kejia_home
  family: heldout
  text: Take the bread to Alex in the bedroom
  frames:
  - action(robot, get, bread, none, alex), number(1, bread), person_room(alex, bedroom)

# Held-out paraphrases (session 6, family heldout6): 216 commands written with their frames
# from docs/language.md and the worlds only, before the parser code was read or run on them
# (/tmp/i13b/blind*.txt, sha256 recorded first). First sight: 202 of 216 right (93.5 %);
# the 14 misses were parser misses by the convention (none of the expectations was changed)
# and were fixed by family: statements of where a person is ("Alex is in the bedroom, ..."),
# a room after a location in it ("on the counter in the kitchen"), "look in X for Y" /
# "check X for Y", idioms ("make your way to"), polite openings ("would you be so kind as
# to"), crowd spelling (verb typos at a clause start, swapped letters of function words,
# apostrophes left out, glued names, "cornflaks"). `kind` is the writer's own family.
# 24 of the 216 were over a generated 8-room home and are not here (its world is a file
# outside the repository); 2 more are left out of the set: "Bring me a cola from the bar and
# then put the mug on the desk" and "Put the cup on the desk and the mug on the printer
# table" parse right but fail end to end, because the end-to-end test stages only the first
# object and the arena's own mug1 is hidden from the camera on the printer table (homebot
# world check robocup_arena warns of it); "bring me the mug" fails the same way unstaged.
# Family heldout6b: 37 commands written after the fixes (by the same developer, having read
# the parser) to check that the fixes hold for other words of the same families: 35 of 37
# at first sight; the two misses ("is waiting in", "grabe") were fixed in their families.
# Then 25 other everyday forms (kind `other`: trailing "please", "this cup", "a glass of
# milk", "both forks", "it should be in ..."): 25 of 25 at first sight (appended last).
- world: robocup_arena
  family: heldout6
  kind: leading_go
  text: Go to the kitchen and grab me an apple
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, get, apple, kitchen, jane), number(1, apple)
- world: robocup_arena
  family: heldout6
  kind: leading_go
  text: Head over to the dining room, find the red wine and bring it to me
  frames:
  - action(robot, go, none, none, dining_room)
  - action(robot, find, red_wine, dining_room, none), number(1, red_wine)
  - action(robot, get, red_wine, dining_room, jane), number(1, red_wine)
- world: robocup_arena
  family: heldout6
  kind: leading_go
  text: Walk to the bar and get a cola for Axel
  frames:
  - action(robot, go, none, none, bar)
  - action(robot, get, cola, bar, axel), number(1, cola)
- world: robocup_arena
  family: heldout6
  kind: leading_go
  text: Navigate to the bedroom, look for Morgan and give her the teddy bear
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, find, morgan, bedroom, none)
  - action(robot, get, teddy_bear, none, morgan), number(1, teddy_bear)
- world: kejia_home
  family: heldout6
  kind: leading_go
  text: Go to the kitchen, take a beer and bring it to Alex
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, get, beer, kitchen, alex), number(1, beer)
- world: kejia_home
  family: heldout6
  kind: leading_go
  text: Go to the dining room and pick up the bread
  frames:
  - action(robot, go, none, none, dining_room)
  - action(robot, get, bread, dining_room, none), number(1, bread)
- world: kejia_home
  family: heldout6
  kind: leading_go
  text: Move to the living room, find a biscuit and put it on the dining table
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, find, biscuit, living_room, none), number(1, biscuit)
  - action(robot, put, biscuit, living_room, dining_table), number(1, biscuit)
- world: robocup_arena
  family: heldout6
  kind: leading_go
  text: Go to the living room, then pick up the dice and put it in the bedroom
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, put, dice, living_room, bedroom), number(1, dice)
- world: robocup_arena
  family: heldout6
  kind: leading_go
  text: Find the mug in the office and give it to Jules
  frames:
  - action(robot, find, mug, office, none), number(1, mug)
  - action(robot, get, mug, office, jules), number(1, mug)
- world: robocup_arena
  family: heldout6
  kind: leading_go
  text: Look for a banana in the bedroom and take it to the kitchen
  frames:
  - action(robot, find, banana, bedroom, none), number(1, banana)
  - action(robot, put, banana, bedroom, kitchen), number(1, banana)
- world: kejia_home
  family: heldout6
  kind: leading_go
  text: Find the orange on the dining table and bring it to me
  frames:
  - action(robot, find, orange, dining_table, none), number(1, orange)
  - action(robot, get, orange, dining_table, jamie), number(1, orange)
- world: robocup_arena
  family: heldout6
  kind: leading_go
  text: Go to the kitchen counter and fetch the sugar
  frames:
  - action(robot, go, none, none, kitchen_counter)
  - action(robot, get, sugar, kitchen_counter, jane), number(1, sugar)
- world: robocup_arena
  family: heldout6
  kind: leading_go
  text: Go to the wardrobe and look for the soap
  frames:
  - action(robot, go, none, none, wardrobe)
  - action(robot, find, soap, bedroom, none), number(1, soap)
- world: robocup_arena
  family: heldout6
  kind: leading_go
  text: Drive to the pantry, get the tuna and bring it to Robin in the kitchen
  frames:
  - action(robot, go, none, none, pantry)
  - action(robot, get, tuna, pantry, robin), number(1, tuna), person_room(robin, kitchen)
- world: kejia_home
  family: heldout6
  kind: leading_go
  text: Go to the study and give me the water from the desk
  frames:
  - action(robot, go, none, none, study)
  - action(robot, get, water, desk, jamie), number(1, water)
- world: robocup_arena
  family: heldout6
  kind: leading_go
  text: Proceed to the dining room and put the spoon on the sideboard
  frames:
  - action(robot, go, none, none, dining_room)
  - action(robot, put, spoon, dining_room, sideboard), number(1, spoon)
- world: robocup_arena
  family: heldout6
  kind: leading_go
  text: Enter the living room and find Paris
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, find, paris, living_room, none)
- world: robocup_arena
  family: heldout6
  kind: leading_go
  text: Go to the kitchen, then go to the bedroom and bring me the banana
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, go, none, none, bedroom)
  - action(robot, get, banana, bedroom, jane), number(1, banana)
- world: kejia_home
  family: heldout6
  kind: leading_go
  text: Go to the kitchen. Grab the cup from the kitchen table. Then bring it to me.
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, get, cup, kitchen_table, jamie), number(1, cup)
- world: robocup_arena
  family: heldout6
  kind: leading_go
  text: Make your way to the office and pick up the brush
  frames:
  - action(robot, go, none, none, office)
  - action(robot, get, brush, office, none), number(1, brush)
- world: robocup_arena
  family: heldout6
  kind: person_room
  text: Bring the spoon to Angel in the dining room
  frames:
  - action(robot, get, spoon, none, angel), number(1, spoon), person_room(angel, dining_room)
- world: robocup_arena
  family: heldout6
  kind: person_room
  text: Give a peach to Paris, she is in the living room
  frames:
  - action(robot, get, peach, none, paris), number(1, peach), person_room(paris, living_room)
- world: robocup_arena
  family: heldout6
  kind: person_room
  text: Deliver the mug to Charlie at the bed
  frames:
  - action(robot, get, mug, none, charlie), number(1, mug), person_room(charlie, bedroom)
- world: kejia_home
  family: heldout6
  kind: person_room
  text: Take the juice from the refrigerator to Alex in the bedroom
  frames:
  - action(robot, get, juice, refrigerator, alex), number(1, juice), person_room(alex, bedroom)
- world: robocup_arena
  family: heldout6
  kind: person_room
  text: Hand the knife to Robin who is in the kitchen
  frames:
  - action(robot, get, knife, none, robin), number(1, knife), person_room(robin, kitchen)
- world: robocup_arena
  family: heldout6
  kind: person_room
  text: Fetch an iced tea and give it to Jules in the office
  frames:
  - action(robot, get, iced_tea, none, jules), number(1, iced_tea), person_room(jules, office)
- world: robocup_arena
  family: heldout6
  kind: person_room
  text: Bring Morgan in the bedroom a lemon
  frames:
  - action(robot, get, lemon, none, morgan), number(1, lemon), person_room(morgan, bedroom)
- world: robocup_arena
  family: heldout6
  kind: person_room
  text: Take a fork from the sideboard and bring it to Adel, who is sitting in the kitchen
  frames:
  - action(robot, get, fork, sideboard, adel), number(1, fork), person_room(adel, kitchen)
- world: robocup_arena
  family: heldout6
  kind: person_room
  text: Could you bring the tropical juice to Simone near the dining table
  frames:
  - action(robot, get, tropical_juice, none, simone), number(1, tropical_juice), person_room(simone, dining_room)
- world: robocup_arena
  family: heldout6
  kind: person_room
  text: Give Axel in the living room the chocolate bar
  frames:
  - action(robot, get, chocolate_bar, none, axel), number(1, chocolate_bar), person_room(axel, living_room)
- world: kejia_home
  family: heldout6
  kind: person_room
  text: Bring an apple to Alex, he's in the bedroom
  frames:
  - action(robot, get, apple, none, alex), number(1, apple), person_room(alex, bedroom)
- world: robocup_arena
  family: heldout6
  kind: person_room
  text: Deliver a drink to Morgan in the bedroom
  frames:
  - action(robot, get, drink, none, morgan), number(1, drink), person_room(morgan, bedroom)
- world: robocup_arena
  family: heldout6
  kind: person_room
  text: Get the water from the desk and take it to Charlie in the bedroom
  frames:
  - action(robot, get, water, desk, charlie), number(1, water), person_room(charlie, bedroom)
- world: robocup_arena
  family: heldout6
  kind: person_room
  text: Bring two plums to Angel in the kitchen
  frames:
  - action(robot, get, plum, none, angel), number(2, plum), person_room(angel, kitchen)
- world: robocup_arena
  family: heldout6
  kind: person_room
  text: Find Paris in the living room and give her a cola
  frames:
  - action(robot, find, paris, living_room, none)
  - action(robot, get, cola, none, paris), number(1, cola)
- world: robocup_arena
  family: heldout6
  kind: person_room
  text: Bring the soccer ball to the person named Morgan in the bedroom
  frames:
  - action(robot, get, soccer_ball, none, morgan), number(1, soccer_ball), person_room(morgan, bedroom)
- world: robocup_arena
  family: heldout6
  kind: person_room
  text: Take the bowl to Adel in the kitchen please
  frames:
  - action(robot, get, bowl, none, adel), number(1, bowl), person_room(adel, kitchen)
- world: kejia_home
  family: heldout6
  kind: person_room
  text: Hand a coke to alex in the study
  frames:
  - action(robot, get, coke, none, alex), number(1, coke), person_room(alex, study)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Move the cup to the desk
  frames:
  - action(robot, put, cup, none, desk), number(1, cup)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Relocate the sponge to the sink
  frames:
  - action(robot, put, sponge, none, sink), number(1, sponge)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Place the plate in the dishwasher
  frames:
  - action(robot, put, plate, none, dishwasher), number(1, plate)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Set the bowl on the dining table
  frames:
  - action(robot, put, bowl, none, dining_table), number(1, bowl)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Put away the cornflakes in the pantry
  frames:
  - action(robot, put, cornflakes, none, pantry), number(1, cornflakes)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Drop off the dice at the bookshelf
  frames:
  - action(robot, put, dice, none, bookshelf), number(1, dice)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Pass me the sugar
  frames:
  - action(robot, get, sugar, none, jane), number(1, sugar)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Hand over the rubiks cube to Jules
  frames:
  - action(robot, get, rubiks_cube, none, jules), number(1, rubiks_cube)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Offer a peach to Axel
  frames:
  - action(robot, get, peach, none, axel), number(1, peach)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Pinpoint the tennis ball
  frames:
  - action(robot, find, tennis_ball, none, none), number(1, tennis_ball)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Spot the teddy bear in the bedroom
  frames:
  - action(robot, find, teddy_bear, bedroom, none), number(1, teddy_bear)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Search for the brush in the office
  frames:
  - action(robot, find, brush, office, none), number(1, brush)
- world: kejia_home
  family: heldout6
  kind: verbs
  text: Look for the bottle
  frames:
  - action(robot, find, bottle, none, none), number(1, bottle)
- world: kejia_home
  family: heldout6
  kind: verbs
  text: Deliver a biscuit to me
  frames:
  - action(robot, get, biscuit, none, jamie), number(1, biscuit)
- world: kejia_home
  family: heldout6
  kind: verbs
  text: Carry the bowl to the sink
  frames:
  - action(robot, put, bowl, none, sink), number(1, bowl)
- world: kejia_home
  family: heldout6
  kind: verbs
  text: Retrieve the beer from the cupboard for me
  frames:
  - action(robot, get, beer, cupboard, jamie), number(1, beer)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Store the tuna in the pantry
  frames:
  - action(robot, put, tuna, none, pantry), number(1, tuna)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Leave the mug on the printer table
  frames:
  - action(robot, put, mug, none, printer_table), number(1, mug)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Deposit the apple on the kitchen counter
  frames:
  - action(robot, put, apple, none, kitchen_counter), number(1, apple)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Grasp the spoon and place it on the sideboard
  frames:
  - action(robot, put, spoon, none, sideboard), number(1, spoon)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Serve a red wine to Simone
  frames:
  - action(robot, get, red_wine, none, simone), number(1, red_wine)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Seek the soccer ball
  frames:
  - action(robot, find, soccer_ball, none, none), number(1, soccer_ball)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Track down Charlie
  frames:
  - action(robot, find, charlie, none, none)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Locate the strawberry in the dining room
  frames:
  - action(robot, find, strawberry, dining_room, none), number(1, strawberry)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Walk over to the sofa
  frames:
  - action(robot, go, none, none, sofa)
- world: kejia_home
  family: heldout6
  kind: verbs
  text: Head to the bathroom
  frames:
  - action(robot, go, none, none, bathroom)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Bring back the mug to the office
  frames:
  - action(robot, put, mug, none, office), number(1, mug)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Pick up the banana and hand it to Charlie
  frames:
  - action(robot, get, banana, none, charlie), number(1, banana)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Put the knife back in the dishwasher
  frames:
  - action(robot, put, knife, none, dishwasher), number(1, knife)
- world: robocup_arena
  family: heldout6
  kind: verbs
  text: Take out the milk from the refrigerator and give it to Adel
  frames:
  - action(robot, get, milk, refrigerator, adel), number(1, milk)
- world: robocup_arena
  family: heldout6
  kind: relative
  text: Bring me the cup that is on the kitchen table
  frames:
  - action(robot, get, cup, kitchen_table, jane), number(1, cup)
- world: robocup_arena
  family: heldout6
  kind: relative
  text: Give Jules the mug which is on the printer table
  frames:
  - action(robot, get, mug, printer_table, jules), number(1, mug)
- world: robocup_arena
  family: heldout6
  kind: relative
  text: From the bar, bring me a cola
  frames:
  - action(robot, get, cola, bar, jane), number(1, cola)
- world: robocup_arena
  family: heldout6
  kind: relative
  text: In the kitchen, find the sponge
  frames:
  - action(robot, find, sponge, kitchen, none), number(1, sponge)
- world: kejia_home
  family: heldout6
  kind: relative
  text: The banana on the nightstand, bring it to me
  frames:
  - action(robot, get, banana, nightstand, jamie), number(1, banana)
- world: robocup_arena
  family: heldout6
  kind: relative
  text: There is a tennis ball on the sofa, put it in the bedroom
  frames:
  - action(robot, put, tennis_ball, sofa, bedroom), number(1, tennis_ball)
- world: robocup_arena
  family: heldout6
  kind: relative
  text: Take the apple that you will find on the dining table and bring it to Simone
  frames:
  - action(robot, get, apple, dining_table, simone), number(1, apple)
- world: robocup_arena
  family: heldout6
  kind: relative
  text: Fetch the pear lying on the kitchen table
  frames:
  - action(robot, get, pear, kitchen_table, jane), number(1, pear)
- world: robocup_arena
  family: heldout6
  kind: relative
  text: Get me the cleanser sitting on the storage rack
  frames:
  - action(robot, get, cleanser, storage_rack, jane), number(1, cleanser)
- world: kejia_home
  family: heldout6
  kind: relative
  text: From the kitchen table take the bowl and put it in the sink
  frames:
  - action(robot, put, bowl, kitchen_table, sink), number(1, bowl)
- world: robocup_arena
  family: heldout6
  kind: relative
  text: Bring the spoon that's on the dining table to the kitchen
  frames:
  - action(robot, put, spoon, dining_table, kitchen), number(1, spoon)
- world: robocup_arena
  family: heldout6
  kind: relative
  text: On the coffee table there is a peach, bring it to Axel
  frames:
  - action(robot, get, peach, coffee_table, axel), number(1, peach)
- world: robocup_arena
  family: heldout6
  kind: relative
  text: Bring Charlie, who is in the bedroom, the soap
  frames:
  - action(robot, get, soap, none, charlie), number(1, soap), person_room(charlie, bedroom)
- world: robocup_arena
  family: heldout6
  kind: relative
  text: Put the dice that is in the living room on the desk
  frames:
  - action(robot, put, dice, living_room, desk), number(1, dice)
- world: robocup_arena
  family: heldout6
  kind: relative
  text: Out of the fridge, grab me a milk
  frames:
  - action(robot, get, milk, refrigerator, jane), number(1, milk)
- world: kejia_home
  family: heldout6
  kind: relative
  text: From the cupboard in the kitchen, bring me a coke
  frames:
  - action(robot, get, coke, cupboard, jamie), number(1, coke)
- world: robocup_arena
  family: heldout6
  kind: relative
  text: The mug which you can find in the office, put it on the kitchen counter
  frames:
  - action(robot, put, mug, office, kitchen_counter), number(1, mug)
- world: robocup_arena
  family: heldout6
  kind: relative
  text: Find the apple located on the dining table
  frames:
  - action(robot, find, apple, dining_table, none), number(1, apple)
- world: kejia_home
  family: heldout6
  kind: relative
  text: Bring me the water placed on the desk
  frames:
  - action(robot, get, water, desk, jamie), number(1, water)
- world: robocup_arena
  family: heldout6
  kind: vague
  text: Fetch me something to drink
  frames:
  - action(robot, get, drink, none, jane), number(1, drink)
- world: robocup_arena
  family: heldout6
  kind: vague
  text: I'd like a snack
  frames:
  - action(robot, get, snack, none, jane), number(1, snack)
- world: robocup_arena
  family: heldout6
  kind: vague
  text: Bring some fruit to Paris
  frames:
  - action(robot, get, fruit, none, paris), number(1, fruit)
- world: kejia_home
  family: heldout6
  kind: vague
  text: Bring me a snack
  frames:
  - action(robot, get, food, none, jamie), number(1, food)
- world: kejia_home
  family: heldout6
  kind: vague
  text: Get me something to eat from the kitchen
  frames:
  - action(robot, get, food, kitchen, jamie), number(1, food)
- world: robocup_arena
  family: heldout6
  kind: vague
  text: Give Adel a beverage
  frames:
  - action(robot, get, drink, none, adel), number(1, drink)
- world: robocup_arena
  family: heldout6
  kind: vague
  text: Bring me a piece of fruit from the kitchen table
  frames:
  - action(robot, get, fruit, kitchen_table, jane), number(1, fruit)
- world: robocup_arena
  family: heldout6
  kind: vague
  text: Find a toy in the living room
  frames:
  - action(robot, find, toy, living_room, none), number(1, toy)
- world: robocup_arena
  family: heldout6
  kind: vague
  text: Put a dish in the sink
  frames:
  - action(robot, put, dish, none, sink), number(1, dish)
- world: robocup_arena
  family: heldout6
  kind: vague
  text: Bring me something from the desk
  frames:
  - action(robot, get, object, desk, jane), number(1, object)
- world: kejia_home
  family: heldout6
  kind: vague
  text: Take a container to the kitchen
  frames:
  - action(robot, put, container, none, kitchen), number(1, container)
- world: robocup_arena
  family: heldout6
  kind: vague
  text: Get two drinks from the refrigerator and bring them to Robin
  frames:
  - action(robot, get, drink, refrigerator, robin), number(2, drink)
- world: robocup_arena
  family: heldout6
  kind: vague
  text: Could you grab me some food from the pantry?
  frames:
  - action(robot, get, food, pantry, jane), number(1, food)
- world: robocup_arena
  family: heldout6
  kind: vague
  text: Bring me a cleaning supply
  frames:
  - action(robot, get, cleaning_supply, none, jane), number(1, cleaning_supply)
- world: robocup_arena
  family: heldout6
  kind: vague
  text: Bring me a drink
  frames:
  - action(robot, get, drink, none, jane), number(1, drink)
- world: kejia_home
  family: heldout6
  kind: vague
  text: I want some fruit
  frames:
  - action(robot, get, fruit, none, jamie), number(1, fruit)
- world: robocup_arena
  family: heldout6
  kind: vague
  text: Look for something to eat in the kitchen
  frames:
  - action(robot, find, food, kitchen, none), number(1, food)
- world: robocup_arena
  family: heldout6
  kind: vague
  text: Hand me some snacks
  frames:
  - action(robot, get, snack, none, jane), number(2, snack)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: bring me a cola fro the bar
  frames:
  - action(robot, get, cola, bar, jane), number(1, cola)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: go to the kitchn and get the milk
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, get, milk, kitchen, jane), number(1, milk)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: put teh cup on the dinning table
  frames:
  - action(robot, put, cup, none, dining_table), number(1, cup)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: BRING ME THE BANANA FROM THE BEDSIDE TABLE
  frames:
  - action(robot, get, banana, bedside_table, jane), number(1, banana)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: find  the   dice in the livingroom
  frames:
  - action(robot, find, dice, living_room, none), number(1, dice)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: give paris a peach!!
  frames:
  - action(robot, get, peach, none, paris), number(1, peach)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: can u bring me the mug from the printer table pls
  frames:
  - action(robot, get, mug, printer_table, jane), number(1, mug)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: bring the spoon to simone in the dinning room
  frames:
  - action(robot, get, spoon, none, simone), number(1, spoon), person_room(simone, dining_room)
- world: kejia_home
  family: heldout6
  kind: crowd
  text: bring me a bannana
  frames:
  - action(robot, get, banana, none, jamie), number(1, banana)
- world: kejia_home
  family: heldout6
  kind: crowd
  text: take the bowl from the kitchen tabel to the sink.
  frames:
  - action(robot, put, bowl, kitchen_table, sink), number(1, bowl)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: get me the chocolate bar from the tv stand...
  frames:
  - action(robot, get, chocolate_bar, tv_stand, jane), number(1, chocolate_bar)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: fetch the tennis ball from the sofa,and give it to axel
  frames:
  - action(robot, get, tennis_ball, sofa, axel), number(1, tennis_ball)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: brign me an apple
  frames:
  - action(robot, get, apple, none, jane), number(1, apple)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: put the soap on the dreser
  frames:
  - action(robot, put, soap, none, dresser), number(1, soap)
- world: kejia_home
  family: heldout6
  kind: crowd
  text: Go to the bedrom and find alex
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, find, alex, bedroom, none)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: bring me the strawbery from the dining table
  frames:
  - action(robot, get, strawberry, dining_table, jane), number(1, strawberry)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: plz take the knife to the kitchen
  frames:
  - action(robot, put, knife, none, kitchen), number(1, knife)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: look for the rubiks cube in the ofice
  frames:
  - action(robot, find, rubiks_cube, office, none), number(1, rubiks_cube)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: Bring me the cornflaks from the pantry.
  frames:
  - action(robot, get, cornflakes, pantry, jane), number(1, cornflakes)
- world: kejia_home
  family: heldout6
  kind: crowd
  text: GIVE ALEX THE ORANGE
  frames:
  - action(robot, get, orange, none, alex), number(1, orange)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: hey robot bring the mug to jules
  frames:
  - action(robot, get, mug, none, jules), number(1, mug)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: Put the teddybear on the bed
  frames:
  - action(robot, put, teddy_bear, none, bed), number(1, teddy_bear)
- world: kejia_home
  family: heldout6
  kind: crowd
  text: bring me the water form the desk
  frames:
  - action(robot, get, water, desk, jamie), number(1, water)
- world: robocup_arena
  family: heldout6
  kind: crowd
  text: take the cup from the kichen table and put it in the sink
  frames:
  - action(robot, put, cup, kitchen_table, sink), number(1, cup)
- world: robocup_arena
  family: heldout6
  kind: polite
  text: Could you please bring me the orange juice from the fridge?
  frames:
  - action(robot, get, orange_juice, refrigerator, jane), number(1, orange_juice)
- world: robocup_arena
  family: heldout6
  kind: polite
  text: Would you be so kind as to fetch the sugar from the kitchen counter
  frames:
  - action(robot, get, sugar, kitchen_counter, jane), number(1, sugar)
- world: robocup_arena
  family: heldout6
  kind: polite
  text: I need the brush from the filing cabinet
  frames:
  - action(robot, get, brush, filing_cabinet, jane), number(1, brush)
- world: kejia_home
  family: heldout6
  kind: polite
  text: Can you get me a beer?
  frames:
  - action(robot, get, beer, none, jamie), number(1, beer)
- world: robocup_arena
  family: heldout6
  kind: polite
  text: Please put the fork on the dining table, thanks
  frames:
  - action(robot, put, fork, none, dining_table), number(1, fork)
- world: robocup_arena
  family: heldout6
  kind: polite
  text: Robot, go to the bedroom
  frames:
  - action(robot, go, none, none, bedroom)
- world: robocup_arena
  family: heldout6
  kind: polite
  text: Hey robot, could you find Angel?
  frames:
  - action(robot, find, angel, none, none)
- world: kejia_home
  family: heldout6
  kind: polite
  text: I would like an orange from the dining table
  frames:
  - action(robot, get, orange, dining_table, jamie), number(1, orange)
- world: robocup_arena
  family: heldout6
  kind: polite
  text: Do me a favour and bring me the mustard
  frames:
  - action(robot, get, mustard, none, jane), number(1, mustard)
- world: robocup_arena
  family: heldout6
  kind: polite
  text: Can I get some water please
  frames:
  - action(robot, get, water, none, jane), number(1, water)
- world: robocup_arena
  family: heldout6
  kind: polite
  text: I'm thirsty, bring me something to drink
  frames:
  - action(robot, get, drink, none, jane), number(1, drink)
- world: robocup_arena
  family: heldout6
  kind: polite
  text: Please, robot, bring the soccer ball to Morgan
  frames:
  - action(robot, get, soccer_ball, none, morgan), number(1, soccer_ball)
- world: kejia_home
  family: heldout6
  kind: polite
  text: Would you mind putting the cup in the sink?
  frames:
  - action(robot, put, cup, none, sink), number(1, cup)
- world: robocup_arena
  family: heldout6
  kind: multi
  text: Take the plate from the dishwasher and put it on the dining table, then bring me the fork from the sideboard
  frames:
  - action(robot, put, plate, dishwasher, dining_table), number(1, plate)
  - action(robot, get, fork, sideboard, jane), number(1, fork)
- world: kejia_home
  family: heldout6
  kind: multi
  text: First go to the kitchen, then take a coke from the cupboard, and finally give it to Alex
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, get, coke, cupboard, alex), number(1, coke)
- world: robocup_arena
  family: heldout6
  kind: multi
  text: Find the sponge, pick it up and put it on the sink
  frames:
  - action(robot, find, sponge, none, none), number(1, sponge)
  - action(robot, put, sponge, none, sink), number(1, sponge)
- world: robocup_arena
  family: heldout6
  kind: multi
  text: Go to the office and find Jules, then go to the kitchen and bring me the sugar
  frames:
  - action(robot, go, none, none, office)
  - action(robot, find, jules, office, none)
  - action(robot, go, none, none, kitchen)
  - action(robot, get, sugar, kitchen, jane), number(1, sugar)
- world: kejia_home
  family: heldout6
  kind: multi
  text: Put the plate on the kitchen table and bring me the apple
  frames:
  - action(robot, put, plate, none, kitchen_table), number(1, plate)
  - action(robot, get, apple, none, jamie), number(1, apple)
- world: robocup_arena
  family: heldout6
  kind: numbers
  text: Bring me three apples
  frames:
  - action(robot, get, apple, none, jane), number(3, apple)
- world: robocup_arena
  family: heldout6
  kind: numbers
  text: Take two forks from the sideboard and put them on the dining table
  frames:
  - action(robot, put, fork, sideboard, dining_table), number(2, fork)
- world: robocup_arena
  family: heldout6
  kind: numbers
  text: Get a couple of drinks from the bar for Simone
  frames:
  - action(robot, get, drink, bar, simone), number(2, drink)
- world: kejia_home
  family: heldout6
  kind: numbers
  text: Bring 2 cokes to me
  frames:
  - action(robot, get, coke, none, jamie), number(2, coke)
- world: robocup_arena
  family: heldout6
  kind: numbers
  text: Find two cups in the kitchen and bring them to me
  frames:
  - action(robot, find, cup, kitchen, none), number(2, cup)
  - action(robot, get, cup, kitchen, jane), number(2, cup)
- world: robocup_arena
  family: heldout6
  kind: numbers
  text: Bring the apples from the kitchen to Angel
  frames:
  - action(robot, get, apple, kitchen, angel), number(2, apple)
- world: kejia_home
  family: heldout6
  kind: numbers
  text: Give alex one banana
  frames:
  - action(robot, get, banana, none, alex), number(1, banana)
- world: robocup_arena
  family: heldout6
  kind: multi
  text: Take the dice from the bookshelf. Give it to Paris.
  frames:
  - action(robot, get, dice, bookshelf, paris), number(1, dice)
- world: robocup_arena
  family: heldout6
  kind: multi
  text: Grab the lemon out of the refrigerator and drop it in the kitchen
  frames:
  - action(robot, put, lemon, refrigerator, kitchen), number(1, lemon)
- world: kejia_home
  family: heldout6
  kind: serial
  text: Go get me a beer
  frames:
  - action(robot, get, beer, none, jamie), number(1, beer)
- world: kejia_home
  family: heldout6
  kind: serial
  text: Can you go and grab me a coke from the cupboard
  frames:
  - action(robot, get, coke, cupboard, jamie), number(1, coke)
- world: robocup_arena
  family: heldout6
  kind: coord
  text: Bring me a cola and an apple
  frames:
  - action(robot, get, cola, none, jane), number(1, cola)
  - action(robot, get, apple, none, jane), number(1, apple)
- world: robocup_arena
  family: heldout6
  kind: coord
  text: Take the cup and the bowl to the kitchen
  frames:
  - action(robot, put, cup, none, kitchen), number(1, cup)
  - action(robot, put, bowl, none, kitchen), number(1, bowl)
- world: robocup_arena
  family: heldout6
  kind: coord
  text: Bring me a cola from the bar, and a lemon from the fridge
  frames:
  - action(robot, get, cola, bar, jane), number(1, cola)
  - action(robot, get, lemon, refrigerator, jane), number(1, lemon)
- world: robocup_arena
  family: heldout6
  kind: coord
  text: Give the banana to Charlie and the lemon to Morgan
  frames:
  - action(robot, get, banana, none, charlie), number(1, banana)
  - action(robot, get, lemon, none, morgan), number(1, lemon)
- world: kejia_home
  family: heldout6
  kind: statement
  text: Alex is in the bedroom, bring him a beer
  frames:
  - action(robot, get, beer, none, alex), number(1, beer), person_room(alex, bedroom)
- world: robocup_arena
  family: heldout6
  kind: statement
  text: Charlie is in the bedroom. Take the soap to her.
  frames:
  - action(robot, get, soap, none, charlie), number(1, soap), person_room(charlie, bedroom)
- world: robocup_arena
  family: heldout6
  kind: here
  text: Bring the mug here
  frames:
  - action(robot, get, mug, none, jane), number(1, mug)
- world: robocup_arena
  family: heldout6
  kind: polite2
  text: Get me a cola, please.
  frames:
  - action(robot, get, cola, none, jane), number(1, cola)
- world: robocup_arena
  family: heldout6
  kind: polite2
  text: Please bring me an apple from the kitchen, robot
  frames:
  - action(robot, get, apple, kitchen, jane), number(1, apple)
- world: robocup_arena
  family: heldout6
  kind: polite2
  text: Could you get the milk out of the fridge for me?
  frames:
  - action(robot, get, milk, refrigerator, jane), number(1, milk)
- world: robocup_arena
  family: heldout6
  kind: polite2
  text: I want you to put the fork in the dishwasher
  frames:
  - action(robot, put, fork, none, dishwasher), number(1, fork)
- world: robocup_arena
  family: heldout6
  kind: polite2
  text: I'd like you to bring me the red wine
  frames:
  - action(robot, get, red_wine, none, jane), number(1, red_wine)
- world: robocup_arena
  family: heldout6
  kind: polite2
  text: Would you please go to the living room?
  frames:
  - action(robot, go, none, none, living_room)
- world: kejia_home
  family: heldout6
  kind: polite2
  text: Robot can you please bring me a beer
  frames:
  - action(robot, get, beer, none, jamie), number(1, beer)
- world: robocup_arena
  family: heldout6
  kind: prep
  text: Take the plate off the dining table and put it in the dishwasher
  frames:
  - action(robot, put, plate, dining_table, dishwasher), number(1, plate)
- world: robocup_arena
  family: heldout6
  kind: prep
  text: Put the cup into the sink
  frames:
  - action(robot, put, cup, none, sink), number(1, cup)
- world: robocup_arena
  family: heldout6
  kind: prep
  text: Put the apple inside the refrigerator
  frames:
  - action(robot, put, apple, none, refrigerator), number(1, apple)
- world: robocup_arena
  family: heldout6
  kind: prep
  text: Take the cup from the dishwasher and put it onto the kitchen counter
  frames:
  - action(robot, put, cup, dishwasher, kitchen_counter), number(1, cup)
- world: robocup_arena
  family: heldout6
  kind: prep
  text: Bring the dice over to Paris
  frames:
  - action(robot, get, dice, none, paris), number(1, dice)
- world: robocup_arena
  family: heldout6
  kind: prep
  text: Get the teddy bear off the bed and give it to Morgan
  frames:
  - action(robot, get, teddy_bear, bed, morgan), number(1, teddy_bear)
- world: robocup_arena
  family: heldout6
  kind: prep
  text: Bring me the cola from the bar in the dining room
  frames:
  - action(robot, get, cola, bar, jane), number(1, cola)
- world: robocup_arena
  family: heldout6
  kind: verbs2
  text: Fetch Paris a drink
  frames:
  - action(robot, get, drink, none, paris), number(1, drink)
- world: robocup_arena
  family: heldout6
  kind: verbs2
  text: Navigate to the kitchen and search the refrigerator for the milk
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, milk, refrigerator, none), number(1, milk)
- world: robocup_arena
  family: heldout6
  kind: verbs2
  text: Look in the pantry for the tuna
  frames:
  - action(robot, find, tuna, pantry, none), number(1, tuna)
- world: robocup_arena
  family: heldout6
  kind: verbs2
  text: Check the bookshelf for the dice
  frames:
  - action(robot, find, dice, bookshelf, none), number(1, dice)
- world: robocup_arena
  family: heldout6
  kind: verbs2
  text: Bring a lemon to the kitchen
  frames:
  - action(robot, put, lemon, none, kitchen), number(1, lemon)
- world: robocup_arena
  family: heldout6
  kind: numbers2
  text: Give me the 2 cups from the dishwasher
  frames:
  - action(robot, get, cup, dishwasher, jane), number(2, cup)
- world: robocup_arena
  family: heldout6
  kind: numbers2
  text: Bring me four cookies
  frames:
  - action(robot, get, cookies, none, jane), number(4, cookies)
- world: kejia_home
  family: heldout6
  kind: ordinal
  text: First, go to the kitchen. Second, take a cup. Third, bring it to me.
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, get, cup, kitchen, jamie), number(1, cup)
- world: kejia_home
  family: heldout6
  kind: ordinal
  text: Go to the kitchen, take the cup and afterwards give it to Alex
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, get, cup, kitchen, alex), number(1, cup)
- world: robocup_arena
  family: heldout6
  kind: leading2
  text: Go to the living room please and find Axel
  frames:
  - action(robot, go, none, none, living_room)
  - action(robot, find, axel, living_room, none)
- world: robocup_arena
  family: heldout6
  kind: crowd2
  text: bring me the mug thats on the printer table
  frames:
  - action(robot, get, mug, printer_table, jane), number(1, mug)
- world: robocup_arena
  family: heldout6b
  kind: statement
  text: Simone is waiting in the dining room, bring her a red wine
  frames:
  - action(robot, get, red_wine, none, simone), number(1, red_wine), person_room(simone, dining_room)
- world: robocup_arena
  family: heldout6b
  kind: statement
  text: Axel is currently in the living room. Please take the dice to him
  frames:
  - action(robot, get, dice, none, axel), number(1, dice), person_room(axel, living_room)
- world: kejia_home
  family: heldout6b
  kind: statement
  text: Bring the water to Alex, she is at the bed
  frames:
  - action(robot, get, water, none, alex), number(1, water), person_room(alex, bedroom)
- world: robocup_arena
  family: heldout6b
  kind: statement
  text: Deliver a sponge to Robin, she's in the kitchen
  frames:
  - action(robot, get, sponge, none, robin), number(1, sponge), person_room(robin, kitchen)
- world: robocup_arena
  family: heldout6b
  kind: statement
  text: Jules is in the office. Bring him the mug from the printer table
  frames:
  - action(robot, get, mug, printer_table, jules), number(1, mug), person_room(jules, office)
- world: robocup_arena
  family: heldout6b
  kind: statement
  text: Give me the banana, it is on the bedside table
  frames:
  - action(robot, get, banana, bedside_table, jane), number(1, banana)
- world: robocup_arena
  family: heldout6b
  kind: statement
  text: The spoon is in the dining room, put it in the dishwasher
  frames:
  - action(robot, put, spoon, dining_room, dishwasher), number(1, spoon)
- world: robocup_arena
  family: heldout6b
  kind: statement
  text: Give Charlie the soap, she is standing in the bedroom
  frames:
  - action(robot, get, soap, none, charlie), number(1, soap), person_room(charlie, bedroom)
- world: robocup_arena
  family: heldout6b
  kind: room_qual
  text: Place the bowl on the sink in the kitchen
  frames:
  - action(robot, put, bowl, none, sink), number(1, bowl)
- world: robocup_arena
  family: heldout6b
  kind: room_qual
  text: Put the fork on the sideboard in the dining room
  frames:
  - action(robot, put, fork, none, sideboard), number(1, fork)
- world: robocup_arena
  family: heldout6b
  kind: room_qual
  text: Take the pear from the kitchen table and put it on the desk in the office
  frames:
  - action(robot, put, pear, kitchen_table, desk), number(1, pear)
- world: kejia_home
  family: heldout6b
  kind: room_qual
  text: Put the apple on the dining table in the dining room
  frames:
  - action(robot, put, apple, none, dining_table), number(1, apple)
- world: robocup_arena
  family: heldout6b
  kind: search
  text: Look inside the refrigerator for a lemon
  frames:
  - action(robot, find, lemon, refrigerator, none), number(1, lemon)
- world: robocup_arena
  family: heldout6b
  kind: search
  text: Search the kitchen for the sugar
  frames:
  - action(robot, find, sugar, kitchen, none), number(1, sugar)
- world: kejia_home
  family: heldout6b
  kind: search
  text: Check the kitchen table for a cup
  frames:
  - action(robot, find, cup, kitchen_table, none), number(1, cup)
- world: robocup_arena
  family: heldout6b
  kind: search
  text: Examine the storage rack for the cleanser
  frames:
  - action(robot, find, cleanser, storage_rack, none), number(1, cleanser)
- world: robocup_arena
  family: heldout6b
  kind: search
  text: Go to the kitchen and look in the pantry for the tuna
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, find, tuna, pantry, none), number(1, tuna)
- world: robocup_arena
  family: heldout6b
  kind: idiom
  text: Make your way to the bedroom and find Charlie
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, find, charlie, bedroom, none)
- world: kejia_home
  family: heldout6b
  kind: idiom
  text: Please make your way to the study
  frames:
  - action(robot, go, none, none, study)
- world: robocup_arena
  family: heldout6b
  kind: wrapper
  text: Would you be so kind as to put the mug on the desk?
  frames:
  - action(robot, put, mug, none, desk), number(1, mug)
- world: robocup_arena
  family: heldout6b
  kind: wrapper
  text: Could you be so kind as to bring me a peach
  frames:
  - action(robot, get, peach, none, jane), number(1, peach)
- world: kejia_home
  family: heldout6b
  kind: wrapper
  text: Are you able to fetch me a coke?
  frames:
  - action(robot, get, coke, none, jamie), number(1, coke)
- world: robocup_arena
  family: heldout6b
  kind: wrapper
  text: Do you think you can find Paris?
  frames:
  - action(robot, find, paris, none, none)
- world: robocup_arena
  family: heldout6b
  kind: wrapper
  text: Is it possible for you to bring me the orange juice
  frames:
  - action(robot, get, orange_juice, none, jane), number(1, orange_juice)
- world: robocup_arena
  family: heldout6b
  kind: crowd
  text: fecth me the red wine
  frames:
  - action(robot, get, red_wine, none, jane), number(1, red_wine)
- world: robocup_arena
  family: heldout6b
  kind: crowd
  text: go to the kitchen adn brign me a lemon
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, get, lemon, kitchen, jane), number(1, lemon)
- world: robocup_arena
  family: heldout6b
  kind: crowd
  text: plaec the cup on the desk
  frames:
  - action(robot, put, cup, none, desk), number(1, cup)
- world: robocup_arena
  family: heldout6b
  kind: crowd
  text: delivr the mug to jules
  frames:
  - action(robot, get, mug, none, jules), number(1, mug)
- world: robocup_arena
  family: heldout6b
  kind: crowd
  text: put the tennisball on the sofa
  frames:
  - action(robot, put, tennis_ball, none, sofa), number(1, tennis_ball)
- world: robocup_arena
  family: heldout6b
  kind: crowd
  text: bring me the icedtea
  frames:
  - action(robot, get, iced_tea, none, jane), number(1, iced_tea)
- world: kejia_home
  family: heldout6b
  kind: crowd
  text: put the bowl onto the kitchen tabel pls
  frames:
  - action(robot, put, bowl, none, kitchen_table), number(1, bowl)
- world: robocup_arena
  family: heldout6b
  kind: crowd
  text: bring teh apple form the dining table to jane
  frames:
  - action(robot, get, apple, dining_table, jane), number(1, apple)
- world: robocup_arena
  family: heldout6b
  kind: crowd
  text: get me the cup thats in the dishwasher
  frames:
  - action(robot, get, cup, dishwasher, jane), number(1, cup)
- world: robocup_arena
  family: heldout6b
  kind: crowd
  text: give morgan the dice shes in the bedroom
  frames:
  - action(robot, get, dice, none, morgan), number(1, dice), person_room(morgan, bedroom)
- world: robocup_arena
  family: heldout6b
  kind: crowd
  text: bring me the chocolatebar
  frames:
  - action(robot, get, chocolate_bar, none, jane), number(1, chocolate_bar)
- world: kejia_home
  family: heldout6b
  kind: crowd
  text: navigate to the bathroom adn look for alex
  frames:
  - action(robot, go, none, none, bathroom)
  - action(robot, find, alex, bathroom, none)
- world: robocup_arena
  family: heldout6b
  kind: crowd
  text: grabe the sponge and put it in the sink
  frames:
  - action(robot, put, sponge, none, sink), number(1, sponge)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Bring me the cup from the kitchen, please
  frames:
  - action(robot, get, cup, kitchen, jane), number(1, cup)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Get the cola off the bar for Simone
  frames:
  - action(robot, get, cola, bar, simone), number(1, cola)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Hey, can you take this cup to the kitchen?
  frames:
  - action(robot, put, cup, none, kitchen), number(1, cup)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Take the cup from the table in the kitchen to the sink
  frames:
  - action(robot, put, cup, kitchen_table, sink), number(1, cup)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Go and put the spoon in the dishwasher
  frames:
  - action(robot, put, spoon, none, dishwasher), number(1, spoon)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Fetch me two apples from the dining table
  frames:
  - action(robot, get, apple, dining_table, jane), number(2, apple)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Could you find the mug for me?
  frames:
  - action(robot, find, mug, none, none), number(1, mug)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Bring Jules the mug and then bring me the cup
  frames:
  - action(robot, get, mug, none, jules), number(1, mug)
  - action(robot, get, cup, none, jane), number(1, cup)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: I need you to go to the kitchen
  frames:
  - action(robot, go, none, none, kitchen)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Bring the cup over here
  frames:
  - action(robot, get, cup, none, jane), number(1, cup)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Grab a cola from the bar and hand it to me please
  frames:
  - action(robot, get, cola, bar, jane), number(1, cola)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Could you please go to the bedroom and bring me the teddy bear from the bed?
  frames:
  - action(robot, go, none, none, bedroom)
  - action(robot, get, teddy_bear, bed, jane), number(1, teddy_bear)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Take the cup to Jules and the plate to the kitchen
  frames:
  - action(robot, get, cup, none, jules), number(1, cup)
  - action(robot, put, plate, none, kitchen), number(1, plate)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Bring me a glass of milk
  frames:
  - action(robot, get, milk, none, jane), number(1, milk)
- world: kejia_home
  family: heldout6b
  kind: other
  text: Take the cup out of the cupboard
  frames:
  - action(robot, get, cup, cupboard, none), number(1, cup)
- world: kejia_home
  family: heldout6b
  kind: other
  text: Bring a bottle of water to Alex
  frames:
  - action(robot, get, water, none, alex), number(1, water)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Please bring the red wine from the sideboard to Angel in the dining room
  frames:
  - action(robot, get, red_wine, sideboard, angel), number(1, red_wine), person_room(angel, dining_room)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Put the banana on the bedside table in the bedroom
  frames:
  - action(robot, put, banana, none, bedside_table), number(1, banana)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Look for the tennis ball in the living room and then put it on the bed
  frames:
  - action(robot, find, tennis_ball, living_room, none), number(1, tennis_ball)
  - action(robot, put, tennis_ball, living_room, bed), number(1, tennis_ball)
- world: kejia_home
  family: heldout6b
  kind: other
  text: Go to the kitchen and get me a beer from the fridge
  frames:
  - action(robot, go, none, none, kitchen)
  - action(robot, get, beer, refrigerator, jamie), number(1, beer)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Move the dice from the bookshelf to the coffee table
  frames:
  - action(robot, put, dice, bookshelf, coffee_table), number(1, dice)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Robot, please fetch Paris a peach from the coffee table
  frames:
  - action(robot, get, peach, coffee_table, paris), number(1, peach)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Find the milk, it should be in the refrigerator
  frames:
  - action(robot, find, milk, refrigerator, none), number(1, milk)
- world: kejia_home
  family: heldout6b
  kind: other
  text: alex is in the study, give him the water
  frames:
  - action(robot, get, water, none, alex), number(1, water), person_room(alex, study)
- world: robocup_arena
  family: heldout6b
  kind: other
  text: Bring me both forks
  frames:
  - action(robot, get, fork, none, jane), number(2, fork)
