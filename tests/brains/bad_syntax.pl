% bad_syntax.pl - test fixture: a clause without its final '.', then a second variable.
chase(X) :- hero(X), visible(X)
flee(X) :- hero(X).
hide(X) :- wall(X), hero(Y).
