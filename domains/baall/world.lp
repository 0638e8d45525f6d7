% The seed's story: d1 is broken (opening it fails), and Mary closes d3 at step 7,
% after the wheelchair has opened it and seen it open, before it drives through.
true(at(bedroom)).
true(ab_doopen(d1)).
happens(exoclosed(d3),7).
