%*
Purpose: the h-approximation (HPX) of Eppe, Bhatt & Dylla (LPNMR 2013) as used by
         Eppe & Bhatt, "Narrative based Postdictive Reasoning for Cognitive Robotics":
         conditional plans with sensing, knowledge about past and present, and
         postdiction.  A stable model is a conditional plan (a tree of branches).
Input predicates:  fl/1, a/1, ea/1, hasEP/2, hasCond/2, hasEff/2, hasPre/2, hasKP/2,
                   init/1, oneof/2, orClause/2, goal/1, sGoal/1   (translator, SPEC §2)
Used predicates:   exec/3, sensed/2, brInvalid/2  (the narrative, defined by online.lp);
                   assumeResults/0 (path.lp: no splits)
Output predicates: occ/3, nextBr/3, split/3, sRes/3, uBr/2, wGoal/2, knows/4   (#show)
Defined predicates: apply/3, app/4, appEff/4, kw/4, notGoal/2, knowsInit/3, touched/3, sensing/3,
                   split/3, compl/2, fluentOf/2, fixedLit/1, time/1, br/1, possible/3,
                   executed/2
                   (read by the other encodings; not shown)
Call (one shot):   clingo encodings/hapx_base.lp FACTS -c horizon=N
                   (from a knowledge state: with state.lp and -c start=N; see its header)

Time.  Horizon N: actions at steps 0..N-1, goals checked at step N.
       knows(L,T,T1,B): at step T1 in branch B it is known that L held at step T, T <= T1.

Incremental grounding.  Every rule that depends on time carries exactly one atom
time(K), where K is the step of its head (for knows/4 the step T1 at which something
is known).  Rules never look at atoms of a later step than K, so the runner can
ground the rules of step K when it extends the horizon to K (it rewrites time(K) to
K = t inside `#program step(t)`); rules that mention `horizon` are the goal checks
of `#program check(t)`.  One shot, time/1 simply ranges over 0..horizon.
*%

%# Interface: inputs and shown outputs (docs/PREDICATES.md) -------------------------------
%*! fl(F)
F is a fluent.
Args:
  - F: a fluent (fl/1)
*%
%*! a(A)
A is an action (endogenous or exogenous).
Args:
  - A: a ground action term
*%
%*! ea(A)
Action A is exogenous: the agent never does it; it is abduced (explain.lp), or
requested by a plan when the domain marks it requestable (request.lp).
Args:
  - A: an action (a/1)
*%
%*! hasEP(A,E)
E is an effect proposition of action A.
Args:
  - A: an action (a/1)
  - E: an effect proposition, ep(A,I)
*%
%*! hasCond(E,L)
L is a condition of effect proposition E.
Args:
  - E: an effect proposition, ep(A,I)
  - L: a literal, F or neg(F)
*%
%*! hasEff(E,L)
L is the effect of effect proposition E (one literal per EP).
Args:
  - E: an effect proposition, ep(A,I)
  - L: a literal, F or neg(F)
*%
%*! hasPre(A,L)
Action A is executable only where L is known (executability condition).
Args:
  - A: an action (a/1)
  - L: a literal, F or neg(F)
*%
%*! hasKP(A,F)
Action A senses fluent F (a knowledge proposition).
Args:
  - A: an action (a/1)
  - F: a fluent (fl/1)
*%
%*! init(L)
L is known to hold at the initial step.
Args:
  - L: a literal, F or neg(F)
*%
%*! oneof(G,L)
Exactly one literal of group G holds initially.
Args:
  - G: the group (an integer)
  - L: a literal, F or neg(F)
*%
%*! orClause(G,L)
At least one literal of group G holds initially.
Args:
  - G: the clause (an integer)
  - L: a literal, F or neg(F)
*%
%*! goal(L)
L is a weak goal literal: known in at least one leaf.
Args:
  - L: a literal, F or neg(F)
*%
%*! sGoal(L)
L is a strong goal literal: known in every leaf (with strong_goals = 1).
Args:
  - L: a literal, F or neg(F)
*%
%*! occ(A,T,B)
Action A occurs at step T in branch B (planned, executed or, with explain.lp, abduced).
Args:
  - A: an action (a/1)
  - T: a step
  - B: a branch (0 is the root)
*%
%*! nextBr(T,B,B1)
Sensing at step T in branch B created the child branch B1 (the negative result).
Args:
  - T: the step of the sensing action
  - B: the parent branch
  - B1: the child branch
*%
%*! sRes(L,T,B)
L is the (projected) result of sensing at step T in branch B.
Args:
  - L: the result, F or neg(F)
  - T: the step of the sensing action
  - B: the branch that takes the result
*%
%*! uBr(T,B)
Node (T,B) is valid: branch B exists at step T.
Args:
  - T: a step
  - B: a branch (0 is the root)
*%
%*! wGoal(T,B)
Every goal literal (weak goal/1 and strong sGoal/1) is known at step T in branch B.
Args:
  - T: a step
  - B: a branch (0 is the root)
*%
%*! knows(L,T,T1,B)
At step T1 in branch B it is known that literal L held at step T (T <= T1): the
h-approximation's knowledge, by inertia, causation, sensing and postdiction.
Args:
  - L: a literal, F or neg(F)
  - T: the step L is about
  - T1: the step at which it is known (T <= T1)
  - B: a branch (0 is the root)
*%

%*! horizon
The last step; the goal is checked there.
*%
#const horizon = 2.

%*! max_branch
Branch ids are 0..max_branch (0 is the root); a plan has at most max_branch sensing
splits.  Raise it for problems with many contingencies (the runner does so).
*%
#const max_branch = 7.

%*! strong_goals
1: sGoal/1 literals must be known in every leaf (strong plan);
0: treat them as weak goals, known in at least one leaf (online weak planning).
*%
#const strong_goals = 1.

%*! past_window
How far back knowledge about the past reaches: knows(L,T,T1,B) (and app/4) only for
T1 - T <= past_window; -1 (default): no bound, the seed's h-approximation.  A bound
makes the ground program linear instead of quadratic in the horizon.  It only drops
knowledge, so it stays sound; it loses postdiction that reaches further back than
the window (a sensing result about T+W+1 cannot explain an action at T).  Needs
past_window >= 1 (sensing results are knowledge about the step before).
*%
#const past_window = -1.

%*! max_actions
Concurrency limit: at most max_actions of the agent's own actions per node; 0: no limit.
*%
#const max_actions = 0.

%*! start
The first step of the program: 0 (default) plans from the initial state (init/1,
oneof/2, orClause/2); start = N > 0 plans from the knowledge state at step N that
state.lp reads (the controller's knowledge of the lived path: knowledge about steps
N-past_window..N and the effect propositions applied there).  Steps before N are not
ground again: the cost of a decision does not grow with the steps already lived.
*%
#const start = 0.

%*! initial
The step the initial state (init/1, oneof/2, orClause/2) is about: 0.  A program
whose steps are shifted (rolling.lp: one ground program for every decision) sets it
to -1 and says where the initial state is with the external initialStep/1.
*%
#const initial = 0.

%*! fixed_past
1 (default): knowledge about past steps is kept for every literal, as in the seed;
0: not for the literals of fixed fluents (fixedLit/1: no effect proposition of any
action has an effect on them, so they have the same value at every step).  What is
known of a fixed fluent now is then known of every step through knowsInit/3, which
carries it from step to step, and the knowledge about a past step that causation,
inertia and postdiction read about a fixed condition of an applied EP is brought
back from the present (the rule after T6c): the knowledge about the present is the
same, the ground program smaller, and its positive loops (forward against backward
inertia) fewer.  For programs that read the present only: a path planner (hapx.planning.paths,
show_past = 0) sets 0.
*%
#const fixed_past = 1.

#defined ea/1.      #defined hasPre/2.  #defined hasKP/2.   #defined hasCond/2.
#defined init/1.    #defined oneof/2.   #defined orClause/2.
#defined goal/1.    #defined sGoal/1.   #defined exec/3.    #defined sensed/2.
#defined brInvalid/2. #defined assumeResults/0.

% Malformed facts and constants out of range are error/1 atoms (errors.lp), and with
% one of them no step is ground: the answer shows the errors, not UNSATISFIABLE.
#include "errors.lp".
% The search heuristic, the weak-path mode and the display (the output contract) are
% files of their own; this file includes them, so that it is the drop-in program.
#include "heuristic.lp".
#include "weakpath.lp".
#include "show.lp".
% The mutex groups and the exclusive pairs of EPs (the concurrency rule, below).
#include "invariants.lp".
time(start..horizon) :- not inputError.
br(0..max_branch).
% The same errors in the multi-shot form, which has no time/1 to empty (the Python
% side checks the facts first): a negative max_branch would let sensing split without
% a negative branch; past_window = 0 would make sensing useless (its result is about
% the step before).
:- max_branch < 0, time(start).
:- start < 0, time(start).

%*! recall(T,T1)
At step T1 knowledge about step T is kept (T <= T1, within past_window).
Args:
  - T: the step the knowledge is about
  - T1: the step at which it is kept
*%
recall(T,T1) :- time(T1), T = 0..T1, past_window < 0.
recall(T,T1) :- time(T1), T = T1-past_window..T1, T >= 0, past_window >= 0.
:- past_window = 0, time(start).

%# Literals ----------------------------------------------------------------------
%*! compl(L,LC)
LC is the complement of literal L.
Args:
  - L: a literal, F or neg(F)
  - LC: its complement, neg(F) or F
*%
compl(F,neg(F)) :- fl(F).
compl(neg(F),F) :- fl(F).

%# Branches: the nodes of the plan tree (seed rules (6a)/(6b)) ---------------------
% A branch persists unless the narrative invalidates it (6a); a child exists from the
% step after its creation unless the narrative invalidates it (6b).
uBr(start,0).
uBr(T,B)  :- uBr(T-1,B), not brInvalid(T-1,B), time(T), T > start.
uBr(T,B1) :- nextBr(T-1,B,B1), not brInvalid(T-1,B1), time(T), T > start.

%# Plan generation (seed rule (2)) ---------------------------------------------------
% Only endogenous actions are planned, only where the goal is not reached yet, only
% where nothing was physically executed (the narrative decides there), and only when
% the executability conditions are known.
executed(T,B) :- exec(_,T,B), time(T).
possible(A,T,B) :- a(A), not ea(A), uBr(T,B), time(T), knows(L,T,T,B) : hasPre(A,L).
{ occ(A,T,B) : possible(A,T,B) } :- uBr(T,B), notGoal(T,B), not executed(T,B), time(T).
:- occ(_,horizon,_).

%*! apply(E,T,B)
Effect proposition E is applied at step T in branch B: its action occurs there.
Args:
  - E: an effect proposition, ep(A,I)
  - T: a step
  - B: a branch (0 is the root)
*%
apply(E,T,B) :- occ(A,T,B), hasEP(A,E), time(T).

%*! app(E,T,T1,B)
At step T1 in branch B it is known that E was applied at step T < T1 on B's path:
the branch's own actions, and, for a child, those of its ancestors up to the split
(the child shares its parent's history, SPEC §4).
Args:
  - E: an effect proposition, ep(A,I)
  - T: the step of its action
  - T1: the step at which it is known
  - B: a branch (0 is the root)
*%
app(E,T,T1,B)  :- apply(E,T,B), T1 = T+1, uBr(T1,B), time(T1).
app(E,T,T1,B)  :- app(E,T,T1-1,B), uBr(T1,B), recall(T,T1), time(T1), T1 > 0.
app(E,T,T1,B1) :- app(E,T,T1-1,B), nextBr(T1-1,B,B1), uBr(T1,B1), recall(T,T1), time(T1),
                  T1 > 0.
app(E,T,T1,B1) :- apply(E,T,B), T1 = T+1, nextBr(T,B,B1), uBr(T1,B1), time(T1).

%# Executability and concurrency ------------------------------------------------------
% An action occurs only where all its executability conditions are known (also when
% the narrative says it was executed).
:- occ(A,T,B), hasPre(A,L), not knows(L,T,T,B), time(T).
% The concurrency rule (SPEC §4).  No two actions with the same effect literal occur at
% one node (several EPs of one action may share it: PDDL `when` effects); two EPs with
% complementary effects are applied at one node only when no world fires both
% (exclusive/2, invariants.lp).  (Counted per literal, not compared pairwise, wherever
% the literal allows: linear in the number of EPs; and only for the literals that two
% actions have, multiEffect/1: the count is the costliest rule of a step to ground,
% and where it cannot fail it need not be ground at all.)
%*! effectAt(L,T,B)
Some EP with effect literal L is applied at node (T,B).
Args:
  - L: a literal, F or neg(F) (an effect)
  - T: a step
  - B: a branch (0 is the root)
*%
effectAt(L,T,B) :- apply(E,T,B), hasEff(E,L), time(T).
%*! actionEffect(A,L)
Action A has an EP with effect literal L.
Args:
  - A: an action (a/1)
  - L: a literal, F or neg(F)
*%
actionEffect(A,L) :- hasEP(A,E), hasEff(E,L).
%*! multiEffect(L)
At least two actions have an EP with effect literal L.
Args:
  - L: a literal, F or neg(F)
*%
multiEffect(L) :- actionEffect(A1,L), actionEffect(A2,L), A1 < A2.
:- effectAt(L,T,B), multiEffect(L), #count{ A : occ(A,T,B), actionEffect(A,L) } > 1, time(T).
% Complementary effects: where no pair of EPs on F and neg(F) is exclusive, one
% constraint per literal; otherwise one per pair that is not exclusive (clash/2).
%*! apartEffect(F)
Some EP with effect F and some EP with effect neg(F) are exclusive (exclusive/2).
Args:
  - F: a fluent (fl/1)
*%
apartEffect(F) :- hasEff(E1,F), hasEff(E2,neg(F)), exclusive(E1,E2).
%*! clash(E1,E2)
E1 (effect F) and E2 (effect neg(F)) may fire in one world, and F has exclusive pairs
(apartEffect/1): E1 and E2 are never applied at one node.
Args:
  - E1: an effect proposition with a positive effect
  - E2: an effect proposition with the complementary effect
*%
clash(E1,E2) :- apartEffect(F), hasEff(E1,F), hasEff(E2,neg(F)), not exclusive(E1,E2).
:- effectAt(F,T,B), effectAt(neg(F),T,B), fl(F), not apartEffect(F), time(T).
:- apply(E1,T,B), apply(E2,T,B), clash(E1,E2), time(T).

% At most max_actions actions of the agent per node (when max_actions > 0).
:- uBr(T,B), max_actions > 0, #count{ A : occ(A,T,B), not ea(A) } > max_actions, time(T).

%# Sensing and branching (seed rules (3)-(4), T7-T9 of HPX) ---------------------------
%*! sensing(T,B,F)
A sensing action for F occurs at node (T,B) and F is not known-whether there.  At
most one such action per node.
Args:
  - T: a step
  - B: a branch (0 is the root)
  - F: the sensed fluent (hasKP/2)
*%
sensing(T,B,F) :- occ(A,T,B), hasKP(A,F), not kw(F,T,T,B), time(T).
:- uBr(T,B), #count{ F : sensing(T,B,F) } > 1, time(T).

%*! split(T,B,F)
Sensing F at node (T,B) splits the branch: the positive result stays in B, the
negative one goes to a new child branch.  (With path.lp, assumeResults holds and the
plan assumes one result instead: a path, no split.)
Args:
  - T: the step of the sensing action
  - B: the branch that splits
  - F: the sensed fluent
*%
split(T,B,F) :- sensing(T,B,F), not assumeResults, time(T).
splitAt(T,B) :- split(T,B,_), time(T).

%*! idsUsed(T,B,N)
Stable child ids: ids are handed out in the order of the splitting nodes, by step
and then by parent id; N ids (1..N) are taken before node (T,B).  The same tree
gives the same ids in every solve, and the nodes already executed online keep
their ids, because before the current step only the executed path is valid.
Args:
  - T: a step
  - B: a branch id, 0..max_branch
  - N: the number of child ids taken before node (T,B)
*%
idsUsed(start,0,0).
idsUsed(T,B+1,N+1) :- idsUsed(T,B,N), splitAt(T,B), br(B+1), N < max_branch, time(T).
idsUsed(T,B+1,N)   :- idsUsed(T,B,N), not splitAt(T,B), br(B+1), time(T).
idsUsed(T,0,N+1)   :- idsUsed(T-1,max_branch,N), splitAt(T-1,max_branch), N < max_branch, time(T),
                      T > start.
idsUsed(T,0,N)     :- idsUsed(T-1,max_branch,N), not splitAt(T-1,max_branch), time(T),
                      T > start.
% Out of branch ids: no plan with this many splits (raise max_branch).
:- splitAt(T,B), idsUsed(T,B,max_branch), time(T).

% A child's id is always larger than its parent's (the parent's own creation is among
% the N splits before), so N >= B: redundant for the solver, but it spares the
% grounder every (parent, child) pair with child <= parent, and the knowledge such a
% child would inherit.
nextBr(T,B,N+1) :- splitAt(T,B), idsUsed(T,B,N), N < max_branch, N >= B, time(T).

% A real sensing result (sensed/2) disables the projection that contradicts it (seed
% rules (3)-(4)).
sRes(F,T,B)       :- split(T,B,F), not sensed(neg(F),T), time(T).
sRes(neg(F),T,B1) :- split(T,B,F), nextBr(T,B,B1), not sensed(F,T), time(T).

%# Knowledge ---------------------------------------------------------------------------
% All knowledge rules are positive in knows/4: for a fixed plan, knowledge is the
% least fixpoint of these rules (the first trap of SPEC §4 does not arise).

% - initial knowledge (T1 of HPX) ----
knows(L,0,0,0) :- init(L), start = 0.

% - oneof and or-clauses about the initial state (T2 of HPX): below, on knowsInit/3 ----
%*! initialStep(T)
The initial state (init/1, oneof/2, orClause/2) is about step T: step `initial`, 0.
(rolling.lp shifts the steps and says where it is, as an external: step T of the
shifted program.)
Args:
  - T: a step
*%
initialStep(initial) :- initial >= 0.

%# The initial state, also beyond the window ---------------------------------------
% With a bounded past_window the initial step leaves the window after past_window
% steps, and what the oneof/or groups tell about it would be lost.  knowsInit/3 keeps
% the knowledge about the initial state for good (one atom per literal and node, not
% one per step), and links it with the present for the fluents nothing has touched.
% Without a window (past_window = -1) it adds nothing that T2-T5 do not derive.

%*! fluentOf(L,F)
L is the literal F or neg(F).
Args:
  - L: a literal, F or neg(F)
  - F: its fluent (fl/1)
*%
fluentOf(F,F) :- fl(F).
fluentOf(neg(F),F) :- fl(F).

%*! fixedLit(L)
With fixed_past = 0: L is a literal of a fluent on which no effect proposition (of any
action, exogenous ones included) has an effect; no knowledge about the past is kept
about it (see fixed_past).
Args:
  - L: a literal, F or neg(F)
*%
effectFluent(F) :- hasEff(_,L), fluentOf(L,F).
fixedLit(L) :- fluentOf(L,F), not effectFluent(F), fixed_past = 0.

%*! touched(F,T1,B)
At step T1 in branch B some effect proposition with an effect on F has been applied on
B's path (it may not have fired).  An untouched fluent still has its initial value.
Args:
  - F: a fluent
  - T1: the step
  - B: the branch
*%
touched(F,T1,B)  :- app(E,_,T1,B), hasEff(E,L), fluentOf(L,F), time(T1).
touched(F,T1,B)  :- touched(F,T1-1,B), uBr(T1,B), time(T1), T1 > start.
touched(F,T1,B1) :- touched(F,T1-1,B), nextBr(T1-1,B,B1), uBr(T1,B1), time(T1), T1 > start.

%*! knowsInit(L,T1,B)
At step T1 in branch B it is known that literal L held in the initial state.
Args:
  - L: a literal
  - T1: the step at which it is known
  - B: the branch
*%
% - what is known about the initial step ...
knowsInit(L,T1,B)  :- knows(L,T0,T1,B), initialStep(T0), time(T1).
% - ... is never forgotten (T3), also in a child (T9), also beyond the window ...
knowsInit(L,T1,B)  :- knowsInit(L,T1-1,B), uBr(T1,B), time(T1), T1 > start.
knowsInit(L,T1,B1) :- knowsInit(L,T1-1,B), nextBr(T1-1,B,B1), uBr(T1,B1), time(T1), T1 > start.
% - ... and is known about the initial step while that is in the window.
knows(L,T0,T1,B) :- knowsInit(L,T1,B), initialStep(T0), recall(T0,T1), uBr(T1,B), time(T1).
% - An untouched fluent has its initial value at every step (inertia, T4/T5, over the
%   whole path at once): what is known about it now held initially (what is known
%   about an earlier step is known now: forward inertia, nothing touched it) ...
knowsInit(L,T1,B) :- knows(L,T1,T1,B), fluentOf(L,F), not touched(F,T1,B), time(T1).
% ... and what held initially holds now.
knows(L,T1,T1,B) :- knowsInit(L,T1,B), fluentOf(L,F), not touched(F,T1,B), uBr(T1,B),
                    time(T1).
% - Exactly one literal of a oneof group held initially: a known member excludes the
%   others, and when all other members are known false, the remaining one held;
%   the same for an or-clause (at least one) (T2).
knowsInit(LC,T1,B) :- oneof(G,L), knowsInit(L,T1,B), oneof(G,L2), L2 != L, compl(L2,LC),
                      time(T1).
knowsInit(L,T1,B) :- oneof(G,L), uBr(T1,B), time(T1),
                     knowsInit(LC,T1,B) : oneof(G,L2), L2 != L, compl(L2,LC).
knowsInit(L,T1,B) :- orClause(G,L), uBr(T1,B), time(T1),
                     knowsInit(LC,T1,B) : orClause(G,L2), L2 != L, compl(L2,LC).
:- knowsInit(F,T1,B), knowsInit(neg(F),T1,B), uBr(T1,B), time(T1).

% - T2 at every step, for a oneof group that every action keeps exactly-one and some
%   action changes (oneGroup/1, changedGroup/1; a group that no action changes has
%   its initial members at every step, through knowsInit/3 above) ----
%*! changedGroup(G)
Some EP makes a member of oneof group G true or false.
Args:
  - G: a oneof group
*%
changedGroup(G) :- addsMember(G,_,_).
changedGroup(G) :- deletesMember(G,_,_).
%*! movingMember(G,L)
L is a member of an exactly-one group G that some action changes.
Args:
  - G: a oneof group (oneGroup/1, changedGroup/1)
  - L: a member
*%
movingMember(G,L) :- oneGroup(G), changedGroup(G), oneof(G,L).
knows(LC,T,T1,B) :- movingMember(G,L), knows(L,T,T1,B), movingMember(G,L2), L2 != L,
                    compl(L2,LC), time(T1).
knows(L,T,T1,B)  :- movingMember(G,L), recall(T,T1), uBr(T1,B), time(T1),
                    knows(LC,T,T1,B) : oneof(G,L2), L2 != L, compl(L2,LC).

% - knowledge is never forgotten (persistence, T3; with fixed_past = 0, knowsInit/3
%   keeps what is known of a fixed fluent instead) ----
knows(L,T,T1,B) :- knows(L,T,T1-1,B), uBr(T1,B), recall(T,T1), not fixedLit(L), time(T1),
                   T1 > 0.

% - a child branch inherits its parent's knowledge at the split (T9) ----
knows(L,T,T1,B1) :- knows(L,T,T1-1,B), nextBr(T1-1,B,B1), uBr(T1,B1), recall(T,T1),
                    not fixedLit(L), time(T1), T1 > 0.

% - sensing results are known one step after sensing (T8) ----
knows(L,T,T1,B) :- sRes(L,T,B), T1 = T+1, uBr(T1,B), time(T1).

%*! appCond(E,T,T1,B)
app/4 of an EP with conditions (hasCond/2): the rules about conditions below read
it, not app/4.  gringo joins their bodies before it looks at hasCond/2, so over
app/4 they cost the grounding of every applied EP, also one without conditions (in a
domain whose EPs have none, a large part of the grounding for nothing).
Args:
  - E: an effect proposition with conditions
  - T: the step of its action
  - T1: the step at which the application is known
  - B: a branch (0 is the root)
*%
appCond(E,T,T1,B) :- app(E,T,T1,B), hasCond(E,_), time(T1).
%*! condEP(E)
EP E has conditions.
Args:
  - E: an effect proposition, ep(A,I)
*%
condEP(E) :- hasCond(E,_).

%*! kNotFire(E,T,T1,B)
At step T1 in branch B it is known that EP E, applied at step T, did not fire: one
of its conditions is known to have been false at T.
Args:
  - E: an effect proposition with conditions
  - T: the step of its action
  - T1: the step at which it is known
  - B: a branch (0 is the root)
*%
kNotFire(E,T,T1,B) :- appCond(E,T,T1,B), hasCond(E,C), compl(C,CC), knows(CC,T,T1,B),
                      time(T1).

%*! appEff(L,T,T1,B)
At step T1 in branch B it is known that an EP with effect L was applied at step T.
Args:
  - L: the effect literal, F or neg(F)
  - T: the step of the EP's action
  - T1: the step at which it is known
  - B: a branch (0 is the root)
*%
appEff(L,T,T1,B) :- app(E,T,T1,B), hasEff(E,L), time(T1).

%*! effectLit(L)
Some effect proposition (of any action) has effect literal L.
Args:
  - L: a literal, F or neg(F)
*%
effectLit(L) :- hasEff(_,L).
%*! effectCompl(L,LC)
LC is the complement of L, and an effect literal (effectLit/1).
Args:
  - L: a literal, F or neg(F)
  - LC: its complement, an effect literal
*%
effectCompl(L,LC) :- compl(L,LC), effectLit(LC).

%*! pastStep(T,T2,T1)
T2 = T+1, and both steps are in the window at step T1 (recall/2).
Args:
  - T: a step before T1
  - T2: the step after T
  - T1: the step at which knowledge about both is kept
*%
pastStep(T,T+1,T1) :- recall(T,T1), T < T1, time(T1).

%*! multiEP(A,L)
Action A has several EPs with effect literal L (PDDL `when` effects on one literal).
Args:
  - A: an action (a/1)
  - L: a literal, F or neg(F)
*%
multiEP(A,L) :- hasEP(A,E1), hasEP(A,E2), hasEff(E1,L), hasEff(E2,L), E1 < E2.
%*! soleEP(E)
E is the only EP of its action with its effect literal.
Args:
  - E: an effect proposition, ep(A,I)
*%
soleEP(E) :- hasEP(A,E), hasEff(E,L), not multiEP(A,L).
%*! soleEff(E,L)
E is the only EP of its action with effect literal L (soleEP/1, with its effect: one
static atom in a rule's body, which gringo joins first).
Args:
  - E: an effect proposition, ep(A,I)
  - L: its effect literal
*%
soleEff(E,L) :- hasEff(E,L), soleEP(E).
%*! multiEff(A,E,L)
E is one of the several EPs of action A with effect literal L (multiEP/2).
Args:
  - A: an action (a/1)
  - E: an effect proposition of A
  - L: its effect literal
*%
multiEff(A,E,L) :- hasEP(A,E), hasEff(E,L), multiEP(A,L).
%*! appMulti(A,L,T,T1,B)
At step T1 in branch B it is known that action A, which has several EPs with effect L
(some with conditions), was applied at step T.
Args:
  - A: an action (multiEP/2)
  - L: the effect literal
  - T: the step of the action
  - T1: the step at which it is known
  - B: a branch (0 is the root)
*%
appMulti(A,L,T,T1,B) :- appCond(E,T,T1,B), multiEff(A,E,L), time(T1).

% Inertia (T4, T5) asks that *every* applied EP with an effect on L be known not to
% fire.  Only one action with a given effect literal occurs at a node (the
% concurrency rule above; on a child's path its ancestors' nodes), so "every" is
% "none was applied, or the one applied is known not to fire, or the applying action
% has several and each is known not to fire": plain rules for the first two, a
% conditional literal only for the third (the same answer sets as hpx.lp's one rule,
% and they ground much faster).  A literal that is no EP's effect needs no look-up of
% appEff/4 at all (effectLit/1), and the step before comes from pastStep/3, not from
% T2-1: appEff/4 is recursive with knows/4 (through occ/3), and gringo makes an atom of
% every appEff/4 it looks up before the rest of the body holds (many atoms that no
% rule derives).
% - forward inertia (T4): L persists from T to T+1 when every applied EP with the
%   complementary effect is known not to fire ----
knows(L,T+1,T1,B) :- knows(L,T,T1,B), T < T1, time(T1), compl(L,LC), not effectLit(LC).
knows(L,T+1,T1,B) :- knows(L,T,T1,B), T < T1, time(T1), effectCompl(L,LC),
                     not appEff(LC,T,T1,B).
knows(L,T+1,T1,B) :- knows(L,T,T1,B), T < T1, time(T1), compl(L,LC),
                     soleEff(E,LC), appCond(E,T,T1,B), kNotFire(E,T,T1,B).
knows(L,T+1,T1,B) :- knows(L,T,T1,B), T < T1, time(T1), compl(L,LC), appMulti(A,LC,T,T1,B),
                     kNotFire(E,T,T1,B) : multiEff(A,E,LC).

% - backward inertia (T5): L held at T if it holds at T+1 and every applied EP with
%   effect L is known not to fire at T ----
knows(L,T,T1,B) :- knows(L,T2,T1,B), pastStep(T,T2,T1), not effectLit(L), not fixedLit(L),
                   time(T1).
knows(L,T,T1,B) :- knows(L,T2,T1,B), pastStep(T,T2,T1), effectLit(L), time(T1),
                   not appEff(L,T,T1,B).
knows(L,T,T1,B) :- knows(L,T2,T1,B), pastStep(T,T2,T1), time(T1),
                   soleEff(E,L), appCond(E,T,T1,B), kNotFire(E,T,T1,B).
knows(L,T,T1,B) :- knows(L,T2,T1,B), pastStep(T,T2,T1), time(T1), appMulti(A,L,T,T1,B),
                   kNotFire(E,T,T1,B) : multiEff(A,E,L).

% - causation (T6a): an applied EP whose conditions are all known makes its effect
%   known after the step (an EP without conditions: no conditional literal to ground) ----
knows(L,T+1,T1,B) :- app(E,T,T1,B), hasEff(E,L), not condEP(E), time(T1).
knows(L,T+1,T1,B) :- appCond(E,T,T1,B), hasEff(E,L), time(T1),
                     knows(C,T,T1,B) : hasCond(E,C).

% - positive postdiction (T6b): the effect changed from false to true, so an applied EP
%   with that effect fired; when it is the only one (soleEP/1, and one action per
%   effect literal at a node), or every other one is known not to fire, its
%   conditions held ----
knows(C,T,T1,B) :- appCond(E,T,T1,B), soleEff(E,L), compl(L,LC), hasCond(E,C),
                   knows(LC,T,T1,B), knows(L,T+1,T1,B), time(T1).
knows(C,T,T1,B) :- appCond(E,T,T1,B), multiEff(A,E,L), compl(L,LC), hasCond(E,C),
                   knows(LC,T,T1,B), knows(L,T+1,T1,B), time(T1),
                   kNotFire(E2,T,T1,B) : multiEff(A,E2,L), E2 != E.

% - negative postdiction (T6c): the effect is false after the step and all conditions
%   but one held, so the remaining condition was false ----
knows(CC,T,T1,B) :- appCond(E,T,T1,B), hasEff(E,L), compl(L,LC), knows(LC,T+1,T1,B),
                    hasCond(E,C), compl(C,CC), time(T1),
                    knows(C2,T,T1,B) : hasCond(E,C2), C2 != C.

% - with fixed_past = 0: what is known now of a fixed condition of an EP applied in the
%   window held at the EP's step (backward inertia, T5, over steps that cannot change
%   it), for causation, postdiction and kNotFire above ----
knows(C,T,T1,B) :- appCond(E,T,T1,B), hasCond(E,C0), fluentOf(C0,F), fluentOf(C,F), fixedLit(C),
                   knows(C,T1,T1,B), time(T1).

%*! kw(F,T,T1,B)
At step T1 in branch B it is known whether F held at step T.
Args:
  - F: a fluent (fl/1)
  - T: the step F is about
  - T1: the step at which it is known
  - B: a branch (0 is the root)
*%
kw(F,T,T1,B) :- knows(F,T,T1,B), fl(F), time(T1).
kw(F,T,T1,B) :- knows(neg(F),T,T1,B), time(T1).

% - consistency: no valid node knows a literal and its complement ----
:- knows(F,T,T1,B), knows(neg(F),T,T1,B), uBr(T1,B), time(T1).

%# Goals --------------------------------------------------------------------------------
goalLit(L) :- goal(L).
goalLit(L) :- sGoal(L).
wGoal(T,B) :- uBr(T,B), time(T), knows(L,T,T,B) : goalLit(L).

%*! notGoal(T,B)
Node (T,B) is valid and the goal is not reached there.
Args:
  - T: a step
  - B: a branch (0 is the root)
*%
notGoal(T,B) :- uBr(T,B), not wGoal(T,B), time(T).

sGoalAt(T,B) :- uBr(T,B), time(T), knows(L,T,T,B) : sGoal(L).
goalSomewhere(T) :- wGoal(T,_), time(T).

% Weak goal: some leaf (valid node at the horizon) reaches the goal.
:- not goalSomewhere(horizon), not inputError.
% Strong goal: every leaf knows the strong goal literals.
:- uBr(horizon,B), not sGoalAt(horizon,B), strong_goals = 1, not inputError.
