% eval_rules.pl - test fixture for `brain eval`: negation, nullary atoms, positive recursion, disjunction.
chase(X) :- hero(X), visible(X), \+ afraid.
afraid :- hurt, \+ powered.
flee(X) :- hero(X), afraid.
reach(X) :- door(X).
reach(X) :- linked(X), reach(X).
shiny(X) :- gem(X) ; key(X).
seen(X) :- visible(X).
