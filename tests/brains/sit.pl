% sit.pl - test fixture: the paper's sit-on-chair brain (section 4) with every kind of declaration.
:- sensor([chair/1, near/1, facing_away/1, sitting_on/1, hero/1, visible/1]).
:- sensor(tired/0).
:- function(distance/1).

wants_seat(X) :- chair(X), tired.
watch(X) :- hero(X), visible(X), \+ tired.

goal(sitting_on, 1.0, wants_seat).
goal(visible, 0.5, watch, distance).
precondition(sitting_on, [near, facing_away]).
behavior(goto, near, [resource(legs, 2)]).
behavior(turn, facing_away, [resource(legs, 1), resource(gaze, 1)]).
behavior(sit, sitting_on, [resource(legs, 3)]).
behavior(look, visible, [resource(gaze, 2)]).
