%*
Purpose: the h-approximation (HPX) as the papers state it, rule by rule: Eppe, Bhatt &
         Dylla, "Approximate epistemic planning with postdiction as answer-set
         programming" (LPNMR 2013), translation rules T1-T10, with the online rules
         (1)-(6) and the notation of Eppe & Bhatt, "Narrative based Postdictive
         Reasoning for Cognitive Robotics", and ../shared/SPEC.md §4.  This is the
         literal form, written to be checked against the paper: each rule group is
         headed by the rule it transcribes, a conditional literal stands where the
         paper says "every applied EP", and nothing is written for the grounder.
         hapx_base.lp is the optimised form of the same rules (split inertia, helper
         predicates, time/1 guards for the multi-shot transformation, a knowledge
         state to start from, a bounded past); tests/test_literal.py shows that the
         two have the same answer sets, projected on the shown atoms.  Load this file
         instead of hapx_base.lp to read or to teach the h-approximation; load
         hapx_base.lp to plan fast (the Python side always does).
Input predicates:  fl/1, a/1, ea/1, hasEP/2, hasCond/2, hasEff/2, hasPre/2, hasKP/2,
                   init/1, oneof/2, orClause/2, goal/1, sGoal/1   (translator, SPEC §2)
Used predicates:   exec/3, sensed/2, brInvalid/2 (the narrative, online.lp);
                   assumeResults/0 (path.lp)
