% Both doors (problem_two.pddl) are broken; maintenance fixes each when asked.
true(at(bedroom)).
true(ab_doopen(d1)).
true(ab_doopen(d2)).
