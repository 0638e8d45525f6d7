% Everything takes its nominal time (the longest of an interval): the ramp, by 70 s.
true(at(home)).
