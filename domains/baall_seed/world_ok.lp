% Nothing goes wrong: every door opens, nobody closes one; the first plan runs through.
true(at(bedroom)).
