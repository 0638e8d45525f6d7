%*
Purpose: time for conditional plans: action durations, deadlines and the makespan,
         as difference constraints of clingo-dl (`&diff{ X - Y } <= K`: X - Y <= K over
         integer variables).  A separate file: without it the other encodings run
         unchanged on plain clingo; with it they need clingo-dl (1.5).
Input predicates:  duration/3, deadline/2   (translator: duration(A,Min,Max) seconds of
                   ground action A; deadline(L,S): L known to hold within S seconds)
Used predicates:   uBr/2, nextBr/3, occ/3, knows/4, wGoal/2, time/1   (hapx_base.lp)
Output predicates: nodeDur/3   (#show; start times: clingo-dl's variables s(T,B))
Defined predicates: actDur/2, pred/3, kSeen/3, firstKnown/3
Externals (online): measured/2 (set by the part took(t,b,d)), relaxDeadlines
Integer variables: s(T,B)       start time (seconds) of the valid node (T,B); s(0,0) = 0
                   dk(L,T,B)    start of the first node on (T,B)'s path where L is known
                                (for deadline literals, only where L was known so far)
                   makespan     at least the start of every valid node
Call (one shot):   python -m clingodl encodings/hapx_base.lp encodings/time.lp FACTS \
                       -c horizon=N [-c time_bound=min]
                   From Python: hapx.planning.timed.plan_timed, `run.py plan --timed`.

Makespan.  The variable makespan is only bounded from below here.  Minimising it is
the lowest priority (@0, below quality.lp's four): clingo-dl's Python module has no
--minimize-variable, so hapx.planning.timed bounds it, `&diff{ makespan - 0 } <= b` for
b = the last makespan - 1, keeping quality.lp's optimum, until no plan is left
(`plan --timed --optimize`).

Schedule.  The actions of a node run together and the node takes as long as its
longest action; an action without a duration takes 0 seconds, so a problem without
durations has every start time 0 and plans exactly as without this file.  A node
with no action (idle, or after the goal) takes 0 seconds.  Every node but the root
starts exactly when its predecessor ends: (T+1,B) after (T,B), and the first node
(T+1,B1) of a child B1 created by a split at (T,B) after (T,B).  The start times are
therefore determined by the plan (the earliest schedule, no waiting): waiting never
helps, since time only enters through upper bounds (deadlines).

Deadlines.  deadline(L,S): in every goal leaf (wGoal(horizon,B)), the first node on
the leaf's path at which L is known to hold (knows(L,T,T,B')) starts at most S seconds
after the start; a goal leaf where L was never known violates the deadline (for a
goal literal that cannot happen).  Leaves that miss the goal are not bound (a weak
plan's failure branches may be slow); a leaf that reaches the goal too late is not
turned into a failure leaf: it rules the plan out.

Incremental grounding.  As in hapx_base.lp: every rule that depends on time has one
atom time(K), K the step of its head; the rules that mention `horizon` are goal checks.
*%

%# Interface: inputs and shown outputs (docs/PREDICATES.md) -------------------------------
%*! duration(A,Min,Max)
Action A takes between Min and Max seconds.
Args:
  - A: an action (a/1)
  - Min: the shortest duration (seconds)
  - Max: the longest duration (seconds)
*%
%*! deadline(L,S)
In every goal leaf, L is known to hold within S seconds of the start.
Args:
  - L: a literal, F or neg(F)
  - S: seconds
*%
%*! nodeDur(T,B,D)
Node (T,B) takes D seconds: the longest duration of its actions (0 without one).
Args:
  - T: a step
  - B: a branch (0 is the root)
  - D: seconds
*%

%*! time_bound
Which end of a duration interval (:duration (MIN MAX)) the schedule uses:
max (default): pessimistic, the worst case: a plan that meets its deadlines with the
      longest durations meets them in every execution;
min: optimistic, the best case (a plan that may meet its deadlines).
*%
#const time_bound = max.

#defined duration/3.  #defined deadline/2.
#defined occ/3.       #defined nextBr/3.   #defined knows/4.   #defined wGoal/2.

% A misspelt time_bound gives no plan rather than a silently different schedule.
:- time_bound != min, time_bound != max.

%# Durations ----------------------------------------------------------------------
%*! actDur(A,D)
Action A takes D seconds (the Min or Max of its duration/3, by time_bound).
Args:
  - A: an action with a duration/3
  - D: seconds
*%
actDur(A,Min) :- duration(A,Min,_), time_bound = min.
actDur(A,Max) :- duration(A,_,Max), time_bound = max.

nodeDur(T,B,D) :- uBr(T,B), time(T), D = #max{ X,A : occ(A,T,B), actDur(A,X) ; 0 }.

%*! pred(T,B,P)
Node (T-1,P) is the predecessor of the valid node (T,B), T > 0: the same branch, or the
parent that created B by a split at T-1.
Args:
  - T: a step, T > 0
  - B: a branch (0 is the root)
  - P: the branch of the predecessor node at step T-1
*%
pred(T,B,B) :- uBr(T,B), uBr(T0,B), T0 = T-1, time(T), T > 0.
pred(T,B,P) :- nextBr(T0,P,B), T0 = T-1, uBr(T,B), time(T), T > 0.

%# Start times ----------------------------------------------------------------------
%*! measured(T,B)
Online: node (T,B) was executed and the world said how long it really took; the part
took(T,B,D) below (grounded by the controller) makes it true and fixes the real
duration in place of nodeDur.  False by default: offline nothing is measured.
Args:
  - T: a step
  - B: a branch (0 is the root)
*%
#external measured(T,B) : br(B), time(T).

% s(0,0) = 0.
&diff{ s(0,0) - 0 } <= 0 :- time(0).
&diff{ 0 - s(0,0) } <= 0 :- time(0).
% s(T,B) = s(T-1,P) + D: the node starts when its predecessor ends.
&diff{ s(T0,P) - s(T,B) } <= ND :- pred(T,B,P), T0 = T-1, nodeDur(T0,P,D), ND = -D,
                                   not measured(T0,P), time(T).
&diff{ s(T,B) - s(T0,P) } <= D  :- pred(T,B,P), T0 = T-1, nodeDur(T0,P,D),
                                   not measured(T0,P), time(T).
% makespan >= every start (the leaves' starts are the largest).
&diff{ s(T,B) - makespan } <= 0 :- uBr(T,B), time(T).

%# Deadlines --------------------------------------------------------------------------
%*! kSeen(L,T,B)
The deadline literal L is known at (T,B) or was known at an earlier node of its path.
Args:
  - L: a deadline literal (deadline/2)
  - T: a step
  - B: a branch (0 is the root)
*%
seenBefore(L,T,B) :- kSeen(L,T0,P), pred(T,B,P), T0 = T-1, time(T).
kSeen(L,T,B) :- deadline(L,_), knows(L,T,T,B), time(T).
kSeen(L,T,B) :- seenBefore(L,T,B), time(T).

%*! firstKnown(L,T,B)
(T,B) is the first node of its path at which the deadline literal L is known.
Args:
  - L: a deadline literal (deadline/2)
  - T: a step
  - B: a branch (0 is the root)
*%
firstKnown(L,T,B) :- deadline(L,_), knows(L,T,T,B), not seenBefore(L,T,B), time(T).

% dk(L,T,B) >= the start of that first node, carried along the path.
&diff{ s(T,B) - dk(L,T,B) } <= 0 :- firstKnown(L,T,B), time(T).
&diff{ dk(L,T0,P) - dk(L,T,B) } <= 0 :- seenBefore(L,T,B), pred(T,B,P), T0 = T-1, time(T).

%*! relaxDeadlines
Online: the controller switches this external on to ask whether a plan exists when
the deadlines are ignored (to tell "the deadline cannot be met" from "no plan").
*%
#external relaxDeadlines.

% Goal check: every goal leaf met L by S.
&diff{ dk(L,horizon,B) - 0 } <= S :- deadline(L,S), wGoal(horizon,B), kSeen(L,horizon,B),
                                     not relaxDeadlines.
:- deadline(L,_), wGoal(horizon,B), not kSeen(L,horizon,B), not relaxDeadlines.

#show.
#show nodeDur/3.

%# Online: measured durations (seed rule (1), for time) -----------------------------------
% The controller grounds took(t,b,d) once the executed node (t,b) is over and took d
% seconds: every successor of (t,b) starts exactly d seconds after it.  Not grounded in
% one shot (clingo grounds only base); the spec tests ground it as a `parts` entry.
#program took(t,b,d).
measured(t,b).
&diff{ s(T,B) - s(t,b) } <= d  :- pred(T,B,b), T = t+1.
&diff{ s(t,b) - s(T,B) } <= ND :- pred(T,B,b), T = t+1, ND = -d.
