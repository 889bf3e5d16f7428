% ghost.pl - brain of the Gauntlet ghost: flies straight at the hero it sees or hears and spends itself
% on contact (the game deals the damage and removes it); scatters while the hero is powered.
%
% Sensory predicates (one bit per working-memory slot):
%   hero/1      the slot holds the hero           visible/1   in line of sight and in the gaze cone
%   heard/1     the hero within perception range  touching/1  bodies in contact
%   far/1       at least 3/4 of perception range away
%   watched/1   inside this monster's gaze cone
% Nullary state predicates:
%   hero_powered/0  the hero drank a potion       sees_hero/0  some slot holds the hero, visible or heard

:- sensor([hero/1, visible/1, heard/1, touching/1, far/1, watched/1]).
:- sensor([hero_powered/0, sees_hero/0]).

prey(X) :- hero(X), visible(X), \+ hero_powered.
prey(X) :- hero(X), heard(X), \+ hero_powered.
threat(X) :- hero(X), heard(X), hero_powered.

goal(touching, 2.0, prey).        % straight in: a ghost does not bother with the corridors' far side
goal(far, 3.0, threat).
goal(watched, 0.5, threat).
goal(sees_hero, 0.3, true).

behavior(attack, touching, [resource(legs, 3), resource(gaze, 2)]).
behavior(flee, far, [resource(legs, 4), resource(gaze, 1)]).
behavior(look_at, watched, [resource(gaze, 2)]).
behavior(wander, sees_hero, [resource(legs, 1), resource(gaze, 1)]).
