% bad_cycle.pl - test fixture: recursion through negation (win/1 depends on its own negation).
:- sensor(move/1).
win(X) :- move(X), \+ lose(X).
lose(X) :- win(X).
