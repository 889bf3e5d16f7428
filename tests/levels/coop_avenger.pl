% coop_avenger.pl - a grunt that chases any hero it hears, but turns on the hero who hurt it last.
%   hero/1     the slot holds a hero (any hero)     heard/1     that hero within perception range
%   hurt_by/1  the hero whose bolt hurt this grunt last
:- sensor([hero/1, heard/1, near/1, touching/1, hurt_by/1]).

prey(X) :- hero(X), heard(X).
avenge(X) :- hurt_by(X), heard(X).

goal(touching, 2.0, prey).        % any hero will do...
goal(touching, 3.0, avenge).      % ...but the one who shot me comes first (strengths add up: 5 > 2)
precondition(touching, [near]).

behavior(chase, near, [resource(legs, 2)]).
behavior(attack, touching, [resource(legs, 3)]).
