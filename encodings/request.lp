%*
Purpose: exogenous actions in plans (seed, "Exogenous Actions": "exogenous actions can
         often still be triggered by sending appropriate messages to human agents").
         An exogenous action that the domain marks :requestable may occur in a plan
         where its executability conditions are known, as the agent's own actions do:
         the controller requests it (maintenance is notified, a person is asked) and
         the world reports whether it was done.  It is still an exogenous action: with
         explain.lp the seed's bound (7a)-(7c) limits how many a plan has, with
         quality.lp the criterion @4 of (11) prefers plans with fewer.
Input predicates:  requestable/1   (translator: (:exogenous NAME ... :requestable)),
                   refused/1       (the controller: the world did not carry it out)
Used predicates:   ea/1, hasPre/2, knows/4, uBr/2, notGoal/2, executed/2, time/1
                   (hapx_base.lp); exoHappened/3 (explain.lp, optional)
Output predicates: requested/3   (#show)
Defined predicates: occ/3 (of requested exogenous actions), possibleRequest/3,
                    exec/3 (#external, where a request is possible)
Call:              clingo encodings/hapx_base.lp encodings/explain.lp encodings/request.lp
                   FACTS -c horizon=N       (add encodings/quality.lp for @4)
*%

%# Interface: inputs and shown outputs (docs/PREDICATES.md) -------------------------------
%*! requestable(A)
Exogenous action A may be requested by a plan (the domain marks it :requestable).
Args:
  - A: an exogenous action (ea/1)
*%
%*! requested(A,T,B)
The plan requests exogenous action A at step T in branch B.
Args:
  - A: a requestable exogenous action
  - T: a step
  - B: a branch (0 is the root)
*%

%*! refused(A)
The world did not carry out a request of A in this run: the rest of the run's plans do not
request it again (A stays an exogenous action, which explain.lp may abduce).
Args:
  - A: a requestable exogenous action
*%
#defined requestable/1.
#defined refused/1.
#defined exoHappened/3.

%# Generate: requests, where their conditions are known (as the seed's rule (2)) -----------
%*! possibleRequest(A,T,B)
Requestable A may be requested at node (T,B): all its executability conditions are known.
Args:
  - A: a requestable exogenous action
  - T: a step
  - B: a branch (0 is the root)
*%
possibleRequest(A,T,B) :- requestable(A), not refused(A), ea(A), uBr(T,B), time(T),
                          knows(L,T,T,B) : hasPre(A,L).
{ occ(A,T,B) : possibleRequest(A,T,B) } :- uBr(T,B), notGoal(T,B), not executed(T,B), time(T).

%# Narrative: a request that was sent and done is executed (the seed's rule (1)) ------------
% online.lp declares exec/3 only for the agent's own actions; a request that the world
% carried out is narrative too (a refused one is not: the controller drops it).
#external exec(A,T,B) : possibleRequest(A,T,B), time(T).

%# Display ------------------------------------------------------------------------------
% A request is an occurrence of a requestable action that explain.lp does not abduce.
requested(A,T,B) :- occ(A,T,B), possibleRequest(A,T,B), not exoHappened(A,T,B), time(T).

#show.
#show requested/3.
