%*
Purpose: the shortest path within the horizon in one solve, instead of a ladder of
         horizons whose shorter lengths are each proved to have no plan.  The goal
         step of the path is minimised: the solver finds a path that reaches the goal
         by the horizon, then shorter ones, and proves the last one shortest, all in
         the same search (it keeps what it learnt from one length for the next).
         On a path (path.lp) the goal, once known, stays known (no action is planned
         at a node that knows it, so nothing changes it), so the steps at which the
         goal is not known are exactly those before the goal step.  Among the
         shortest paths, the solver then prefers the one whose nodes know the most
         maintenance goals held (the seed's m-value, rule (10), on a path).
Input predicates:  mGoal/1 (translator: (:maintain ...))
Used predicates:   notGoal/2, uBr/2, knows/4, time/1 (hapx_base.lp)
Output predicates: (none: two optimisation criteria, levels 1 and 0)
Call:              python only (hapx.planning.paths, the schedule "shortest"): with hapx_base.lp
                   path.lp state.lp [rolling.lp]; hapx.planning.paths.search solves it a few
                   steps beyond the lower bound, and longer ones when it has no plan
*%

#defined mGoal/1.

% - first the fewest steps before the goal is known on the path (a path does not load
%   quality.lp, whose criteria @1-@4 these levels would otherwise meet) ----
#minimize { 1@1,T : notGoal(T,0), time(T) }.

% - then the fewest nodes of the path (up to the solve's horizon) that do not know a
%   maintenance goal held there: rule (10)'s count, as quality.lp's mSum/2 ----
#minimize { 1@0,L,T : mGoal(L), uBr(T,0), not knows(L,T,T,0), time(T) }.
