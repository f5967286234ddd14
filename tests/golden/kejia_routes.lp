#program base.
% domain kejia, compiled by homebot from kejia.hbd
% type hierarchy
thing(X) :- place(X).
place(X) :- location(X).
thing(X) :- agent(X).
agent(X) :- human(X).
place(X) :- human(X).
thing(X) :- object(X).
% constants
agent(robot).
bool(true).
bool(false).
% the initial state
holds(F,0) :- init(F).

#program step(t).
% pickup  (kejia.hbd:45:8)
possible(pickup(O,L,G),t) :- object(O), location(L), gripper(G), holds(empty(G),t-1), graspable(O), holds(isNear(robot,L),t-1), holds(isPlaced(O,L),t-1).
add(isHeld(O,robot),t) :- occ(pickup(O,L,G),t).
add(inHand(O,G),t) :- occ(pickup(O,L,G),t).
del(empty(G),t) :- occ(pickup(O,L,G),t).
del(isPlaced(O,L),t) :- occ(pickup(O,L,G),t).
pickup__O(O,t) :- occ(pickup(O,L,G),t).
del(inRoom(O,R),t) :- pickup__O(O,t), holds(inRoom(robot,R),t-1).
% putdown  (kejia.hbd:52:8)
possible(putdown(O,L,G),t) :- object(O), location(L), gripper(G), holds(inHand(O,G),t-1), holds(isNear(robot,L),t-1), isPlacement(L,true).
add(isPlaced(O,L),t) :- occ(putdown(O,L,G),t).
add(empty(G),t) :- occ(putdown(O,L,G),t).
del(inHand(O,G),t) :- occ(putdown(O,L,G),t).
del(isHeld(O,robot),t) :- occ(putdown(O,L,G),t).
putdown__O(O,t) :- occ(putdown(O,L,G),t).
add(inRoom(O,R),t) :- putdown__O(O,t), holds(inRoom(robot,R),t-1).
% give  (kejia.hbd:59:8)
possible(give(O,H,G),t) :- object(O), human(H), gripper(G), holds(inHand(O,G),t-1), holds(isNear(robot,H),t-1), human(H).
add(isHeld(O,H),t) :- occ(give(O,H,G),t).
add(empty(G),t) :- occ(give(O,H,G),t).
del(inHand(O,G),t) :- occ(give(O,H,G),t).
del(isHeld(O,robot),t) :- occ(give(O,H,G),t).
% findObj  (kejia.hbd:65:8)
possible(findObj(O,L),t) :- object(O), location(L), holds(assume(isPlaced(O,L)),t-1), object(O), holds(isNear(robot,L),t-1).
add(isPlaced(O,L),t) :- occ(findObj(O,L),t).
del(assume(isPlaced(O,L)),t) :- occ(findObj(O,L),t).
findObj__O(O,t) :- occ(findObj(O,L),t).
add(inRoom(O,R),t) :- findObj__O(O,t), holds(inRoom(robot,R),t-1).
% findPerson  (kejia.hbd:72:8)
possible(findPerson(H,L),t) :- human(H), location(L), holds(assume(isNear(H,L)),t-1), human(H), holds(isNear(robot,L),t-1).
add(isNear(H,L),t) :- occ(findPerson(H,L),t).
del(assume(isNear(H,L)),t) :- occ(findPerson(H,L),t).
findPerson__H(H,t) :- occ(findPerson(H,L),t).
add(inRoom(H,R),t) :- findPerson__H(H,t), holds(inRoom(robot,R),t-1).
% moveIn, compressed into routes from R1 to R2  (kejia.hbd:82:8)
moveIn_route__blocked(R1,R2,VARIANT__,t) :- holds(inRoom(robot,R1),t-1), needs(moveIn,R1,R2,VARIANT__,F__), not holds(F__,t-1).
possible(moveIn_route(R2,VARIANT__),t) :- holds(inRoom(robot,R1),t-1), reach(moveIn,R1,R2,VARIANT__,_), not moveIn_route__blocked(R1,R2,VARIANT__,t).
add(inRoom(robot,R2),t) :- occ(moveIn_route(R2,VARIANT__),t).
moveIn_route__(t) :- occ(moveIn_route(R2,VARIANT__),t).
del(inRoom(robot,R1),t) :- moveIn_route__(t), holds(inRoom(robot,R1),t-1).
del(isNear(robot,L),t) :- moveIn_route__(t), holds(isNear(robot,L),t-1).
route(moveIn,R1,R2,VARIANT__,t) :- occ(moveIn_route(R2,VARIANT__),t), holds(inRoom(robot,R1),t-1).
#minimize { C-1,t : route(moveIn,R1,R2,VARIANT__,t), reach(moveIn,R1,R2,VARIANT__,C) }.
% moveTo  (kejia.hbd:89:8)
possible(moveTo(L,R),t) :- place(L), room(R), holds(inRoom(robot,R),t-1), holds(inRoom(L,R),t-1), not holds(isNear(robot,L),t-1).
add(isNear(robot,L),t) :- occ(moveTo(L,R),t).
moveTo__(t) :- occ(moveTo(L,R),t).
del(isNear(robot,L1),t) :- moveTo__(t), holds(isNear(robot,L1),t-1).
% open  (kejia.hbd:95:8)
possible(open(D),t) :- door(D), door(D,R1,R2), holds(inRoom(robot,R1),t-1), not holds(open(D),t-1), not holds(locked(D),t-1).
add(open(D),t) :- occ(open(D),t).
% one action per step while the step is active (the horizon reaches it)
#external active(t).
1 { occ(A,t) : possible(A,t) } 1 :- active(t).
% effects and inertia
holds(F,t) :- add(F,t).
holds(F,t) :- holds(F,t-1), not del(F,t).

#program check(t).
#external query(t).
:- query(t), goal(F), not holds(F,t).
:- query(t), goal_not(F), holds(F,t).
