%*
Purpose: update the knowledge state of the lived path with the steps just executed
         (hapx/planning/state.py): the h-approximation over those steps, with their narrative
         (online.lp) and the abduction of exogenous actions (explain.lp), preferring
         the explanation with the fewest exogenous actions (the seed's criterion @4).
         Nothing is planned: the controller makes every step of the program executed
         or idle, and no goal is checked.
Input predicates:  readAt/1 (#external: the step the controller reads); the narrative
                   of online.lp, the state of state.lp
Used predicates:   exoHappened/3 (explain.lp), knows/4, app/4, knowsInit/3, touched/3,
                   time/1 (hapx_base.lp, state.lp)
Output predicates: (none of its own: it shows the new state of branch 0, the
                   knowledge and the EPs, at the step read only; run with
                   -c show_past=-1, so that hapx_base.lp shows no knowledge)
Call:              python only (hapx.planning.state): hapx_base.lp online.lp explain.lp
                   state.lp path.lp update.lp [rolling.lp]
*%

#minimize { 1@4,A,T,B : exoHappened(A,T,B), time(T) }.

%*! readAt(T)
The controller reads the state at step T (it sets this external): the state is shown
only there (with -c show_past=-1, hapx_base.lp shows none), which spares reading the
knowledge of every other step of the program.
Args:
  - T: a step
*%
#external readAt(T) : time(T).

% The lived path is what happened: its node at the step read is valid.  Without
% this, the fewest exogenous actions (above) would be none and a branch that the
% narrative invalidates (online.lp's brInvalid/2) would be the cheapest model; with
% it, what the narrative contradicts is explained (explain.lp) or there is no model
% (a contradiction, SPEC §5).
:- readAt(T), not uBr(T,0), time(T).
#show.
#show knows(L,T,T1,0) : knows(L,T,T1,0), readAt(T1), time(T1).
#show app(E,T,T1,0) : app(E,T,T1,0), readAt(T1), time(T1).
#show knowsInit(L,T1,0) : knowsInit(L,T1,0), readAt(T1), time(T1).
#show touched(F,T1,0) : touched(F,T1,0), readAt(T1), time(T1).
