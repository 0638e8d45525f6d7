%*
Purpose: plan quality (seed, "Assessing Plan Quality", rules 14-15) and the seed's
         lexicographic optimisation: fewest exogenous actions @4, highest strength @3,
         highest m-value @2, fewest actions @1.  Plain integer arithmetic, drop-in.
Input predicates:  mGoal/1, ea/1
Used predicates:   uBr/2, wGoal/2, knows/4, occ/3, numExo/2 (explain.lp, optional)
Output predicates: strength/2, mVal/2, numAct/2   (#show; it also shows explain.lp's numExo)
Defined predicates: leafs/2, goals/2, nodes/2, mSum/2
Call:              clingo encodings/hapx_base.lp encodings/quality.lp FACTS -c horizon=N
*%

%# Interface: inputs and shown outputs (docs/PREDICATES.md) -------------------------------
%*! mGoal(L)
L is a maintenance goal literal (soft: the m-value counts where it is known).
Args:
  - L: a literal, F or neg(F)
*%
%*! strength(S,T)
S percent of the leaves of the plan of horizon T reach the goal.
Args:
  - S: the strength, 0..100
  - T: the horizon
*%
%*! mVal(V,T)
The m-value of the plan of horizon T (the seed's rule 15).
Args:
  - V: the m-value
  - T: the horizon
*%
%*! numAct(N,T)
N endogenous action occurrences in the plan of horizon T.
Args:
  - N: the number
  - T: the horizon
*%

#defined mGoal/1.
#defined ea/1.
#defined numExo/2.

%# Plan strength (rule 14) -----------------------------------------------------------------
%*! strength(S,T)
S percent of the leaves (valid nodes at horizon T) reach the goal (rounded down).
*%
leafs(L,horizon) :- L = #count{ B : uBr(horizon,B) }.
goals(G,horizon) :- G = #count{ B : wGoal(horizon,B), uBr(horizon,B) }.
strength(G*100/L, horizon) :- goals(G,horizon), leafs(L,horizon), L > 0.

%# m-value of the maintenance goals (rule 15) ---------------------------------------------
%*! mVal(V,T)
V = 100 * (number of pairs of a node and a maintenance goal known there) / (number of
nodes), over all valid nodes up to horizon T (the seed's definition; with k maintenance
goals it ranges over 0..100*k).
*%
nodes(N,horizon)   :- N = #count{ T,B : uBr(T,B), T <= horizon }.
mSum(M,horizon)    :- M = #count{ L,T,B : mGoal(L), knows(L,T,T,B), uBr(T,B), T <= horizon }.
mVal(M*100/N, horizon) :- mSum(M,horizon), nodes(N,horizon), N > 0.

%*! numAct(N,T)
N endogenous action occurrences in the plan of horizon T.
*%
numAct(N,horizon) :- N = #count{ A,T,B : occ(A,T,B), not ea(A) }.

%# Optimisation (lexicographic, as in the seed) -------------------------------------------
#minimize { N@4 : numExo(N,horizon) }.
#maximize { S@3 : strength(S,horizon) }.
#maximize { V@2 : mVal(V,horizon) }.
#minimize { N@1 : numAct(N,horizon) }.

#show strength/2.
#show mVal/2.
#show numExo/2.
#show numAct/2.
