true(at(bedroom)).
