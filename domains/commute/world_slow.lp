% The roll to the hub takes 50 s instead of 10: by the ramp the office would be reached
% at 110 s, too late; the controller re-plans and takes the lift (at 65 s at worst).
true(at(home)).
took(roll(home,hub),0,50).
