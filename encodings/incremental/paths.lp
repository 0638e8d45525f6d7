% The multi-shot form of hapx_base.lp, path.lp, state.lp, request.lp, pathexo.lp, as
% hapx.solver.incremental derives it (``make docs`` writes this file; do not edit).
% Run it with: clingo THIS_FILE FACTS -c imax=N
#include <incmode>.
#program base.
#defined inputError/0.
#const max_branch = 7.
#const strong_goals = 1.
#const past_window = -1.
#const max_actions = 0.
#const start = 0.
#const initial = 0.
#const fixed_past = 1.
#defined ea/1.
#defined hasPre/2.
#defined hasKP/2.
#defined hasCond/2.
#defined init/1.
#defined oneof/2.
#defined orClause/2.
#defined goal/1.
#defined sGoal/1.
#defined exec/3.
#defined sensed/2.
#defined brInvalid/2.
#defined assumeResults/0.
#const weak_path = 0.
#const show_past = 1.
#show.
#show occ/3.
#show nextBr/3.
#show split/3.
#show sRes/3.
#show uBr/2.
#show wGoal/2.
#defined hasPre/2.
#defined hasCond/2.
#defined oneof/2.
epCond(E,L) :- hasCond(E,L).
epCond(E,L) :- hasEP(A,E); hasPre(A,L).
addsMember(G,E,M) :- oneof(G,M); hasEff(E,M).
keepsOne(G,E) :- addsMember(G,E,M); epCond(E,M).
keepsOne(G,E) :- addsMember(G,E,M); epCond(E,Q); oneof(G,Q); Q != M; compl(Q,QC); hasEP(A,E); hasEP(A,E2); hasEff(E2,QC); epCond(E,C): epCond(E2,C).
pairAsked(E1,E2) :- addsMember(G,E1,M1); addsMember(G,E2,M2); M1 != M2; hasEP(A,E1); hasEP(A,E2).
condsApart(E1,E2) :- pairAsked(E1,E2); epCond(E1,C); epCond(E2,CC); compl(C,CC).
membersApart(G,E1,E2) :- pairAsked(E1,E2); epCond(E1,Q1); epCond(E2,Q2); oneof(G,Q1); oneof(G,Q2); Q1 != Q2.
breaksGroup(G) :- addsMember(G,E,_); not keepsOne(G,E).
breaksGroup(G) :- addsMember(G,E1,M1); addsMember(G,E2,M2); M1 != M2; hasEP(A,E1); hasEP(A,E2); not condsApart(E1,E2); not membersApart(G,E1,E2).
mutexGroup(G) :- oneof(G,_); not breaksGroup(G).
complPair(E1,E2) :- hasEff(E1,L); hasEff(E2,LC); compl(L,LC); hasCond(E1,_); hasCond(E2,_).
exclusive(E1,E2) :- complPair(E1,E2); hasCond(E1,C); hasCond(E2,CC); compl(C,CC).
exclusive(E1,E2) :- complPair(E1,E2); hasCond(E1,Q1); hasCond(E2,Q2); oneof(G,Q1); oneof(G,Q2); Q1 != Q2; mutexGroup(G).
deletesMember(G,E,Q) :- oneof(G,Q); compl(Q,QC); hasEff(E,QC).
condOrMember(E,Q,C) :- deletesMember(_,E,Q); epCond(E,C).
condOrMember(E,Q,Q) :- deletesMember(_,E,Q).
keepsSome(G,E) :- deletesMember(G,E,Q); hasEP(A,E); hasEP(A,E2); addsMember(G,E2,M); M != Q; condOrMember(E,Q,C): epCond(E2,C).
losesAll(G) :- deletesMember(G,E,_); not keepsSome(G,E).
oneGroup(G) :- mutexGroup(G); not losesAll(G).
br((0..max_branch)).
compl(F,neg(F)) :- fl(F).
compl(neg(F),F) :- fl(F).
uBr(start,0).
actionEffect(A,L) :- hasEP(A,E); hasEff(E,L).
multiEffect(L) :- actionEffect(A1,L); actionEffect(A2,L); A1 < A2.
apartEffect(F) :- hasEff(E1,F); hasEff(E2,neg(F)); exclusive(E1,E2).
clash(E1,E2) :- apartEffect(F); hasEff(E1,F); hasEff(E2,neg(F)); not exclusive(E1,E2).
idsUsed(start,0,0).
knows(L,0,0,0) :- init(L); start = 0.
initialStep(initial) :- initial >= 0.
fluentOf(F,F) :- fl(F).
fluentOf(neg(F),F) :- fl(F).
effectFluent(F) :- hasEff(_,L); fluentOf(L,F).
fixedLit(L) :- fluentOf(L,F); not effectFluent(F); fixed_past = 0.
changedGroup(G) :- addsMember(G,_,_).
changedGroup(G) :- deletesMember(G,_,_).
movingMember(G,L) :- oneGroup(G); changedGroup(G); oneof(G,L).
condEP(E) :- hasCond(E,_).
effectLit(L) :- hasEff(_,L).
effectCompl(L,LC) :- compl(L,LC); effectLit(LC).
multiEP(A,L) :- hasEP(A,E1); hasEP(A,E2); hasEff(E1,L); hasEff(E2,L); E1 < E2.
soleEP(E) :- hasEP(A,E); hasEff(E,L); not multiEP(A,L).
soleEff(E,L) :- hasEff(E,L); soleEP(E).
multiEff(A,E,L) :- hasEP(A,E); hasEff(E,L); multiEP(A,L).
goalLit(L) :- goal(L).
goalLit(L) :- sGoal(L).
#defined sensed/2.
assumeResults.
#show.
#show assumed/3.
#defined state/2.
#defined stateApp/2.
#defined stateInit/1.
#defined stateTouched/1.
#false :- state(_,T); T > start.
#false :- stateApp(_,T); T >= start.
#defined requestable/1.
#defined refused/1.
#defined exoHappened/3.
#show.
#show requested/3.
#const exo_mod = 10.
#const max_exo = -1.
#external exoUsed(U) : U = (0..exo_mod); max_exo < 0. [false]
#external exoUsed(U) : U = (0..max_exo); max_exo >= 0. [false]
#external exoPhase(P) : P = (0..(exo_mod-1)). [false]
usedExo(U) :- exoUsed(U).
usedExo(0) :- not exoUsed(_).
exoShift(P) :- exoPhase(P).
exoShift(0) :- not exoPhase(_).
#show.
#show pathExo/2.
#show pathMaxExo/2.
#heuristic occ(A,T,B) : T = start; possible(A,T,B). [1@0,false]
#show knows(L,T,T1,B) : T1 = start; knows(L,T,T1,B); show_past = 1.
#show knows(L,T1,T1,B) : T1 = start; knows(L,T1,T1,B); show_past = 0.
#false :- start = start; max_branch < 0.
#false :- start = start; start < 0.
recall(T,T1) :- T1 = start; T = (0..T1); past_window < 0.
recall(T,T1) :- T1 = start; T = ((T1-past_window)..T1); T >= 0; past_window >= 0.
#false :- start = start; past_window = 0.
uBr(T,B) :- T = start; uBr((T-1),B); not brInvalid((T-1),B); T > start.
uBr(T,B1) :- T = start; nextBr((T-1),B,B1); not brInvalid((T-1),B1); T > start.
executed(T,B) :- T = start; exec(_,T,B).
possible(A,T,B) :- T = start; a(A); not ea(A); uBr(T,B); knows(L,T,T,B): hasPre(A,L).
{ occ(A,T,B): possible(A,T,B) } :- T = start; uBr(T,B); notGoal(T,B); not executed(T,B).
apply(E,T,B) :- T = start; occ(A,T,B); hasEP(A,E).
app(E,T,T1,B) :- T1 = start; apply(E,T,B); T1 = (T+1); uBr(T1,B).
app(E,T,T1,B) :- T1 = start; app(E,T,(T1-1),B); uBr(T1,B); recall(T,T1); T1 > 0.
app(E,T,T1,B1) :- T1 = start; app(E,T,(T1-1),B); nextBr((T1-1),B,B1); uBr(T1,B1); recall(T,T1); T1 > 0.
app(E,T,T1,B1) :- T1 = start; apply(E,T,B); T1 = (T+1); nextBr(T,B,B1); uBr(T1,B1).
#false :- T = start; occ(A,T,B); hasPre(A,L); not knows(L,T,T,B).
effectAt(L,T,B) :- T = start; apply(E,T,B); hasEff(E,L).
#false :- T = start; effectAt(L,T,B); multiEffect(L); 1 < #count { A: occ(A,T,B), actionEffect(A,L) }.
#false :- T = start; effectAt(F,T,B); effectAt(neg(F),T,B); fl(F); not apartEffect(F).
#false :- T = start; apply(E1,T,B); apply(E2,T,B); clash(E1,E2).
#false :- T = start; uBr(T,B); max_actions > 0; max_actions < #count { A: occ(A,T,B), not ea(A) }.
sensing(T,B,F) :- T = start; occ(A,T,B); hasKP(A,F); not kw(F,T,T,B).
#false :- T = start; uBr(T,B); 1 < #count { F: sensing(T,B,F) }.
split(T,B,F) :- T = start; sensing(T,B,F); not assumeResults.
splitAt(T,B) :- T = start; split(T,B,_).
idsUsed(T,(B+1),(N+1)) :- T = start; idsUsed(T,B,N); splitAt(T,B); br((B+1)); N < max_branch.
idsUsed(T,(B+1),N) :- T = start; idsUsed(T,B,N); not splitAt(T,B); br((B+1)).
idsUsed(T,0,(N+1)) :- T = start; idsUsed((T-1),max_branch,N); splitAt((T-1),max_branch); N < max_branch; T > start.
idsUsed(T,0,N) :- T = start; idsUsed((T-1),max_branch,N); not splitAt((T-1),max_branch); T > start.
#false :- T = start; splitAt(T,B); idsUsed(T,B,max_branch).
nextBr(T,B,(N+1)) :- T = start; splitAt(T,B); idsUsed(T,B,N); N < max_branch; N >= B.
sRes(F,T,B) :- T = start; split(T,B,F); not sensed(neg(F),T).
sRes(neg(F),T,B1) :- T = start; split(T,B,F); nextBr(T,B,B1); not sensed(F,T).
touched(F,T1,B) :- T1 = start; app(E,_,T1,B); hasEff(E,L); fluentOf(L,F).
touched(F,T1,B) :- T1 = start; touched(F,(T1-1),B); uBr(T1,B); T1 > start.
touched(F,T1,B1) :- T1 = start; touched(F,(T1-1),B); nextBr((T1-1),B,B1); uBr(T1,B1); T1 > start.
knowsInit(L,T1,B) :- T1 = start; knows(L,T0,T1,B); initialStep(T0).
knowsInit(L,T1,B) :- T1 = start; knowsInit(L,(T1-1),B); uBr(T1,B); T1 > start.
knowsInit(L,T1,B1) :- T1 = start; knowsInit(L,(T1-1),B); nextBr((T1-1),B,B1); uBr(T1,B1); T1 > start.
knows(L,T0,T1,B) :- T1 = start; knowsInit(L,T1,B); initialStep(T0); recall(T0,T1); uBr(T1,B).
knowsInit(L,T1,B) :- T1 = start; knows(L,T1,T1,B); fluentOf(L,F); not touched(F,T1,B).
knows(L,T1,T1,B) :- T1 = start; knowsInit(L,T1,B); fluentOf(L,F); not touched(F,T1,B); uBr(T1,B).
knowsInit(LC,T1,B) :- T1 = start; oneof(G,L); knowsInit(L,T1,B); oneof(G,L2); L2 != L; compl(L2,LC).
knowsInit(L,T1,B) :- T1 = start; oneof(G,L); uBr(T1,B); knowsInit(LC,T1,B): oneof(G,L2), L2 != L, compl(L2,LC).
knowsInit(L,T1,B) :- T1 = start; orClause(G,L); uBr(T1,B); knowsInit(LC,T1,B): orClause(G,L2), L2 != L, compl(L2,LC).
#false :- T1 = start; knowsInit(F,T1,B); knowsInit(neg(F),T1,B); uBr(T1,B).
knows(LC,T,T1,B) :- T1 = start; movingMember(G,L); knows(L,T,T1,B); movingMember(G,L2); L2 != L; compl(L2,LC).
knows(L,T,T1,B) :- T1 = start; movingMember(G,L); recall(T,T1); uBr(T1,B); knows(LC,T,T1,B): oneof(G,L2), L2 != L, compl(L2,LC).
knows(L,T,T1,B) :- T1 = start; knows(L,T,(T1-1),B); uBr(T1,B); recall(T,T1); not fixedLit(L); T1 > 0.
knows(L,T,T1,B1) :- T1 = start; knows(L,T,(T1-1),B); nextBr((T1-1),B,B1); uBr(T1,B1); recall(T,T1); not fixedLit(L); T1 > 0.
knows(L,T,T1,B) :- T1 = start; sRes(L,T,B); T1 = (T+1); uBr(T1,B).
appCond(E,T,T1,B) :- T1 = start; app(E,T,T1,B); hasCond(E,_).
kNotFire(E,T,T1,B) :- T1 = start; appCond(E,T,T1,B); hasCond(E,C); compl(C,CC); knows(CC,T,T1,B).
appEff(L,T,T1,B) :- T1 = start; app(E,T,T1,B); hasEff(E,L).
pastStep(T,(T+1),T1) :- T1 = start; recall(T,T1); T < T1.
appMulti(A,L,T,T1,B) :- T1 = start; appCond(E,T,T1,B); multiEff(A,E,L).
knows(L,(T+1),T1,B) :- T1 = start; knows(L,T,T1,B); T < T1; compl(L,LC); not effectLit(LC).
knows(L,(T+1),T1,B) :- T1 = start; knows(L,T,T1,B); T < T1; effectCompl(L,LC); not appEff(LC,T,T1,B).
knows(L,(T+1),T1,B) :- T1 = start; knows(L,T,T1,B); T < T1; compl(L,LC); soleEff(E,LC); appCond(E,T,T1,B); kNotFire(E,T,T1,B).
knows(L,(T+1),T1,B) :- T1 = start; knows(L,T,T1,B); T < T1; compl(L,LC); appMulti(A,LC,T,T1,B); kNotFire(E,T,T1,B): multiEff(A,E,LC).
knows(L,T,T1,B) :- T1 = start; knows(L,T2,T1,B); pastStep(T,T2,T1); not effectLit(L); not fixedLit(L).
knows(L,T,T1,B) :- T1 = start; knows(L,T2,T1,B); pastStep(T,T2,T1); effectLit(L); not appEff(L,T,T1,B).
knows(L,T,T1,B) :- T1 = start; knows(L,T2,T1,B); pastStep(T,T2,T1); soleEff(E,L); appCond(E,T,T1,B); kNotFire(E,T,T1,B).
knows(L,T,T1,B) :- T1 = start; knows(L,T2,T1,B); pastStep(T,T2,T1); appMulti(A,L,T,T1,B); kNotFire(E,T,T1,B): multiEff(A,E,L).
knows(L,(T+1),T1,B) :- T1 = start; app(E,T,T1,B); hasEff(E,L); not condEP(E).
knows(L,(T+1),T1,B) :- T1 = start; appCond(E,T,T1,B); hasEff(E,L); knows(C,T,T1,B): hasCond(E,C).
knows(C,T,T1,B) :- T1 = start; appCond(E,T,T1,B); soleEff(E,L); compl(L,LC); hasCond(E,C); knows(LC,T,T1,B); knows(L,(T+1),T1,B).
knows(C,T,T1,B) :- T1 = start; appCond(E,T,T1,B); multiEff(A,E,L); compl(L,LC); hasCond(E,C); knows(LC,T,T1,B); knows(L,(T+1),T1,B); kNotFire(E2,T,T1,B): multiEff(A,E2,L), E2 != E.
knows(CC,T,T1,B) :- T1 = start; appCond(E,T,T1,B); hasEff(E,L); compl(L,LC); knows(LC,(T+1),T1,B); hasCond(E,C); compl(C,CC); knows(C2,T,T1,B): hasCond(E,C2), C2 != C.
knows(C,T,T1,B) :- T1 = start; appCond(E,T,T1,B); hasCond(E,C0); fluentOf(C0,F); fluentOf(C,F); fixedLit(C); knows(C,T1,T1,B).
kw(F,T,T1,B) :- T1 = start; knows(F,T,T1,B); fl(F).
kw(F,T,T1,B) :- T1 = start; knows(neg(F),T,T1,B).
#false :- T1 = start; knows(F,T,T1,B); knows(neg(F),T,T1,B); uBr(T1,B).
wGoal(T,B) :- T = start; uBr(T,B); knows(L,T,T,B): goalLit(L).
notGoal(T,B) :- T = start; uBr(T,B); not wGoal(T,B).
sGoalAt(T,B) :- T = start; uBr(T,B); knows(L,T,T,B): sGoal(L).
goalSomewhere(T) :- T = start; wGoal(T,_).
{ assumed(F,T,B) } :- T = start; sensing(T,B,F).
assumed(neg(F),T,B) :- T = start; sensing(T,B,F); not assumed(F,T,B).
#false :- T = start; assumed(L,T,B); compl(L,LC); sensed(LC,T).
sRes(L,T,B) :- T = start; assumed(L,T,B).
knows(L,T,T1,0) :- T1 = start; state(L,T); T1 = start.
app(E,T,T1,0) :- T1 = start; stateApp(E,T); T1 = start.
knowsInit(L,T1,0) :- T1 = start; stateInit(L); T1 = start.
touched(F,T1,0) :- T1 = start; stateTouched(F); T1 = start.
possibleRequest(A,T,B) :- T = start; requestable(A); not refused(A); ea(A); uBr(T,B); knows(L,T,T,B): hasPre(A,L).
{ occ(A,T,B): possibleRequest(A,T,B) } :- T = start; uBr(T,B); notGoal(T,B); not executed(T,B).
#external exec(A,T,B) : T = start; possibleRequest(A,T,B). [false]
requested(A,T,B) :- T = start; occ(A,T,B); possibleRequest(A,T,B); not exoHappened(A,T,B).
#program step(t).
#heuristic occ(A,T,B) : T = t; t > start; possible(A,T,B). [1@0,false]
#show knows(L,T,T1,B) : T1 = t; t > start; knows(L,T,T1,B); show_past = 1.
#show knows(L,T1,T1,B) : T1 = t; t > start; knows(L,T1,T1,B); show_past = 0.
#false :- start = t; t > start; max_branch < 0.
#false :- start = t; t > start; start < 0.
recall(T,T1) :- T1 = t; t > start; T = (0..T1); past_window < 0.
recall(T,T1) :- T1 = t; t > start; T = ((T1-past_window)..T1); T >= 0; past_window >= 0.
#false :- start = t; t > start; past_window = 0.
uBr(T,B) :- T = t; t > start; uBr((T-1),B); not brInvalid((T-1),B); T > start.
uBr(T,B1) :- T = t; t > start; nextBr((T-1),B,B1); not brInvalid((T-1),B1); T > start.
executed(T,B) :- T = t; t > start; exec(_,T,B).
possible(A,T,B) :- T = t; t > start; a(A); not ea(A); uBr(T,B); knows(L,T,T,B): hasPre(A,L).
{ occ(A,T,B): possible(A,T,B) } :- T = t; t > start; uBr(T,B); notGoal(T,B); not executed(T,B).
apply(E,T,B) :- T = t; t > start; occ(A,T,B); hasEP(A,E).
app(E,T,T1,B) :- T1 = t; t > start; apply(E,T,B); T1 = (T+1); uBr(T1,B).
app(E,T,T1,B) :- T1 = t; t > start; app(E,T,(T1-1),B); uBr(T1,B); recall(T,T1); T1 > 0.
app(E,T,T1,B1) :- T1 = t; t > start; app(E,T,(T1-1),B); nextBr((T1-1),B,B1); uBr(T1,B1); recall(T,T1); T1 > 0.
app(E,T,T1,B1) :- T1 = t; t > start; apply(E,T,B); T1 = (T+1); nextBr(T,B,B1); uBr(T1,B1).
#false :- T = t; t > start; occ(A,T,B); hasPre(A,L); not knows(L,T,T,B).
effectAt(L,T,B) :- T = t; t > start; apply(E,T,B); hasEff(E,L).
#false :- T = t; t > start; effectAt(L,T,B); multiEffect(L); 1 < #count { A: occ(A,T,B), actionEffect(A,L) }.
#false :- T = t; t > start; effectAt(F,T,B); effectAt(neg(F),T,B); fl(F); not apartEffect(F).
#false :- T = t; t > start; apply(E1,T,B); apply(E2,T,B); clash(E1,E2).
#false :- T = t; t > start; uBr(T,B); max_actions > 0; max_actions < #count { A: occ(A,T,B), not ea(A) }.
sensing(T,B,F) :- T = t; t > start; occ(A,T,B); hasKP(A,F); not kw(F,T,T,B).
#false :- T = t; t > start; uBr(T,B); 1 < #count { F: sensing(T,B,F) }.
split(T,B,F) :- T = t; t > start; sensing(T,B,F); not assumeResults.
splitAt(T,B) :- T = t; t > start; split(T,B,_).
idsUsed(T,(B+1),(N+1)) :- T = t; t > start; idsUsed(T,B,N); splitAt(T,B); br((B+1)); N < max_branch.
idsUsed(T,(B+1),N) :- T = t; t > start; idsUsed(T,B,N); not splitAt(T,B); br((B+1)).
idsUsed(T,0,(N+1)) :- T = t; t > start; idsUsed((T-1),max_branch,N); splitAt((T-1),max_branch); N < max_branch; T > start.
idsUsed(T,0,N) :- T = t; t > start; idsUsed((T-1),max_branch,N); not splitAt((T-1),max_branch); T > start.
#false :- T = t; t > start; splitAt(T,B); idsUsed(T,B,max_branch).
nextBr(T,B,(N+1)) :- T = t; t > start; splitAt(T,B); idsUsed(T,B,N); N < max_branch; N >= B.
sRes(F,T,B) :- T = t; t > start; split(T,B,F); not sensed(neg(F),T).
sRes(neg(F),T,B1) :- T = t; t > start; split(T,B,F); nextBr(T,B,B1); not sensed(F,T).
touched(F,T1,B) :- T1 = t; t > start; app(E,_,T1,B); hasEff(E,L); fluentOf(L,F).
touched(F,T1,B) :- T1 = t; t > start; touched(F,(T1-1),B); uBr(T1,B); T1 > start.
touched(F,T1,B1) :- T1 = t; t > start; touched(F,(T1-1),B); nextBr((T1-1),B,B1); uBr(T1,B1); T1 > start.
knowsInit(L,T1,B) :- T1 = t; t > start; knows(L,T0,T1,B); initialStep(T0).
knowsInit(L,T1,B) :- T1 = t; t > start; knowsInit(L,(T1-1),B); uBr(T1,B); T1 > start.
knowsInit(L,T1,B1) :- T1 = t; t > start; knowsInit(L,(T1-1),B); nextBr((T1-1),B,B1); uBr(T1,B1); T1 > start.
knows(L,T0,T1,B) :- T1 = t; t > start; knowsInit(L,T1,B); initialStep(T0); recall(T0,T1); uBr(T1,B).
knowsInit(L,T1,B) :- T1 = t; t > start; knows(L,T1,T1,B); fluentOf(L,F); not touched(F,T1,B).
knows(L,T1,T1,B) :- T1 = t; t > start; knowsInit(L,T1,B); fluentOf(L,F); not touched(F,T1,B); uBr(T1,B).
knowsInit(LC,T1,B) :- T1 = t; t > start; oneof(G,L); knowsInit(L,T1,B); oneof(G,L2); L2 != L; compl(L2,LC).
knowsInit(L,T1,B) :- T1 = t; t > start; oneof(G,L); uBr(T1,B); knowsInit(LC,T1,B): oneof(G,L2), L2 != L, compl(L2,LC).
knowsInit(L,T1,B) :- T1 = t; t > start; orClause(G,L); uBr(T1,B); knowsInit(LC,T1,B): orClause(G,L2), L2 != L, compl(L2,LC).
#false :- T1 = t; t > start; knowsInit(F,T1,B); knowsInit(neg(F),T1,B); uBr(T1,B).
knows(LC,T,T1,B) :- T1 = t; t > start; movingMember(G,L); knows(L,T,T1,B); movingMember(G,L2); L2 != L; compl(L2,LC).
knows(L,T,T1,B) :- T1 = t; t > start; movingMember(G,L); recall(T,T1); uBr(T1,B); knows(LC,T,T1,B): oneof(G,L2), L2 != L, compl(L2,LC).
knows(L,T,T1,B) :- T1 = t; t > start; knows(L,T,(T1-1),B); uBr(T1,B); recall(T,T1); not fixedLit(L); T1 > 0.
knows(L,T,T1,B1) :- T1 = t; t > start; knows(L,T,(T1-1),B); nextBr((T1-1),B,B1); uBr(T1,B1); recall(T,T1); not fixedLit(L); T1 > 0.
knows(L,T,T1,B) :- T1 = t; t > start; sRes(L,T,B); T1 = (T+1); uBr(T1,B).
appCond(E,T,T1,B) :- T1 = t; t > start; app(E,T,T1,B); hasCond(E,_).
kNotFire(E,T,T1,B) :- T1 = t; t > start; appCond(E,T,T1,B); hasCond(E,C); compl(C,CC); knows(CC,T,T1,B).
appEff(L,T,T1,B) :- T1 = t; t > start; app(E,T,T1,B); hasEff(E,L).
pastStep(T,(T+1),T1) :- T1 = t; t > start; recall(T,T1); T < T1.
appMulti(A,L,T,T1,B) :- T1 = t; t > start; appCond(E,T,T1,B); multiEff(A,E,L).
knows(L,(T+1),T1,B) :- T1 = t; t > start; knows(L,T,T1,B); T < T1; compl(L,LC); not effectLit(LC).
knows(L,(T+1),T1,B) :- T1 = t; t > start; knows(L,T,T1,B); T < T1; effectCompl(L,LC); not appEff(LC,T,T1,B).
knows(L,(T+1),T1,B) :- T1 = t; t > start; knows(L,T,T1,B); T < T1; compl(L,LC); soleEff(E,LC); appCond(E,T,T1,B); kNotFire(E,T,T1,B).
knows(L,(T+1),T1,B) :- T1 = t; t > start; knows(L,T,T1,B); T < T1; compl(L,LC); appMulti(A,LC,T,T1,B); kNotFire(E,T,T1,B): multiEff(A,E,LC).
knows(L,T,T1,B) :- T1 = t; t > start; knows(L,T2,T1,B); pastStep(T,T2,T1); not effectLit(L); not fixedLit(L).
knows(L,T,T1,B) :- T1 = t; t > start; knows(L,T2,T1,B); pastStep(T,T2,T1); effectLit(L); not appEff(L,T,T1,B).
knows(L,T,T1,B) :- T1 = t; t > start; knows(L,T2,T1,B); pastStep(T,T2,T1); soleEff(E,L); appCond(E,T,T1,B); kNotFire(E,T,T1,B).
knows(L,T,T1,B) :- T1 = t; t > start; knows(L,T2,T1,B); pastStep(T,T2,T1); appMulti(A,L,T,T1,B); kNotFire(E,T,T1,B): multiEff(A,E,L).
knows(L,(T+1),T1,B) :- T1 = t; t > start; app(E,T,T1,B); hasEff(E,L); not condEP(E).
knows(L,(T+1),T1,B) :- T1 = t; t > start; appCond(E,T,T1,B); hasEff(E,L); knows(C,T,T1,B): hasCond(E,C).
knows(C,T,T1,B) :- T1 = t; t > start; appCond(E,T,T1,B); soleEff(E,L); compl(L,LC); hasCond(E,C); knows(LC,T,T1,B); knows(L,(T+1),T1,B).
knows(C,T,T1,B) :- T1 = t; t > start; appCond(E,T,T1,B); multiEff(A,E,L); compl(L,LC); hasCond(E,C); knows(LC,T,T1,B); knows(L,(T+1),T1,B); kNotFire(E2,T,T1,B): multiEff(A,E2,L), E2 != E.
knows(CC,T,T1,B) :- T1 = t; t > start; appCond(E,T,T1,B); hasEff(E,L); compl(L,LC); knows(LC,(T+1),T1,B); hasCond(E,C); compl(C,CC); knows(C2,T,T1,B): hasCond(E,C2), C2 != C.
knows(C,T,T1,B) :- T1 = t; t > start; appCond(E,T,T1,B); hasCond(E,C0); fluentOf(C0,F); fluentOf(C,F); fixedLit(C); knows(C,T1,T1,B).
kw(F,T,T1,B) :- T1 = t; t > start; knows(F,T,T1,B); fl(F).
kw(F,T,T1,B) :- T1 = t; t > start; knows(neg(F),T,T1,B).
#false :- T1 = t; t > start; knows(F,T,T1,B); knows(neg(F),T,T1,B); uBr(T1,B).
wGoal(T,B) :- T = t; t > start; uBr(T,B); knows(L,T,T,B): goalLit(L).
notGoal(T,B) :- T = t; t > start; uBr(T,B); not wGoal(T,B).
sGoalAt(T,B) :- T = t; t > start; uBr(T,B); knows(L,T,T,B): sGoal(L).
goalSomewhere(T) :- T = t; t > start; wGoal(T,_).
{ assumed(F,T,B) } :- T = t; t > start; sensing(T,B,F).
assumed(neg(F),T,B) :- T = t; t > start; sensing(T,B,F); not assumed(F,T,B).
#false :- T = t; t > start; assumed(L,T,B); compl(L,LC); sensed(LC,T).
sRes(L,T,B) :- T = t; t > start; assumed(L,T,B).
knows(L,T,T1,0) :- T1 = t; t > start; state(L,T); T1 = start.
app(E,T,T1,0) :- T1 = t; t > start; stateApp(E,T); T1 = start.
knowsInit(L,T1,0) :- T1 = t; t > start; stateInit(L); T1 = start.
touched(F,T1,0) :- T1 = t; t > start; stateTouched(F); T1 = start.
possibleRequest(A,T,B) :- T = t; t > start; requestable(A); not refused(A); ea(A); uBr(T,B); knows(L,T,T,B): hasPre(A,L).
{ occ(A,T,B): possibleRequest(A,T,B) } :- T = t; t > start; uBr(T,B); notGoal(T,B); not executed(T,B).
#external exec(A,T,B) : T = t; t > start; possibleRequest(A,T,B). [false]
requested(A,T,B) :- T = t; t > start; occ(A,T,B); possibleRequest(A,T,B); not exoHappened(A,T,B).
#program check(t).
#external query(t).
onGoalPath(t,B,t) :- wGoal(t,B); weak_path = 1; query(t).
onGoalPath(T,B,t) :- onGoalPath((T+1),B,t); T >= 0; uBr(T,B); weak_path = 1; query(t).
onGoalPath(T,B,t) :- onGoalPath((T+1),C,t); nextBr(T,B,C); T >= 0; weak_path = 1; query(t).
#false :- occ(A,T,B); not ea(A); not onGoalPath(T,B,t); not executed(T,B); T < t; weak_path = 1; query(t).
#false :- occ(_,t,_); query(t).
#false :- not goalSomewhere(t); not inputError; query(t).
#false :- uBr(t,B); not sGoalAt(t,B); strong_goals = 1; not inputError; query(t).
pathExo(N,t) :- N = #count { A,T: occ(A,T,0), ea(A), T >= start }; query(t).
pathMaxExo(((t+P)\exo_mod),t) :- exoShift(P); max_exo < 0; query(t).
pathMaxExo(max_exo,t) :- max_exo >= 0; query(t).
exoLeft((N-U),t) :- pathMaxExo(N,t); usedExo(U); N > U; query(t).
exoLeft(0,t) :- pathMaxExo(N,t); usedExo(U); N <= U; query(t).
#false :- exoLeft(L,t); pathExo(R,t); R > L; query(t).
