%*
Purpose: a search heuristic toward the goal (clingo's domain heuristics, Gebser et al.,
         "Domain-specific heuristics in answer set programming", AAAI 2013).  The
         actions of a relaxed plan from the state (hapx.planning.reach.Reachability.relaxed_plan:
         from the goal back through the first action that reached each literal when
         nothing is deleted and sensing gives both results) are tried first where
         they are possible, each until the path has done it once (a sensing action
         only where what it senses is not known); every other action is left out
         first, as hapx_base.lp's heuristic says.  The planner turns the hints off
         (hinting/0) in a search that has followed them too long.  A heuristic
         changes which answer set the solver meets first, never which ones exist:
         the knowledge of a plan is that of hapx_base.lp with or without it.
         Without --heuristic=Domain it changes nothing.
Input predicates:  hint/1, hinting/0   (#external: the controller switches them for each
                   decision; as facts in a program of its own)
Used predicates:   a/1, hasKP/2, possible/3, occ/3, kw/4, time/1 (hapx_base.lp)
Output predicates: (none shown: a #heuristic)
Defined predicates: usedHint/3, hintSenses/1
Call:              python only (hapx.planning.paths): with hapx_base.lp path.lp state.lp
                   [rolling.lp], --heuristic=Domain
*%

%# Interface: inputs (docs/PREDICATES.md) ---------------------------------------------------
%*! hint(A)
Action A is in the relaxed plan from the present state: the solver tries it first.
Args:
  - A: an action (a/1)
*%
#external hint(A) : a(A).

%*! hinting
The hints are followed (the planner switches it off when a search with them has
taken too long: hapx.planning.paths.HINT_CONFLICTS).
*%
#external hinting.

%*! usedHint(A,T,B)
Hinted action A occurred in branch B before step T.
Args:
  - A: an action (hint/1)
  - T: a step
  - B: a branch (0 on a path)
*%
usedHint(A,T+1,B) :- occ(A,T,B), hint(A), time(T).
usedHint(A,T+1,B) :- usedHint(A,T,B), time(T).

%*! hintSenses(A)
Hinted action A senses a fluent (hasKP/2).
Args:
  - A: an action (hint/1)
*%
hintSenses(A) :- hint(A), hasKP(A,_).

%# The heuristic: a hinted action is done where it is possible, until it has been done
%  once (a relaxed plan has each action once; where a hint may be done again and
%  again, the solver would otherwise fill the path with it); a hinted sensing action
%  only where what it senses is not known (sensing what is known tells nothing, as
%  sensing whether a door is open right after opening it).  Level 2 is above
%  hapx_base.lp's level 1 that leaves every action out first; the priority 2 outranks
%  its 1 ----
#heuristic occ(A,T,B) : possible(A,T,B), hint(A), not hintSenses(A), not usedHint(A,T,B),
                        hinting, time(T). [2@2,true]
#heuristic occ(A,T,B) : possible(A,T,B), hint(A), hasKP(A,F), not kw(F,T,T,B),
                        not usedHint(A,T,B), hinting, time(T). [2@2,true]
