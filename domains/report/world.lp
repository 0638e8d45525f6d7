% The world of domains/report: d2 is the open door.
true(at(bedroom)).
true(open(d2)).
