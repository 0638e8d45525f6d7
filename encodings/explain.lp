%*
Purpose: explanation of unexpected change by exogenous actions (seed, "Exogenous
         Actions" and "Explanation", rules (7a)-(7c), (8)).  When a literal known at step T is
         sensed false at T+1, some exogenous action with the opposite effect may be
         abduced to have happened at T; nothing is abduced where sensing agrees.
Input predicates:  ea/1, hasEP/2, hasEff/2, sensed/2
Used predicates:   knows/4, compl/2, uBr/2, time/1, inputError/0 (errors.lp)
Output predicates: exoHappened/3   (#show)
Defined predicates: occ/3 (of exogenous actions), numExo/2, maxExo/2
Call:              clingo encodings/hapx_base.lp encodings/online.lp encodings/explain.lp
                   FACTS NARRATIVE -c horizon=N -c strong_goals=0
*%

%# Interface: inputs and shown outputs (docs/PREDICATES.md) -------------------------------
%*! exoHappened(A,T,B)
Exogenous action A is abduced to have happened at step T in branch B: it explains why
a literal known to hold at T was sensed false at T+1.
Args:
  - A: an exogenous action (ea/1)
  - T: a step
  - B: a branch (0 is the root)
*%

%*! exo_mod
The seed's bound: at horizon t at most  t mod exo_mod  exogenous actions (rules (7a)-(7c)).
*%
#const exo_mod = 10.
%*! max_exo
A fixed bound on the number of exogenous actions instead; -1: use  horizon mod exo_mod.
*%
#const max_exo = -1.

#defined ea/1.
#defined sensed/2.

%# Abduction of exogenous actions (seed rule (8)) ----------------------------------------
% Candidates: exogenous actions with an effect that was sensed at T+1 ...
{ exoHappened(A,T,B) : ea(A), hasEP(A,E), hasEff(E,LC) } :-
    sensed(LC,T+1), uBr(T,B), time(T).
% ... and only where the complement was known to hold at T (the seed's
% knows(L,t,t,B); known at T+1 at the latest, so that a sensing result of step T,
% which is known at T+1, counts too): no explanation where none is needed.
explains(A,T,B) :- exoHappened(A,T,B), hasEP(A,E), hasEff(E,LC), sensed(LC,T1),
                   compl(L,LC), knows(L,T,T1,B), T = T1-1, time(T1).
:- exoHappened(A,T,B), not explains(A,T,B), T = T1-1, time(T1).
occ(A,T,B) :- exoHappened(A,T,B), time(T).
% A consequence of the concurrency rule (hapx_base.lp: no two actions with the same
% effect literal at one node, and complementary effects only from EPs that no world
% fires together), written down: when somebody closes a
% door at the very step T the agent opens it, exoclosed cannot be abduced at T beside
% doOpen (complementary effects), and where the door was known closed at T rule (8)
% does not even propose it; the closed door seen at T+1 is then read by negative
% postdiction as an abnormality, knows(ab_doopen(D),T,T+1,B): the door is believed
% broken.  Had the door been known open at T (opened again), there is no model: a
% contradiction (SPEC §5).  (spec_tests/cases/explain.toml, "the very step".)

%# The bound on exogenous actions (seed rules (7a)-(7c)) ----------------------------------
%*! numExo(N,T)
N exogenous actions occur in the plan of horizon T.
Args:
  - N: the number
  - T: the horizon
*%
numExo(N,horizon) :- N = #count{ A,T,B : occ(A,T,B), ea(A) }.
%*! maxExo(N,T)
At most N exogenous actions are allowed at horizon T.
Args:
  - N: the bound
  - T: the horizon
*%
maxExo(horizon \ exo_mod, horizon) :- max_exo < 0.
maxExo(max_exo, horizon) :- max_exo >= 0.
% (not with an input error, errors.lp: a negative horizon has a negative bound)
:- maxExo(N,horizon), numExo(M,horizon), M > N, not inputError.

#show.
#show exoHappened/3.
