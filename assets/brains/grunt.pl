% grunt.pl - brain of the Gauntlet grunt: hunts the hero it sees or hears, hits it in melee, searches
% where the hero was last seen, wanders otherwise, and runs (glancing back) while the hero is powered.
%
% Sensory predicates (written by the game every tick, one bit per working-memory slot):
%   hero/1      the slot holds the hero           visible/1   in line of sight and in the gaze cone
%   heard/1     the hero within perception range  near/1      within 1.5 m
%   touching/1  bodies in contact                 far/1       at least 3/4 of perception range away
%   struck/1    this grunt's blow landed on it in the last tick (so attack stays on through the melee)
%   watched/1   inside this monster's gaze cone   lost/1      hero out of sight and hearing, last
%                                                             seen place reached (or 5 s gone)
% Nullary state predicates:
%   hero_powered/0  the hero drank a potion       hurt/0      below spawn health
%   sees_hero/0     some slot holds the hero, visible or heard

:- sensor([hero/1, visible/1, heard/1, near/1, touching/1, far/1, struck/1, watched/1, lost/1]).
:- sensor([hero_powered/0, hurt/0, sees_hero/0]).

prey(X) :- hero(X), visible(X), \+ hero_powered.
prey(X) :- hero(X), heard(X), \+ hero_powered.
last_seen(X) :- hero(X), \+ visible(X), \+ heard(X), \+ lost(X), \+ hero_powered.
threat(X) :- hero(X), heard(X), hero_powered.

goal(struck, 2.0, prey).          % hit the hero in melee (attack: close in and strike)...
precondition(struck, [near]).     % ...after closing in along the corridors
goal(near, 1.0, last_seen).       % search the place it was last seen
goal(far, 3.0, threat).           % run from a powered hero
goal(watched, 0.5, threat).       % and keep glancing back at it
goal(sees_hero, 0.3, true).       % nothing in mind: wander until the hero turns up

behavior(chase, near, [resource(legs, 2), resource(gaze, 1)]).
behavior(attack, struck, [resource(legs, 3), resource(gaze, 2)]).
behavior(flee, far, [resource(legs, 4), resource(gaze, 1)]).
behavior(look_at, watched, [resource(gaze, 2)]).
behavior(wander, sees_hero, [resource(legs, 1), resource(gaze, 1)]).
