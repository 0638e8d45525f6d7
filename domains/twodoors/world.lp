% d1 is broken: opening it fails, sensing tells; d2 works.
true(ab_doopen(d1)).
