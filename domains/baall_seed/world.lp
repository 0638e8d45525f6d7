% The seed's story: d1 is broken (opening it fails), and Mary closes d3 at step 5,
% while the wheelchair drives through d2 (the door's sensor reports it at 6).
true(at(bedroom)).
true(ab_doopen(d1)).
happens(exoclosed(d3),5).
