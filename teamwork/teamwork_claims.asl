// teamwork_claims.asl: claims on work items, part of teamwork.asl (included by it). The
// initiator grants each item of an action to one member at a time; every request has an
// answer and every answer is acknowledged, so that delayed, overtaken, duplicated or lost
// messages leave no item claimed by a member that does not do it, and none done twice.
//
//   member M                                   initiator L
//   tw_claim_request(T, A, I, N, Bid)  ---->   grants (claimed(T, A, I, M), number N) or not
//                                      <----   tw_grant(T, A, I, N, yes|no)
//   yes, still waiting: tw_taken(N)    ---->   the claim is confirmed
//   yes, no longer waiting: tw_give_up ---->   the claim is released (only claim N of M)
//   no answer in time: asked again (same N, answered the same), at most 3 times, then give up
//   the initiator re-sends an unconfirmed grant (backing off) until it is answered.
// N is the member's own counter: a request, grant or release of an older claim never
// touches a newer one. Members learn claims as news numbered by the initiator
// (tw_claim_news(T, A, I, Seq, Holder|none)) and keep the latest: claimed/4 at a member is
// the initiator's view, however the news were reordered.

// ---- at the member

+!tw_next_claim(N) : tw_claim_counter(C) <- -tw_claim_counter(C); N = C + 1; +tw_claim_counter(N).
+!tw_next_claim(1) <- +tw_claim_counter(1).

+!tw_claim(T, A, I, G) : tw_is_initiator(T) <-
    .my_name(Me);
    ?tw_item_bid(T, A, I, Bid);
    !tw_grant_request(T, A, I, Me, 0, Bid, G0);
    if (G0 == wait) { .wait(tw_grant(T, A, I, 0, _) | tw_ended(T)); !tw_self_answer(T, A, I, G) }
    elif (G0 == yes) { +tw_holding(T, A, I, 0); G = yes }
    else { G = no }.
+!tw_claim(T, A, I, G) : initiator(T, L) <-
    !tw_next_claim(N);
    +tw_claiming(T, A, I, N);
    ?tw_item_bid(T, A, I, Bid);
    ?tw_answer_wait(W);
    !tw_ask_grant(T, L, A, I, N, Bid, W, 3, G).
+!tw_claim(_T, _A, _I, no).

// The initiator's own claim, when it waited for the bids: the award is a belief like a member's.
+!tw_self_answer(T, A, I, G) : tw_grant(T, A, I, 0, yes) & not tw_ended(T) <-
    .abolish(tw_grant(T, A, I, 0, _)); +tw_holding(T, A, I, 0); G = yes.
+!tw_self_answer(T, A, I, no) <- .abolish(tw_grant(T, A, I, 0, _)).

+!tw_ask_grant(T, L, A, I, N, Bid, W, K, G) <-
    !tw_send(T, L, achieve, tw_claim_request(T, A, I, N, Bid));
    .wait(tw_grant(T, A, I, N, _) | tw_ended(T), W, _);
    !tw_claim_answered(T, L, A, I, N, K, G0);
    if (G0 == retry) { !tw_ask_grant(T, L, A, I, N, Bid, W, K - 1, G) } else { G = G0 }.

// Atomic: the answer (or its absence) is decided once; a grant arriving later is answered
// by +tw_grant below.
@tw_claim_yes[atomic]
+!tw_claim_answered(T, L, A, I, N, _K, yes) : tw_grant(T, A, I, N, yes) & not tw_ended(T) <-
    .abolish(tw_grant(T, A, I, N, _)); .abolish(tw_claiming(T, A, I, N));
    +tw_holding(T, A, I, N);
    !tw_send_quietly(L, achieve, tw_taken(T, A, I, N)).
@tw_claim_no[atomic]
+!tw_claim_answered(T, _L, A, I, N, _K, no) : tw_grant(T, A, I, N, no) <-
    .abolish(tw_grant(T, A, I, N, _)); .abolish(tw_claiming(T, A, I, N)).
