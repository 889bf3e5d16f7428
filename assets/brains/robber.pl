% robber.pl - a thief that also robs heroes (Gauntlet's thief): like thief.pl it grabs the nearest
% treasure or key it can see, and it goes for any hero with something on it, takes a key (or, with no
% key, a treasure's worth of that hero's score) and runs; the game drops the loot where a thief dies,
% for any hero to take back. A level opts in with `brain.thief = assets/brains/robber.pl`.
%
% Sensory predicates (one bit per working-memory slot):
%   hero/1      the slot holds a hero             treasure/1  a treasure       key/1  a key
%   has_loot/1  a hero with a key or at least treasure_score points on it
%   quarry/1    the hero appraisal ranks first (declaring it makes this a co-op brain: every hero in
%               range is in mind, so a rich hero is seen beside a poor nearer one)
%   visible/1   in line of sight and in the gaze cone
%   heard/1     the hero within perception range  nearest/1   closest slot of its kind
%   touching/1  bodies in contact                 far/1       at least 3/4 of perception range away
%   watched/1   inside this monster's gaze cone
% Nullary state predicates:
%   hero_powered/0  the quarry drank a potion   carrying/0  holding loot
%   sees_loot/0     some slot holds visible treasure or a key

:- sensor([hero/1, treasure/1, key/1, has_loot/1, quarry/1, visible/1, heard/1, nearest/1, touching/1, far/1, watched/1]).
:- sensor([hero_powered/0, carrying/0, sees_loot/0]).

valuable(X) :- treasure(X).
valuable(X) :- key(X).
loot(X) :- valuable(X), visible(X), nearest(X), \+ carrying, \+ hero_powered.
mark(X) :- hero(X), has_loot(X), visible(X), \+ carrying, \+ hero_powered.
taken(X) :- valuable(X), carrying.
danger(X) :- hero(X), heard(X), carrying.
danger(X) :- quarry(X), heard(X), hero_powered.
content :- sees_loot, \+ carrying.

goal(taken, 2.0, loot).           % take the nearest visible loot...
goal(taken, 2.0, mark).           % ...or rob a hero who has some
precondition(taken, [touching]).  % ...which first means getting to it
goal(far, 3.0, danger).           % carrying (or facing a powered hero): keep away from the hero
goal(watched, 1.0, danger).       % and glance back at it while running
goal(content, 0.3, true).         % nothing to take: roam and look for some

behavior(chase, touching, [resource(legs, 2), resource(gaze, 1)]).
behavior(pickup, taken, [resource(hands, 2), resource(legs, 1)]).
behavior(flee, far, [resource(legs, 4), resource(gaze, 1)]).
behavior(look_at, watched, [resource(gaze, 2)]).
behavior(wander, content, [resource(legs, 1), resource(gaze, 1)]).
