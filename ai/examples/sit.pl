% sit.pl - brain of the sit_npc example: the paper's sit-on-a-chair plan (sections 2, 4 and 6), watching the hero.
% Sensors sit_npc writes every tick, per working-memory slot, and its one nullary fact:
:- sensor([chair/1, nearest/1, hero/1, visible/1, near/1, facing_away/1, looking_at/1, sitting_on/1]).
:- sensor([tired/0]).

seat(X) :- chair(X), nearest(X), tired.    % one chair at a time: two seat goals would fight for the legs
watch(X) :- hero(X), visible(X).

% To sit on X: be next to it, turn your back to it, and stop staring at it (paper figure 2: the
% negated precondition passes a negative strength to looking_at, so `look` looks away).
goal(sitting_on, 2.0, seat).
precondition(sitting_on, [near, facing_away, \+ looking_at]).
goal(looking_at, 0.3, watch).

behavior(goto, near, [resource(legs, 2), resource(gaze, 1)]).
behavior(turn_away, facing_away, [resource(legs, 1)]).
behavior(sit, sitting_on, [resource(legs, 3)]).
behavior(look, looking_at, [resource(gaze, 2)]).
