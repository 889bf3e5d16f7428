% eval_bad_facts.pl - a fact with a variable, and a rule where only facts belong.
hero(h1).
visible(X).
chase(X) :- hero(X).
