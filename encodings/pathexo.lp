%*
Purpose: the seed's bound on exogenous actions (rules (7a)-(7c)) for path plans.  The
         path programs do not load explain.lp (nothing is abduced in a plan), but a
         path may request exogenous actions (request.lp); this file bounds them.  At
         the plan's absolute horizon H at most  H mod exo_mod  exogenous actions (or
         max_exo when it is >= 0), counting those the lived path already had (abduced
         or requested: exoUsed/1, from the controller).  A plan never gets less than
         nothing: when the lived path used up the bound already, the plan may request
         none, and a plan without requests is never ruled out by the past.
         The rolling program's steps are shifted by an offset (absolute = shifted +
         offset); exoPhase/1 gives  offset mod exo_mod , so that the bound is the one of
         the absolute horizon without grounding anew.
Input predicates:  exoUsed/1, exoPhase/1   (facts from hapx.planning.paths.plan_path, or
                   #external atoms that hapx.planning.paths.RollingPlanner switches)
Used predicates:   occ/3, ea/1 (hapx_base.lp, request.lp), the constant start
Output predicates: pathExo/2, pathMaxExo/2   (#show)
Defined predicates: usedExo/1, exoShift/1, exoLeft/2
Call:              clingo encodings/hapx_base.lp encodings/path.lp encodings/state.lp
                   encodings/request.lp encodings/pathexo.lp FACTS STATE -c start=N
                   -c horizon=M -c max_branch=0 -c strong_goals=0   (not with explain.lp)
*%

%# Interface: inputs and shown outputs (docs/PREDICATES.md) -------------------------------
%*! exoUsed(U)
The lived path has had U exogenous actions (abduced or requested) before the plan.
Args:
  - U: a number (the controller clamps it at the largest bound)
*%
%*! exoPhase(P)
The plan's steps are shifted: absolute horizon mod exo_mod = (horizon + P) mod exo_mod.
Args:
  - P: 0..exo_mod-1
*%
%*! pathExo(N,T)
The path plan of horizon T requests N exogenous actions.
Args:
  - N: a number
  - T: the horizon (of the program: shifted in rolling.lp)
*%
%*! pathMaxExo(N,T)
The seed's bound at horizon T: at most N exogenous actions in all (lived and planned).
Args:
  - N: a number
  - T: the horizon (of the program)
*%

%# The constants of the bound (as in explain.lp) ---------------------------------------
% exo_mod and max_exo are explain.lp's constants, documented there (the path programs
% do not load explain.lp, so they are defined here too, with the same defaults).
#const exo_mod = 10.
#const max_exo = -1.

%# The allowance as externals, for rolling.lp (plan_path gives facts instead) ------------
#external exoUsed(U) : U = 0..exo_mod, max_exo < 0.
#external exoUsed(U) : U = 0..max_exo, max_exo >= 0.
#external exoPhase(P) : P = 0..exo_mod-1.

%# Defaults: nothing used before, unshifted steps ----------------------------------------
%*! usedExo(U)
U exogenous actions on the lived path (0 unless exoUsed/1 says otherwise).
Args:
  - U: a number
*%
usedExo(U) :- exoUsed(U).
usedExo(0) :- not exoUsed(_).
%*! exoShift(P)
The phase of the steps (0 unless exoPhase/1 says otherwise).
Args:
  - P: 0..exo_mod-1
*%
exoShift(P) :- exoPhase(P).
exoShift(0) :- not exoPhase(_).

%# The seed's rule (7b), for a path: the requests of the plan ------------------------------
pathExo(N,horizon) :- N = #count{ A,T : occ(A,T,0), ea(A), T >= start }.

%# The seed's rule (7a): the bound at the absolute horizon ------------------------------
pathMaxExo((horizon + P) \ exo_mod, horizon) :- exoShift(P), max_exo < 0.
pathMaxExo(max_exo, horizon) :- max_exo >= 0.

%# The seed's rule (7c): the plan's requests within what the lived path left -----------
%*! exoLeft(N,T)
At horizon T the plan may request N more exogenous actions (never fewer than 0).
Args:
  - N: a number, 0 or more
  - T: the horizon (of the program)
*%
exoLeft(N-U, horizon) :- pathMaxExo(N,horizon), usedExo(U), N > U.
exoLeft(0, horizon) :- pathMaxExo(N,horizon), usedExo(U), N <= U.
:- exoLeft(L,horizon), pathExo(R,horizon), R > L.

#show.
#show pathExo/2.
#show pathMaxExo/2.
