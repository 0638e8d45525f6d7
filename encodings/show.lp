%*
Purpose: the display of the h-approximation: its output contract (docs/PREDICATES.md),
         exactly what the other programs read of an answer set: the plan (occ/3,
         nextBr/3 with the fluent of each split, split/3, the sensing results sRes/3,
         the valid nodes uBr/2, the goal nodes wGoal/2) and the knowledge, knows/4.
Input predicates:  (none)
Used predicates:   knows/4, time/1 (hapx_base.lp or hpx.lp)
Output predicates: (none of its own: it shows the outputs of the file that includes it)
Call:              included by hapx_base.lp and hpx.lp
*%

%*! show_past
1 (default): show knows/4 about every step; 0: only what is known about the present,
knows(L,T1,T1,B): a path planner reads no more (hapx.planning.paths), and reading the model is
then much cheaper; -1: none (update.lp shows the step it reads).
*%
#const show_past = 1.

#show.
#show occ/3.
#show nextBr/3.
#show split/3.
#show sRes/3.
#show uBr/2.
#show wGoal/2.
#show knows(L,T,T1,B) : knows(L,T,T1,B), time(T1), show_past = 1.
#show knows(L,T1,T1,B) : knows(L,T1,T1,B), time(T1), show_past = 0.
