% thief.pl - brain of the thief: grabs the nearest treasure or key it can see, then runs from the hero
% while carrying it (looking back over its shoulder); the game drops the loot where a thief dies.
%
% Sensory predicates (one bit per working-memory slot):
%   hero/1      the slot holds the hero           treasure/1  a treasure       key/1  a key
%   visible/1   in line of sight and in the gaze cone
%   heard/1     the hero within perception range  nearest/1   closest slot of its kind
%   touching/1  bodies in contact                 far/1       at least 3/4 of perception range away
%   watched/1   inside this monster's gaze cone
% Nullary state predicates:
%   hero_powered/0  the hero drank a potion       carrying/0  holding loot
%   sees_loot/0     some slot holds visible treasure or a key

:- sensor([hero/1, treasure/1, key/1, visible/1, heard/1, nearest/1, touching/1, far/1, watched/1]).
:- sensor([hero_powered/0, carrying/0, sees_loot/0]).

valuable(X) :- treasure(X).
valuable(X) :- key(X).
loot(X) :- valuable(X), visible(X), nearest(X), \+ carrying, \+ hero_powered.
taken(X) :- valuable(X), carrying.
danger(X) :- hero(X), heard(X), carrying.
danger(X) :- hero(X), heard(X), hero_powered.
content :- sees_loot, \+ carrying.

goal(taken, 2.0, loot).           % take the nearest visible loot...
precondition(taken, [touching]).  % ...which first means getting to it
goal(far, 3.0, danger).           % carrying (or facing a powered hero): keep away from the hero
goal(watched, 1.0, danger).       % and glance back at it while running
goal(content, 0.3, true).         % nothing to take: roam and look for some

behavior(chase, touching, [resource(legs, 2), resource(gaze, 1)]).
behavior(pickup, taken, [resource(hands, 2), resource(legs, 1)]).
behavior(flee, far, [resource(legs, 4), resource(gaze, 1)]).
behavior(look_at, watched, [resource(gaze, 2)]).
behavior(wander, content, [resource(legs, 1), resource(gaze, 1)]).
