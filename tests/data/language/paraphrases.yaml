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
