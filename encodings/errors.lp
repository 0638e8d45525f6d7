%*
Purpose: errors in the input instead of a silent UNSATISFIABLE (SPEC §6), in the way
         asprin reports a bad preference specification: every malformed fact, and
         every constant out of its range, gives an atom error((TEXT,ARGS...)) that a
         plain clingo run shows; TEXT says what is wrong, ARGS name the facts or
         constants.  hapx_base.lp and hpx.lp include this file and ground no time
         step when there is an error (time/1 is empty), so the answer is the errors
         and nothing else; hapx (hapx.model.errors) turns them into messages and exit
         status 2.  Every rule reads facts and constants only: the grounder decides
         them, and a correct input costs one pass over its facts.
Input predicates:  fl/1, a/1, ea/1, hasEP/2, hasCond/2, hasEff/2, hasPre/2, hasKP/2,
                   init/1, oneof/2, orClause/2, goal/1, sGoal/1, requestable/1,
                   refused/1, abnormal/1, monitors/2
Used predicates:   (none)
Output predicates: error/1   (#show)
Defined predicates: inputError/0, literal/1
Call:              included by hapx_base.lp and hpx.lp; alone:
                   clingo encodings/errors.lp FACTS [-c horizon=N ...]
*%

%*! error(E)
The input is malformed: E = (TEXT,ARGS...), TEXT what is wrong, ARGS the facts or
constants concerned.
Args:
  - E: a tuple: a string, then the offending facts or constant values
*%
%*! inputError
Some error/1 holds: the encodings ground no time step.
*%

%*! abnormal(F)
Fluent F is an abnormality (the translator: a predicate named ab_..., SPEC §1): unknown
initially, changed by no action, learnt by postdiction.  Read by the Python side (the
postdicted events); the encodings treat it as any fluent.
Args:
  - F: a fluent (fl/1)
*%
%*! monitors(M,F)
While fluent M holds, F is monitored: the world reports F at every step (the
translator: M is the pseudo-fluent mon_f of SPEC §1).  Read by the world and the
controllers.
Args:
  - M: the monitoring pseudo-fluent (fl/1)
  - F: the monitored fluent (fl/1)
*%

#defined abnormal/1. #defined monitors/2.
#defined fl/1.      #defined a/1.       #defined ea/1.      #defined hasEP/2.
#defined hasCond/2. #defined hasEff/2.  #defined hasPre/2.  #defined hasKP/2.
#defined init/1.    #defined oneof/2.   #defined orClause/2.
#defined goal/1.    #defined sGoal/1.   #defined requestable/1.
#defined refused/1.

%*! literal(L)
L is a literal of a declared fluent: F or neg(F) with fl(F).
Args:
  - L: a literal, F or neg(F)
*%
literal(F) :- fl(F).
literal(neg(F)) :- fl(F).

%# The initial state --------------------------------------------------------------------
error(("complementary initial literals",init(F),init(neg(F)))) :- init(F), init(neg(F)).
error(("a oneof group needs two members or more",oneof(G,L))) :-
    oneof(G,L), #count{ L2 : oneof(G,L2) } < 2.
error(("an or-clause needs two literals or more",orClause(G,L))) :-
    orClause(G,L), #count{ L2 : orClause(G,L2) } < 2.

%# Actions and effect propositions --------------------------------------------------------
error(("an effect proposition of an undeclared action (a/1)",hasEP(A,E))) :-
    hasEP(A,E), not a(A).
error(("an effect of an undeclared effect proposition (hasEP/2)",hasEff(E,L))) :-
    hasEff(E,L), not hasEP(_,E).
error(("a condition of an undeclared effect proposition (hasEP/2)",hasCond(E,L))) :-
    hasCond(E,L), not hasEP(_,E).
error(("an effect proposition without an effect (hasEff/2)",hasEP(A,E))) :-
    hasEP(A,E), not hasEff(E,_).
error(("an effect proposition with two effects (one literal per EP)",hasEff(E,L))) :-
    hasEff(E,L), hasEff(E,L2), L != L2.
error(("an executability condition of an undeclared action (a/1)",hasPre(A,L))) :-
    hasPre(A,L), not a(A).
error(("a sensing action that is not declared (a/1)",hasKP(A,F))) :- hasKP(A,F), not a(A).
error(("an exogenous action that is not declared (a/1)",ea(A))) :- ea(A), not a(A).
error(("a requestable action that is not exogenous (ea/1)",requestable(A))) :-
    requestable(A), not ea(A).
error(("a refused request of an action that is not requestable (requestable/1)",
       refused(A))) :- refused(A), not requestable(A).

error(("an abnormality that is not a declared fluent (fl/1)",abnormal(F))) :-
    abnormal(F), not fl(F).
error(("monitoring between undeclared fluents (fl/1)",monitors(M,F))) :-
    monitors(M,F), not fl(M).
error(("monitoring between undeclared fluents (fl/1)",monitors(M,F))) :-
    monitors(M,F), not fl(F).

%# Literals over declared fluents -----------------------------------------------------------
error(("not a literal of a declared fluent (fl/1)",hasEff(E,L))) :- hasEff(E,L), not literal(L).
error(("not a literal of a declared fluent (fl/1)",hasCond(E,L))) :-
    hasCond(E,L), not literal(L).
error(("not a literal of a declared fluent (fl/1)",hasPre(A,L))) :- hasPre(A,L), not literal(L).
error(("not a declared fluent (fl/1)",hasKP(A,F))) :- hasKP(A,F), not fl(F).
error(("not a literal of a declared fluent (fl/1)",init(L))) :- init(L), not literal(L).
error(("not a literal of a declared fluent (fl/1)",oneof(G,L))) :- oneof(G,L), not literal(L).
error(("not a literal of a declared fluent (fl/1)",orClause(G,L))) :-
    orClause(G,L), not literal(L).
error(("not a literal of a declared fluent (fl/1)",goal(L))) :- goal(L), not literal(L).
error(("not a literal of a declared fluent (fl/1)",sGoal(L))) :- sGoal(L), not literal(L).

%# Constants ------------------------------------------------------------------------------
% (a constant that no loaded file defines is a symbol, which is greater than every
% number: the comparisons below are false for it)
error(("the constant horizon must be 0 or more",horizon)) :- horizon < 0.
error(("the constant max_branch must be 0 or more",max_branch)) :- max_branch < 0.
error(("the constant start must be 0 or more",start)) :- start < 0.
error(("the constant past_window must be -1 (no bound) or 1 or more",past_window)) :-
    past_window = 0.
error(("the constant past_window must be -1 (no bound) or 1 or more",past_window)) :-
    past_window < -1.
error(("the constant max_exo must be -1 (the seed's bound) or 0 or more",max_exo)) :-
    max_exo < -1.
error(("the constant exo_mod must be 1 or more",exo_mod)) :- exo_mod < 1.

inputError :- error(_).

#show.
#show error/1.