@tw_claim_give_up[atomic]
+!tw_claim_answered(T, L, A, I, N, K, no) : K <= 1 | tw_ended(T) | tw_grant(T, A, I, N, yes) <-
    .abolish(tw_grant(T, A, I, N, _)); .abolish(tw_claiming(T, A, I, N));
    !tw_send_quietly(L, achieve, tw_give_up(T, A, I, N)).
+!tw_claim_answered(_, _, _, _, _, _, retry).

// A grant for a claim I no longer wait for: given up (the initiator releases it); a grant
// again for a claim I hold (the initiator missed my answer): taken, again.
+tw_grant(T, A, I, N, yes)[source(L)] : L \== self & not tw_claiming(T, A, I, N) & tw_holding(T, A, I, N) <-
    .abolish(tw_grant(T, A, I, N, _));
    !tw_send_quietly(L, achieve, tw_taken(T, A, I, N)).
+tw_grant(T, A, I, N, yes)[source(L)] : L \== self & not tw_claiming(T, A, I, N) <-
    .abolish(tw_grant(T, A, I, N, _));
    !tw_send_quietly(L, achieve, tw_give_up(T, A, I, N)).
+tw_grant(T, A, I, N, no)[source(L)] : L \== self & not tw_claiming(T, A, I, N) <- .abolish(tw_grant(T, A, I, N, _)).
+tw_grant(_, _, _, _, _).

// ---- at the initiator: granting, in arrival order or (bids) to the best claimant

+!tw_claim_request(T, A, I, N, Bid)[source(M)] <-
    !tw_grant_request(T, A, I, M, N, Bid, G);
    if (not (tw_seen(T, A, I, M, N0) & N0 > N)) { !tw_saw(T, A, I, M, N) };
    if (G \== wait) { !tw_answer_claim(T, A, I, M, N, G) }.

+!tw_answer_claim(T, A, I, M, N, G) : .my_name(M) <- +tw_grant(T, A, I, N, G).
+!tw_answer_claim(T, A, I, M, N, G) <-
    !tw_send_quietly(M, tell, tw_grant(T, A, I, N, G));
    if (G == yes) { !!tw_await_taken(T, A, I, M, N, 3) }.

// Bids are compared when the plan's policy is cheapest (or claim_policy(cheapest)): the
// first request for a free item opens a window (claim_window(Ms), default 100 mission ms,
// at least a twentieth of the real-time floor) in which the others join (it closes as soon
// as every member able to do the action has bid); the lowest bid wins (ties by name), the
// others are told no.
tw_by_bid(_T) :- claim_policy(cheapest).
tw_by_bid(T) :- not claim_policy(_) & team(T, P, _) & tw_policy(P, cheapest).
tw_claim_window(W) :- tw_window0(W0) & tw_floor_ms(F) & W = math.max(W0, F / 20).
tw_claim_window(W) :- tw_window0(W) & not tw_floor_ms(_).
tw_window0(W) :- claim_window(W).
tw_window0(100) :- not claim_window(_).
tw_grantable(T, A, I, M) :-
    tw_member(T, M) & not tw_ended(T) & not outcome(T, A, I, _) & not tw_other_share(T, A, I, M) &
    tw_share_gather_ok(T, A, I).
// A share of a synchronised action's item only while no other item of it gathers (teamwork_joint.asl).
tw_share_gather_ok(T, A, share(I, _)) :- tw_gather_ok(T, A, I).
tw_share_gather_ok(_, _, I) :- not (I = share(_, _)).
// A member takes one share of a joint action's item (teamwork.asl, tw_candidate).
tw_other_share(T, A, share(I, _), M) :- tw_my_share(T, A, I, M) | outcome(T, A, I, _).

