% d1 is broken; maintenance fixes it when asked.
true(at(bedroom)).
true(ab_doopen(d1)).