Output predicates: occ/3, nextBr/3, split/3, sRes/3, uBr/2, wGoal/2, knows/4   (#show)
Defined predicates: apply/3, app/4, kNotFire/4, kw/4, sensing/3, split/3, possible/3,
                   executed/2, notGoal/2, compl/2, fluentOf/2, time/1, br/1
Call:              clingo encodings/hpx.lp FACTS -c horizon=N [-c max_branch=B]
                   (also with online.lp, explain.lp, path.lp, quality.lp, as
                   hapx_base.lp; not with state.lp or rolling.lp: the literal form
                   starts from the initial state and keeps the whole past)
*%

#const horizon = 2.
#const max_branch = 7.
#const strong_goals = 1.
#const max_actions = 0.
% The other encodings read these two constants of hapx_base.lp: the literal form plans
% from the initial state (step 0) and keeps every step's knowledge.
#const start = 0.
#const past_window = -1.

#defined ea/1.      #defined hasPre/2.  #defined hasKP/2.   #defined hasCond/2.
#defined init/1.    #defined oneof/2.   #defined orClause/2.
#defined goal/1.    #defined sGoal/1.   #defined exec/3.    #defined sensed/2.
#defined brInvalid/2. #defined assumeResults/0.

%# Time, branches, literals ------------------------------------------------------------
% Steps 0..horizon (an action at T takes effect at T+1; the goal is checked at the
% horizon); branch ids 0..max_branch (0 is the root).
% Malformed facts and constants out of range are error/1 atoms (errors.lp); with one
% of them nothing is ground, and the answer shows the errors.
#include "errors.lp".
time(0..horizon) :- not inputError.
br(0..max_branch).
compl(F,neg(F)) :- fl(F).
compl(neg(F),F) :- fl(F).
fluentOf(F,F) :- fl(F).
fluentOf(neg(F),F) :- fl(F).

%# (6a), (6b): valid nodes ---------------------------------------------------------------
% A branch persists unless the narrative invalidates it; a child exists from the step
% after its creation unless the narrative invalidates it.
uBr(0,0) :- not inputError.
uBr(T+1,B)  :- uBr(T,B), not brInvalid(T,B), time(T+1).
uBr(T+1,B1) :- nextBr(T,B,B1), not brInvalid(T,B1), time(T+1).

%# (2) / T10: plan generation -------------------------------------------------------------
% An action of the agent may occur at a valid node where the goal is not reached, where
% nothing was executed (the narrative decides there), and where every executability
% condition is known.
executed(T,B) :- exec(_,T,B).
possible(A,T,B) :- a(A), not ea(A), uBr(T,B), knows(L,T,T,B) : hasPre(A,L).
{ occ(A,T,B) : possible(A,T,B) } :- uBr(T,B), notGoal(T,B), not executed(T,B).
:- occ(_,horizon,_).
:- occ(A,T,B), hasPre(A,L), not knows(L,T,T,B).
% At most max_actions actions of the agent per node (when max_actions > 0).
:- uBr(T,B), max_actions > 0, #count{ A : occ(A,T,B), not ea(A) } > max_actions.

% An EP is applied where its action occurs (the seed's footnote on apply/3).
apply(E,T,B) :- occ(A,T,B), hasEP(A,E).

% An EP applied at T on B's path: B's own, or its parent's up to the step of B's split
% (the child shares its parent's history, SPEC §4).  app(E,T,T1,B): at T1 > T, in B,
% it is known that E was applied at T.
onPath(E,T,B)  :- apply(E,T,B).
onPath(E,T,B1) :- onPath(E,T,B), nextBr(S,B,B1), T <= S.
app(E,T,T1,B)  :- onPath(E,T,B), uBr(T1,B), T < T1.

%# Concurrency (SPEC §4) -------------------------------------------------------------------
% No two actions with the same effect literal occur at one node (several EPs of one
% action may share it); two EPs with complementary effect literals are applied at one
% node only when no world fires both (exclusive/2: complementary conditions, or two
% members of a mutex group, invariants.lp).
:- occ(A1,T,B), occ(A2,T,B), A1 != A2, hasEP(A1,E1), hasEP(A2,E2), hasEff(E1,L), hasEff(E2,L).
:- apply(E1,T,B), apply(E2,T,B), hasEff(E1,L), hasEff(E2,LC), compl(L,LC), not exclusive(E1,E2).
#include "invariants.lp".

%# T7: sensing -------------------------------------------------------------------------------
% An action that senses F at a node where F is not known-whether; at most one per node.
sensing(T,B,F) :- occ(A,T,B), hasKP(A,F), not kw(F,T,T,B).
:- uBr(T,B), #count{ F : sensing(T,B,F) } > 1.

% Sensing splits the branch (with path.lp, assumeResults: the plan assumes a result).
split(T,B,F) :- sensing(T,B,F), not assumeResults.
splitAt(T,B) :- split(T,B,_).

% Child ids in the order of the splitting nodes, by step, then by parent: N ids (1..N)
% are taken before node (T,B).  (The paper draws the id by a choice; a fixed order
% gives every tree one numbering, which the online controller needs.)
idsUsed(0,0,0).
idsUsed(T,B+1,N+1) :- idsUsed(T,B,N), splitAt(T,B), br(B+1), N < max_branch.
idsUsed(T,B+1,N)   :- idsUsed(T,B,N), not splitAt(T,B), br(B+1).
idsUsed(T+1,0,N+1) :- idsUsed(T,max_branch,N), splitAt(T,max_branch), N < max_branch,
                      time(T+1).
idsUsed(T+1,0,N)   :- idsUsed(T,max_branch,N), not splitAt(T,max_branch), time(T+1).
:- splitAt(T,B), idsUsed(T,B,max_branch).
nextBr(T,B,N+1) :- splitAt(T,B), idsUsed(T,B,N), N < max_branch.

%# (3), (4) / T8: sensing results ---------------------------------------------------------
% The positive result stays in B, the negative one goes to the child; a real result
% (sensed/2) disables the projection that contradicts it.
sRes(F,T,B)       :- split(T,B,F), not sensed(neg(F),T).
sRes(neg(F),T,B1) :- split(T,B,F), nextBr(T,B,B1), not sensed(F,T).

%# Knowledge -----------------------------------------------------------------------------
% Every rule is positive in knows/4: for a fixed plan, knowledge is a least fixpoint.

% T1: initial knowledge.
knows(L,0,0,0) :- init(L), uBr(0,0).

% T2: the oneof groups (exactly one literal held initially) and or-clauses (at least
% one), at every node: a known member excludes the other members of its oneof group;
% when every other member is known false, the remaining one held.
knows(LC,0,T1,B) :- oneof(G,L), knows(L,0,T1,B), oneof(G,L2), L2 != L, compl(L2,LC).
knows(L,0,T1,B)  :- oneof(G,L), uBr(T1,B),
                    knows(LC,0,T1,B) : oneof(G,L2), L2 != L, compl(L2,LC).
knows(L,0,T1,B)  :- orClause(G,L), uBr(T1,B),
                    knows(LC,0,T1,B) : orClause(G,L2), L2 != L, compl(L2,LC).

% T2 at every step, for a oneof group that every action keeps exactly-one (oneGroup/1,
% invariants.lp): exactly one member holds at every step, not only initially.
knows(LC,T,T1,B) :- oneGroup(G), oneof(G,L), knows(L,T,T1,B), oneof(G,L2), L2 != L,
                    compl(L2,LC).
knows(L,T,T1,B)  :- oneGroup(G), oneof(G,L), uBr(T1,B), time(T), T <= T1,
                    knows(LC,T,T1,B) : oneof(G,L2), L2 != L, compl(L2,LC).

% T3: knowledge is never forgotten.
knows(L,T,T1+1,B) :- knows(L,T,T1,B), uBr(T1+1,B).

% T9: a child inherits its parent's knowledge at the split.
knows(L,T,T1+1,B1) :- knows(L,T,T1,B), nextBr(T1,B,B1), uBr(T1+1,B1).

% T8: a sensing result is known one step after the sensing action.
knows(L,T,T+1,B) :- sRes(L,T,B), uBr(T+1,B).

% An applied EP is known not to fire: one of its conditions is known false.
kNotFire(E,T,T1,B) :- app(E,T,T1,B), hasCond(E,C), compl(C,CC), knows(CC,T,T1,B).

% T4: forward inertia: L persists from T to T+1 when every EP applied at T with the
% complementary effect is known not to fire.
knows(L,T+1,T1,B) :- knows(L,T,T1,B), T < T1, compl(L,LC),
                     kNotFire(E,T,T1,B) : app(E,T,T1,B), hasEff(E,LC).

% T5: backward inertia: L held at T when it holds at T+1 and every EP applied at T with
% effect L is known not to fire.
knows(L,T,T1,B) :- knows(L,T+1,T1,B), time(T), T < T1,
                   kNotFire(E,T,T1,B) : app(E,T,T1,B), hasEff(E,L).

% T6a: causation: an applied EP whose conditions are all known makes its effect known.
knows(L,T+1,T1,B) :- app(E,T,T1,B), hasEff(E,L), knows(C,T,T1,B) : hasCond(E,C).

% T6b: positive postdiction: the effect was false at T and true at T+1, and every other
% EP applied at T with that effect is known not to fire: E fired, its conditions held.
knows(C,T,T1,B) :- app(E,T,T1,B), hasEff(E,L), compl(L,LC), hasCond(E,C),
                   knows(LC,T,T1,B), knows(L,T+1,T1,B),
                   kNotFire(E2,T,T1,B) : app(E2,T,T1,B), hasEff(E2,L), E2 != E.

% T6c: negative postdiction: the effect is false at T+1 and all conditions but one held
% at T: the remaining one was false.
knows(CC,T,T1,B) :- app(E,T,T1,B), hasEff(E,L), compl(L,LC), knows(LC,T+1,T1,B),
                    hasCond(E,C), compl(C,CC), knows(C2,T,T1,B) : hasCond(E,C2), C2 != C.

% Known-whether.
kw(F,T,T1,B) :- knows(F,T,T1,B), fl(F).
kw(F,T,T1,B) :- knows(neg(F),T,T1,B).

% Consistency: no valid node knows a literal and its complement.
:- knows(F,T,T1,B), knows(neg(F),T,T1,B), uBr(T1,B).

%# Goals (T10) ------------------------------------------------------------------------------
goalLit(L) :- goal(L).
goalLit(L) :- sGoal(L).
wGoal(T,B) :- uBr(T,B), knows(L,T,T,B) : goalLit(L).
notGoal(T,B) :- uBr(T,B), not wGoal(T,B).
sGoalAt(T,B) :- uBr(T,B), knows(L,T,T,B) : sGoal(L).
% Weak goal: some leaf (a valid node at the horizon) knows the goal; strong goal
% (strong_goals = 1): every leaf knows the sGoal/1 literals.
goalSomewhere :- wGoal(horizon,_).
:- not goalSomewhere, not inputError.
:- uBr(horizon,B), not sGoalAt(horizon,B), strong_goals = 1.

% The display, the output contract of hapx_base.lp too.
#include "show.lp".
