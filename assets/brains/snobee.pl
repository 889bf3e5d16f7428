% snobee.pl - brain of the Pengo sno-bee: chases the hero, breaks the ice blocks in its way, jumps out of
% the lane of a sliding block, and runs while the hero is powered. (Eggs hatch into sno-bees in the game.)
%
% Sensory predicates (one bit per working-memory slot):
%   hero/1      the slot holds the hero           block/1     an ice block
%   visible/1   in line of sight and in the gaze cone
%   heard/1     the hero within perception range  near/1      within 1.5 m
%   touching/1  bodies in contact                 far/1       at least 3/4 of perception range away
%   sliding/1   an ice block in motion            in_path/1   a sliding block heading at this sno-bee
%   blocking/1  a resting block between this sno-bee and the hero, close ahead
%   watched/1   inside this monster's gaze cone   struck/1    its blow landed on the hero last tick
% Nullary state predicates:
%   hero_powered/0  the hero drank a potion       sees_hero/0  some slot holds the hero, visible or heard

:- sensor([hero/1, block/1, visible/1, heard/1, near/1, touching/1, far/1, sliding/1, in_path/1, blocking/1]).
:- sensor([struck/1]).
:- sensor([watched/1, hero_powered/0, sees_hero/0]).

prey(X) :- hero(X), heard(X), \+ hero_powered.
prey(X) :- hero(X), visible(X), \+ hero_powered.
threat(X) :- hero(X), heard(X), hero_powered.
danger(X) :- block(X), sliding(X).
obstacle(X) :- block(X), blocking(X), \+ sliding(X).
cleared(X) :- block(X), \+ blocking(X).

goal(in_path, -6.0, danger).      % negative goal: be out of a sliding block's lane, first of all
goal(struck, 2.0, prey).          % then get at the hero and hit it (attack closes in and strikes)
precondition(struck, [near]).
goal(cleared, 1.5, obstacle).     % a block in the way gets broken...
precondition(cleared, [near]).    % ...once the sno-bee is close (push walks it up against the block)
goal(far, 3.0, threat).
goal(watched, 0.5, threat).
goal(sees_hero, 0.3, true).

behavior(avoid, in_path, [resource(legs, 6)]).
behavior(chase, near, [resource(legs, 2), resource(gaze, 1)]).
behavior(attack, struck, [resource(legs, 3), resource(gaze, 2)]).
behavior(push, cleared, [resource(legs, 3), resource(hands, 2)]).
behavior(flee, far, [resource(legs, 4), resource(gaze, 1)]).
behavior(look_at, watched, [resource(gaze, 2)]).
behavior(wander, sees_hero, [resource(legs, 1), resource(gaze, 1)]).
