% The world of domains/report in which the smart home does not answer: every report
% request is refused (refuses/1), so the chair learns nothing about the doors.
true(at(bedroom)).
true(open(d2)).
refuses(reportopen(d1)).
refuses(reportopen(d2)).
