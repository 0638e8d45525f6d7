%*
Purpose: update the knowledge state of the lived path with the steps just executed
         (hapx/state.py): the h-approximation over those steps, with their narrative
         (online.lp) and the abduction of exogenous actions (explain.lp), preferring
         the explanation with the fewest exogenous actions (the seed's criterion @4).
         Nothing is planned: the controller makes every step of the program executed
         or idle, and no goal is checked.
Input predicates:  (the narrative of online.lp; the state of state.lp)
Used predicates:   exoHappened/3 (explain.lp)
Output predicates: (none of its own: the new state is what hapx_base.lp and state.lp
                   show at the last step)
Call:              python only (hapx.state): hapx_base.lp online.lp explain.lp
                   state.lp path.lp update.lp [rolling.lp]
*%

#minimize { 1@4,A,T,B : exoHappened(A,T,B), time(T) }.
