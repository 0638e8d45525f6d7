%*
Purpose: a lower bound on the horizon of a path plan, by relaxed reachability of
         knowledge: layer K over-approximates the literals that can be known at step
         start+K (every literal the state knows about any step; effects of
         applicable actions whose conditions are reachable; both results of
         sensing; both signs of the conditions of an applied EP, for postdiction;
         every literal of a oneof/or group one of whose literals is reachable).
         Nothing is ever deleted, so the layers only grow.  The first layer that
         reaches every goal literal bounds the horizon from below; no such layer:
         no plan at any horizon (without exogenous help).  Stratified: the grounder
         alone decides it.
Input predicates:  state/2, stateInit/1, a/1, ea/1, hasPre/2, hasEP/2, hasCond/2, hasEff/2, hasKP/2,
                   oneof/2, orClause/2, goal/1, sGoal/1
Used predicates:   (none of the other encodings: load it alone with the facts)
Output predicates: reach/2, bound/1
Call:              clingo encodings/reach.lp FACTS STATE -c start=N -c max_layer=M
*%

%*! start
The step of the knowledge state (as in hapx_base.lp).
*%
#const start = 0.
%*! max_layer
The last layer computed (the largest horizon the caller would try).
*%
#const max_layer = 50.

#defined state/2.   #defined stateInit/1. #defined ea/1.      #defined hasPre/2.  #defined hasKP/2.
#defined hasCond/2. #defined oneof/2.   #defined orClause/2. #defined goal/1.
#defined sGoal/1.   #defined init/1.

layer(0..max_layer).
lit(F) :- fl(F).
lit(neg(F)) :- fl(F).
fluentOf(F,F) :- fl(F).
fluentOf(neg(F),F) :- fl(F).

%*! reach(L,K)
Literal L may be known at step start+K (an over-approximation).
Args:
  - L: a literal
  - K: the layer (steps after start)
*%
reach(L,0) :- state(L,_).
reach(L,0) :- stateInit(L).
reach(L,0) :- init(L), start = 0.
reach(L,K+1) :- reach(L,K), layer(K+1).

% - an action is possible when its executability conditions may be known ----
possible(A,K) :- a(A), not ea(A), layer(K), reach(L,K) : hasPre(A,L).
% - causation: an effect whose conditions may be known ----
reach(L,K+1) :- possible(A,K), hasEP(A,E), hasEff(E,L), layer(K+1), reach(C,K) : hasCond(E,C).
% - sensing: either result ----
reach(L,K+1) :- possible(A,K), hasKP(A,F), fluentOf(L,F), layer(K+1).
% - postdiction: either sign of a condition of an applied EP ----
reach(L,K+1) :- possible(A,K), hasEP(A,E), hasCond(E,C), fluentOf(C,F), fluentOf(L,F),
                layer(K+1).
% - oneof and or-clauses: any literal of the group ----
groupFl(G,F) :- oneof(G,L), fluentOf(L,F).
groupFl(G,F) :- orClause(G,L), fluentOf(L,F).
reach(L,K) :- reach(L1,K), fluentOf(L1,F1), groupFl(G,F1), groupFl(G,F), fluentOf(L,F).

%*! bound(K)
The first layer at which every goal literal may be known: no path plan has a
horizon shorter than start+K.
*%
goalLit(L) :- goal(L).
goalLit(L) :- sGoal(L).
reached(K) :- layer(K), reach(L,K) : goalLit(L).
bound(K) :- reached(K), not reached(K-1).

#show bound/1.
