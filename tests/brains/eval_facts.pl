% eval_facts.pl - facts for eval_rules.pl; 'the hero' needs quoting, seen/1 has a fact and a rule.
hero('the hero'). visible('the hero').
hero(h2).
door(d1). linked(d1). linked(d2).
gem(g1). key(k1). key(g1).
seen(ghost).
hurt.
