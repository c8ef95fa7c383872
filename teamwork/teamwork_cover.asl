// teamwork_cover.asl: the AgentSpeak fallback of teamwork.cover (minimal, all, cheapest),
// part of teamwork.asl (included by it); used when teamd has not registered the C++ helpers.

tw_offer(Offers, A, Pr, 0) :- .member([A, Pr], Offers).
tw_offer(Offers, A, Pr, C) :- .member([A, Pr, C], Offers).
+!tw_cover_asl(M0, Offers, Pol, Team) <-
    .union(M0, [], M);
    ?tw_names(M, Mn);
    .findall(A, tw_offer(Offers, A, _, _), As0);
    .union(As0, [], As);
    .findall([A, P],
             .member(A, As) &
             .findall(R, tw_offer(Offers, A, Pr, _) & .member(R, Pr) & .member(R, Mn), P0) &
             .union(P0, [], P) & P \== [],
             Norm);
    if (M == []) { Team = [] }
    elif (Pol == all) { if (tw_covers(M, Norm)) { Team = Norm } else { Team = none } }
    elif (Pol == cheapest) {
        .length(Norm, N);
        .findall(c(Cost, K, C),
                 .range(K, 1, N) & tw_combination(K, Norm, C) & tw_covers(M, C) & tw_cost(Offers, C, Cost),
                 Cs);
        if (Cs == []) { Team = none } else { .min(Cs, c(_, _, Team)) }
    }
    else { .length(Norm, N); !tw_min_cover(M, Norm, 1, N, Team) }.
// The cost of a cover: each member's least bid.
tw_cost(Offers, C, Cost) :-
    .findall(X, .member([A, _], C) & .findall(Y, tw_offer(Offers, A, _, Y), Ys) & .min(Ys, X), Xs) &
    tw_sum(Xs, Cost).
tw_sum([], 0).
tw_sum([X | Xs], S) :- tw_sum(Xs, S0) & S = S0 + X.
+!tw_min_cover(_M, _Norm, K, N, Team) : K > N <- Team = none.
+!tw_min_cover(M, Norm, K, _N, Team) : tw_combination(K, Norm, C) & tw_covers(M, C) <- Team = C.
+!tw_min_cover(M, Norm, K, N, Team) <- !tw_min_cover(M, Norm, K + 1, N, Team).
tw_combination(0, _, []).
tw_combination(K, [H | T], [H | C]) :- K > 0 & K1 = K - 1 & tw_combination(K1, T, C).
tw_combination(K, [_ | T], C) :- K > 0 & tw_combination(K, T, C).
// Every need has its count of distinct members (tw_short in teamwork.asl).
tw_covers(M, Team) :- tw_short(M, Team, []).
