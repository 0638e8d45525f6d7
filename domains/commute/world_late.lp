% The roll to the hub takes 90 s: no way to the office is fast enough any more
% (the lift would arrive at 105 s at worst): the controller fails and says why.
true(at(home)).
took(roll(home,hub),0,90).