// A request older than one already seen from M for this item is stale: no. The same one
// again (a duplicate, or asked again): the same answer.
@tw_grant_stale[atomic]
+!tw_grant_request(T, A, I, M, N, _Bid, no) : tw_seen(T, A, I, M, N0) & N < N0 <- true.
@tw_grant_dup[atomic]
+!tw_grant_request(T, A, I, M, N, _Bid, G) : tw_seen(T, A, I, M, N) & not tw_bids_of(T, A, I, M, N) <-
    if (tw_claim_no(T, A, I, M, N) & claimed(T, A, I, M)) { G = yes } else { G = no }.
@tw_grant_bid[atomic]
+!tw_grant_request(T, A, I, M, N, Bid, wait) : tw_by_bid(T) & tw_grantable(T, A, I, M) & not claimed(T, A, I, _) <-
    if (tw_bids(T, A, I, Bs)) {
        .abolish(tw_bids(T, A, I, _));
        .findall(b(C, X, Y), .member(b(C, X, Y), Bs) & X \== M, Others);
        +tw_bids(T, A, I, [b(Bid, M, N) | Others])
    } else {
        +tw_bids(T, A, I, [b(Bid, M, N)]);
        !!tw_award(T, A, I)
    }.
// Free items only: a member that holds the item under another number (a second lane of
// its own, or a give-up still on its way) is told no, and asks again later.
@tw_grant_yes[atomic]
+!tw_grant_request(T, A, I, M, N, _Bid, yes) : tw_grantable(T, A, I, M) & not claimed(T, A, I, _) <-
    !tw_record_claim(T, A, I, M, N).
+!tw_grant_request(_, _, _, _, _, _, no).

+!tw_record_claim(T, A, I, M, N) <-
    .abolish(tw_claim_no(T, A, I, _, _)); +tw_claim_no(T, A, I, M, N);
    .abolish(tw_taken(T, A, I, _, _));
    if (not claimed(T, A, I, M)) { +claimed(T, A, I, M); !tw_news(T, A, I, M) }.
tw_bids_of(T, A, I, M, N) :- tw_bids(T, A, I, Bs) & .member(b(_, M, N), Bs).
// Every member able to do A has bid: the window closes early.
tw_all_bid(T, A, I) :- tw_bids(T, A, I, Bs) & not (tw_member(T, M) & tw_can(T, M, A) & not .member(b(_, M, _), Bs)).
+!tw_saw(T, A, I, M, N) <- .abolish(tw_seen(T, A, I, M, _)); +tw_seen(T, A, I, M, N).

+!tw_award(T, A, I) <-
    ?tw_claim_window(W);
    .wait(tw_all_bid(T, A, I), W, _);
    !tw_award_now(T, A, I, Winner, WN, Losers);
    if (Winner \== none) { !tw_answer_claim(T, A, I, Winner, WN, yes) };
    for (.member(b(_, M, N), Losers)) { !tw_answer_claim(T, A, I, M, N, no) }.
@tw_award_now[atomic]
+!tw_award_now(T, A, I, Winner, WN, Losers) : tw_bids(T, A, I, Bs) <-
    .abolish(tw_bids(T, A, I, _));
    .findall(b(C, M, N), .member(b(C, M, N), Bs) & tw_grantable(T, A, I, M), Ok);
    if (Ok == [] | claimed(T, A, I, _)) { Winner = none; WN = 0; Losers = Bs }
    else {
        .min(Ok, b(_, Winner, WN));
        .findall(b(C, M, N), .member(b(C, M, N), Bs) & M \== Winner, Losers);
        !tw_record_claim(T, A, I, Winner, WN)
    }.
+!tw_award_now(_, _, _, none, 0, []).

// The grant is answered; unanswered, it is sent again (the member answers taken or give
// up), waiting twice as long each time (up to the formation deadline), until an answer,
// the end, or the member's loss (decided by the heartbeat, not here: a slow answer is no
// loss), which returns its claims to the pool.
+!tw_await_taken(T, A, I, M, N, _K) <- ?tw_answer_wait(W); !tw_await_taken_for(T, A, I, M, N, W).
+!tw_await_taken_for(T, A, I, M, N, W) <-
    .wait(tw_taken(T, A, I, M, N) | not tw_claim_no(T, A, I, M, N) | tw_ended(T), W, _);
    if (tw_claim_no(T, A, I, M, N) & not tw_taken(T, A, I, M, N) & not tw_ended(T) & tw_member(T, M)) {
        !tw_send_quietly(M, tell, tw_grant(T, A, I, N, yes));
        ?tw_deadline(D);
        !tw_await_taken_for(T, A, I, M, N, math.min(W * 2, D))
    }.

