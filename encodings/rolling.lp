%*
Purpose: one ground program for every decision of a long run.  The steps are
         shifted: the present is step start (= past_window), the window of the
         knowledge state is 0..start, and the plan runs from start to the horizon.
         The knowledge state comes as #external atoms (state/2 and stateApp/2 of
         state.lp) that the controller switches at every decision, so a decision
         grounds nothing new and the solver keeps what it learnt, as in potassco's
         robots example.  The initial state is at step start-N for a state at step
         N <= past_window (initialStep/1, switched too), and before the window later;
         the steps before it are empty (nothing is known about them, so nothing
         is derived about them that the steps after it do not already know).
         Run with -c initial=-1.
Input predicates:  state/2, stateApp/2, stateInit/1, stateTouched/1, initialStep/1,
                   goal/1  (#external: the controller switches them);
                   knowable/1 (facts, optional: the literals a state may know)
Used predicates:   compl/2, hasEP/2 (hapx_base.lp), state.lp's rules
Output predicates: (those of hapx_base.lp, path.lp and state.lp)
Call:              python only (hapx.planning.paths.RollingPlanner): hapx_base.lp path.lp
                   state.lp rolling.lp -c start=W -c past_window=W -c initial=-1
*%

%*! knowable(L)
A state of this run may know L (the controller gives them: every literal that relaxed
reachability reaches from the first state, hapx.planning.reach.Reachability.knowable).  Only
the knowable literals get state externals, so the literals no state can know add no
atoms to the program.
When a state knows another one (a lying sensor believed, SPEC §5), the controller
builds the program again without knowable/1.  Without any knowable/1 fact, every
literal is knowable.
Args:
  - L: a literal, F or neg(F)
*%
#defined knowable/1.
stateLit(L) :- knowable(L).
stateLit(L) :- compl(L,_), not someKnowable.
someKnowable :- knowable(_).

% The knowledge state of state.lp (state/2, stateApp/2, stateInit/1, stateTouched/1)
% as externals; initialStep/1 (hapx_base.lp): the initial state is about step T of the
% shifted program.
#external state(L,T) : stateLit(L), T = 0..start.
#external stateApp(E,T) : hasEP(_,E), T = 0..start-1.
#external initialStep(T) : T = 0..start.
#external stateInit(L) : stateLit(L).
#external stateTouched(F) : fl(F).
% goal/1 (hapx_base.lp) as an external: the goal now (weak), so that a long run sets
% one goal after the other without grounding anew.  Only for the knowable literals
% (stateLit/1): a goal no state of the run can know gets no atoms (each goal external
% costs hapx_base.lp's wGoal/2 a condition at every node).  For a goal outside them the
% controller builds the program again without knowable/1, as for a state outside them.
#external goal(L) : stateLit(L).

% initialStep/1 comes from the controller, not from the constant.
:- initial >= 0.

%# Slices ground ahead of the horizon (hapx.planning.paths.AHEAD) ---------------------------------
%*! beyond(T)
Step T lies after the horizon of this solve (the planner switches it): nothing is done
there.  The slices ground for longer plans then cost a shorter plan's solve only
propagation (every action of theirs is false), not the search over their choices.
Args:
  - T: a step
*%
#external beyond(T) : time(T).
:- occ(_,T,_), beyond(T), time(T).
