% d1 is broken, and maintenance does not come.
true(at(bedroom)).
true(ab_doopen(d1)).
refuses(fixdoor(d1)).