+!tw_taken(T, A, I, N)[source(M)] : tw_claim_no(T, A, I, M, N) <- +tw_taken(T, A, I, M, N).
+!tw_taken(_, _, _, _).
+!tw_give_up(T, A, I, N)[source(M)] <- !tw_do_release(T, A, I, M, N, gave_up).

// ---- releasing an item (the perform failed or was abandoned, the grant came too late)

+!tw_release(T, A, I, Why) : tw_is_initiator(T) <-
    .my_name(Me);
    if (tw_holding(T, A, I, N)) { .abolish(tw_holding(T, A, I, _)) } else { N = 0 };
    !tw_do_release(T, A, I, Me, N, Why).
+!tw_release(T, A, I, Why) : initiator(T, L) <-
    if (tw_holding(T, A, I, N)) { .abolish(tw_holding(T, A, I, _)) } else { N = 0 };
    .abolish(claimed(T, A, I, _));
    !tw_send(T, L, achieve, tw_release_request(T, A, I, N, Why)).
+!tw_release(_, _, _, _).

+!tw_release_request(T, A, I, N, Why)[source(M)] <- !tw_do_release(T, A, I, M, N, Why).

// Only claim N of M is released (a duplicate, or the release of an older claim, is not),
// and only a failure counts towards max_attempts; a source action (I = new) has no claim.
@tw_release[atomic]
+!tw_do_release(T, A, I, M, N, Why) <-
    if (I == new | tw_claim_no(T, A, I, M, N)) {
        if (claimed(T, A, I, M)) {
            .abolish(claimed(T, A, I, M)); .abolish(tw_claim_no(T, A, I, _, _)); .abolish(tw_taken(T, A, I, _, _));
            !tw_news(T, A, I, none)
        };
        if (Why \== gave_up) { !tw_say([M, " released ", A, " on ", I, " (", Why, ")"]) };
        // a share of a synchronised action after the go: the partners stop, all shares return
        if (I = share(Ii, _) & tw_going(T, A, Ii)) { !tw_abort_joint(T, A, Ii, released(M, Why)) };
        if (Why \== abandoned & Why \== gave_up) {
            if (tw_failures(T, A, I, N0)) { F = N0 + 1 } else { F = 1 };
            .abolish(tw_failures(T, A, I, _)); +tw_failures(T, A, I, F);
            ?tw_max_attempts(Max);
            if (F >= Max) { !fail_plan(T, attempts(A, I, F)) }
        }
    }.

// ---- the members' view of the claims

+!tw_news(T, A, I, H) <-
    if (tw_news_counter(C)) { S = C + 1 } else { S = 1 };
    .abolish(tw_news_counter(_)); +tw_news_counter(S);
    .abolish(tw_news_seq(T, A, I, _)); +tw_news_seq(T, A, I, S);
    !tw_tell_team(T, tw_claim_news(T, A, I, S, H)).

+tw_claim_news(T, A, I, S, H)[source(_)] <- .abolish(tw_claim_news(T, A, I, S, H)); !tw_apply_news(T, A, I, S, H).
@tw_apply_old[atomic]
+!tw_apply_news(T, A, I, S, _H) : tw_news_seq(T, A, I, S0) & S0 >= S <- true.
@tw_apply_news[atomic]
+!tw_apply_news(T, A, I, S, H) <-
    .abolish(tw_news_seq(T, A, I, _)); +tw_news_seq(T, A, I, S);
    .abolish(claimed(T, A, I, _));
    if (H \== none & not outcome(T, A, I, _)) { +claimed(T, A, I, H) }.
