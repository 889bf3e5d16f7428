% Fixture: a thief brain with a typo on line 3 (bad_brain_syntax.lvl names it).
item(X) :- treasure(X).
want(X) :- item(X)
goal(touching, 1.0, want).
