%*
Purpose: start from a knowledge state instead of the initial state.  With
         -c start=N the root of the plan is node (N,0), and what the lived path knows
         at step N (knowledge about steps N-past_window..N, and the effect
         propositions applied there) is given as facts.  The steps before N are not
         ground again, so the cost of a decision grows with what is left to do, not
         with how long the robot has run.  The controller computes the state by
         running these same encodings over the last executed step (hapx/planning/state.py).
Input predicates:  state/2, stateApp/2, stateInit/1, stateTouched/1
Used predicates:   time/1 (hapx_base.lp), the constant start (hapx_base.lp)
Output predicates: (none shown of its own: update.lp shows the state it reads)
Defined predicates: knows/4, app/4, knowsInit/3, touched/3 at step start (the rest is
                   hapx_base.lp's)
Call:              clingo encodings/hapx_base.lp encodings/state.lp FACTS STATE
                   -c start=N -c horizon=M -c past_window=W
*%

#defined state/2.
#defined stateApp/2.
#defined stateInit/1.
#defined stateTouched/1.

%*! state(L,T)
At step start the lived path knows that literal L held at step T (T <= start).
Args:
  - L: a literal, F or neg(F)
  - T: the step L is about
*%
knows(L,T,T1,0) :- state(L,T), T1 = start, time(T1).

%*! stateApp(E,T)
At step start the lived path knows that effect proposition E was applied at step
T < start (its action was executed then; whether E fired is for postdiction).
Args:
  - E: an effect proposition (hasEP/2)
  - T: the step of the action
*%
app(E,T,T1,0) :- stateApp(E,T), T1 = start, time(T1).

%*! stateInit(L)
At step start the lived path knows that literal L held in the initial state (also
when the initial step lies before the window).
Args:
  - L: a literal, F or neg(F)
*%
knowsInit(L,T1,0) :- stateInit(L), T1 = start, time(T1).

%*! stateTouched(F)
Before step start the lived path applied an effect proposition with an effect on F.
Args:
  - F: a fluent (fl/1)
*%
touched(F,T1,0) :- stateTouched(F), T1 = start, time(T1).

% A state is about the past and the present only.
:- state(_,T), T > start.
:- stateApp(_,T), T >= start.

% The next state is read from the shown atoms: knows/4 (hapx_base.lp) and these.
