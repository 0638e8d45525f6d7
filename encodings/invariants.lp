%*
Purpose: mutex groups by invariant synthesis, and which pairs of effect propositions no
         world fires together: SPEC §4's concurrency rule.  Two EPs with complementary
         effects may be applied at one node only when no world can make both fire:
         their conditions contain complementary literals, or two different members of
         a mutex group (at most one member holds in every reachable state).  A oneof
         group is a mutex group when every action keeps it, proven by induction over
         the steps in the manner of Helmert's invariant synthesis (Fast Downward's
         translator, 2009): at most one member holds initially (oneof: exactly one),
         and an action that makes a member true makes the member that held false.
         A mutex group whose actions also make a member true whenever they make the
         member that held false keeps exactly one member true (oneGroup/1): what
         the oneof rule (T2) tells about the initial state then holds at every step.
Input predicates:  hasEP/2, hasCond/2, hasEff/2, hasPre/2, oneof/2   (SPEC §2)
Used predicates:   compl/2 (the including file)
Defined predicates: epCond/2, addsMember/3, keepsOne/2, pairAsked/2, condsApart/2,
                    membersApart/3, breaksGroup/1, mutexGroup/1, complPair/2, exclusive/2,
                    deletesMember/3, condOrMember/3, keepsSome/2, losesAll/1, oneGroup/1
                    (static: read by hapx_base.lp and hpx.lp; not shown)
Call:              included by hapx_base.lp and hpx.lp
*%

#defined hasPre/2.  #defined hasCond/2.  #defined oneof/2.

%*! epCond(E,L)
L holds in every world in which effect proposition E is applied and fires: a condition
of E, or an executability condition of its action (known, hence true, wherever the
action occurs).
Args:
  - E: an effect proposition, ep(A,I)
  - L: a literal, F or neg(F)
*%
epCond(E,L) :- hasCond(E,L).
epCond(E,L) :- hasEP(A,E), hasPre(A,L).

%*! addsMember(G,E,M)
Effect proposition E makes member M of oneof group G true.
Args:
  - G: a oneof group
  - E: an effect proposition
  - M: a member of G, a literal
*%
addsMember(G,E,M) :- oneof(G,M), hasEff(E,M).

%*! keepsOne(G,E)
E, which makes a member M of G true, does not make a second member hold: it fires only
where M held already, or where another member Q held that an EP of the same action,
firing in every world where E fires (its conditions among E's), makes false.
Args:
  - G: a oneof group
  - E: an effect proposition with an effect in G
*%
keepsOne(G,E) :- addsMember(G,E,M), epCond(E,M).
keepsOne(G,E) :- addsMember(G,E,M), epCond(E,Q), oneof(G,Q), Q != M, compl(Q,QC),
                 hasEP(A,E), hasEP(A,E2), hasEff(E2,QC), epCond(E,C) : epCond(E2,C).

%*! condsApart(E1,E2)
The conditions of E1 and E2 (with their actions' executability conditions) contain
complementary literals: no world fires both.
Args:
  - E1: an effect proposition
  - E2: an effect proposition
*%
% Only for the pairs the induction asks about: two EPs of one action that add different
% members of a group.
pairAsked(E1,E2) :- addsMember(G,E1,M1), addsMember(G,E2,M2), M1 != M2, hasEP(A,E1),
                    hasEP(A,E2).
condsApart(E1,E2) :- pairAsked(E1,E2), epCond(E1,C), epCond(E2,CC), compl(C,CC).

%*! membersApart(G,E1,E2)
The conditions of E1 and E2 contain two different members of group G.
Args:
  - G: a oneof group
  - E1: an effect proposition
  - E2: an effect proposition
*%
membersApart(G,E1,E2) :- pairAsked(E1,E2), epCond(E1,Q1), epCond(E2,Q2), oneof(G,Q1),
                         oneof(G,Q2), Q1 != Q2.

%*! breaksGroup(G)
The induction fails for oneof group G: an action may make a second member true (an
EP that does not keep one member, or two EPs of one action that may add two members
in one world; "may" assumes at most one member held before: the induction
hypothesis).
Args:
  - G: a oneof group
*%
breaksGroup(G) :- addsMember(G,E,_), not keepsOne(G,E).
breaksGroup(G) :- addsMember(G,E1,M1), addsMember(G,E2,M2), M1 != M2, hasEP(A,E1),
                  hasEP(A,E2), not condsApart(E1,E2), not membersApart(G,E1,E2).

%*! mutexGroup(G)
At most one member of oneof group G holds in every reachable state.  (Two actions at
one node cannot add two members either: each addition makes the one member that held
false, and two actions with one effect literal never share a node.)
Args:
  - G: a oneof group
*%
mutexGroup(G) :- oneof(G,_), not breaksGroup(G).

%*! exclusive(E1,E2)
E1 and E2 have complementary effects, and no world fires both: their conditions
(hasCond/2, SPEC §4: the EPs' own, not their actions' executability conditions)
contain complementary literals, or two different members of a mutex group.
Args:
  - E1: an effect proposition
  - E2: an effect proposition with the complementary effect
*%
% Executability conditions are left out: two actions that both occur are executable
% together, and a pair apart only by them would make the concurrency rule's pairwise
% form (hapx_base.lp's clash/2) ground for every STRIPS move with a precondition.
complPair(E1,E2) :- hasEff(E1,L), hasEff(E2,LC), compl(L,LC), hasCond(E1,_), hasCond(E2,_).
exclusive(E1,E2) :- complPair(E1,E2), hasCond(E1,C), hasCond(E2,CC), compl(C,CC).
exclusive(E1,E2) :- complPair(E1,E2), hasCond(E1,Q1), hasCond(E2,Q2), oneof(G,Q1),
                    oneof(G,Q2), Q1 != Q2, mutexGroup(G).

%*! deletesMember(G,E,Q)
Effect proposition E makes member Q of oneof group G false.
Args:
  - G: a oneof group
  - E: an effect proposition
  - Q: a member of G, a literal
*%
deletesMember(G,E,Q) :- oneof(G,Q), compl(Q,QC), hasEff(E,QC).
%*! condOrMember(E,Q,C)
C holds in every world where E, which makes member Q false, changes something: a
condition of E (epCond/2), or Q itself.
Args:
  - E: an effect proposition (deletesMember/3)
  - Q: the member it makes false
  - C: a literal
*%
condOrMember(E,Q,C) :- deletesMember(_,E,Q), epCond(E,C).
condOrMember(E,Q,Q) :- deletesMember(_,E,Q).
%*! keepsSome(G,E)
E makes member Q of G false, and where Q held and E fires, an EP of the same action
(its conditions among E's and Q) makes another member true.
Args:
  - G: a oneof group
  - E: an effect proposition (deletesMember/3)
*%
keepsSome(G,E) :- deletesMember(G,E,Q), hasEP(A,E), hasEP(A,E2), addsMember(G,E2,M), M != Q,
                  condOrMember(E,Q,C) : epCond(E2,C).
%*! losesAll(G)
Some action may leave no member of G true.
Args:
  - G: a oneof group
*%
losesAll(G) :- deletesMember(G,E,_), not keepsSome(G,E).
%*! oneGroup(G)
Exactly one member of oneof group G holds in every reachable state.
Args:
  - G: a oneof group
*%
oneGroup(G) :- mutexGroup(G), not losesAll(G).
