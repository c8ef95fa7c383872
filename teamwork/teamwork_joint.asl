// teamwork_joint.asl: joint actions (count(A, R, K), K > 1), part of teamwork.asl (included
// by it). Each item of a joint action is done by K distinct members, one share(Item, J)
// each (J = 1..K), claimed like an item. With synchronised(A) the K performs of an item
// happen together: docs/teamwork.md, "Counts" and "Synchronised joint performs".
//
//   member M (holds share J of item I, claim N)   initiator L
//   tw_ready(T, A, share(I, J), N)       ---->    when every share of I is held and ready:
//                                        <----    tw_go(T, A, share(I, J), N, At) to each holder
//   waits until mission time At (sync_margin after the go: the shares start at one moment
//   however the go messages were delayed), then performs;
//   done: tw_share_done(..., N, V)       ---->    every share done: the shares' outcomes and
//                                                 the item's outcome told to the team
//   a holder fails, gives up or is lost after the go: every share of I returns to the pool
//                                        <----    tw_joint_abort(T, A, share(I, J), N): a perform
//                                                 still running is dropped (not a failure)
// The member sends ready (and done) again every answer wait until it is answered; a ready or
// done for a claim that is no longer current is answered by an abort (or the item's outcome).
// Only one item of a synchronised action gathers its holders at a time (one waiting member
// per item would wait forever when every free member waits for a different item).

tw_synchronised(A) :- synchronised(A) & tw_joint(A, _).
// How long after the go the shares start (mission ms, at least a fortieth of the real-time
// floor): longer than the go messages take, so that they start at one moment.
tw_sync_margin(M) :- sync_margin(M0) & tw_floor_ms(F) & M = math.max(M0, F / 40).
tw_sync_margin(M) :- sync_margin(M) & not tw_floor_ms(_).
tw_sync_margin(M) :- not sync_margin(_) & tw_floor_ms(F) & M = math.max(50, F / 40).
tw_sync_margin(50) :- not sync_margin(_) & not tw_floor_ms(_).
// Item I of A has holders waiting for the others: no other item of A gathers meanwhile.
tw_gathering(T, A, I) :-
    tw_synchronised(A) & tw_joint(A, K) & claimed(T, A, share(I, _), _) & not outcome(T, A, I, _) &
    not tw_going(T, A, I) & .count(claimed(T, A, share(I, _), _), C) & C < K.
tw_gather_ok(_T, A, _I) :- not tw_synchronised(A).
tw_gather_ok(T, A, I) :- tw_synchronised(A) & not (tw_gathering(T, A, I2) & I2 \== I).
tw_all_ready(T, A, I) :-
    tw_joint(A, K) &
    .findall(J, .range(J, 1, K) & claimed(T, A, share(I, J), M) & tw_claim_no(T, A, share(I, J), M, N) &
                tw_ready_got(T, A, share(I, J), M, N), Js) & .length(Js, K).
tw_all_shares_done(T, A, I) :-
    tw_joint(A, K) & .findall(J, .range(J, 1, K) & tw_share_result(T, A, share(I, J), _, _), Js) & .length(Js, K).

// ---- at the member

// A share of a synchronised action's item: claimed like an item; ready, then the go; performed
// (the application's perform of the item itself) from the go's moment unless stopped
// meanwhile; done is told to the initiator, which tells the shares' and the item's outcomes.
+!tw_do(T, A, share(I, J)) : tw_synchronised(A) <-
    !tw_claim(T, A, share(I, J), G);
    if (G == yes) {
        if (tw_holding(T, A, share(I, J), N0)) { N = N0 } else { N = 0 };
        !tw_rendezvous(T, A, share(I, J), N, Go);
        if (Go == go) { !tw_start_at(T, A, share(I, J), N); !tw_begin_share(T, A, share(I, J), N, Begun) }
        else { Begun = no };
        if (Begun == yes) {
            !tw_perform(T, A, I, V, S);
            .abolish(tw_performing(T, A, share(I, J), N));
            if (S == ok) { .my_name(Me); !tw_report_done(T, A, share(I, J), N, by(Me, V)) }
            elif (not tw_joint_aborted(T, A, share(I, J), N)) { !tw_release(T, A, share(I, J), S) }
        };
        .abolish(tw_holding(T, A, share(I, J), N)); .abolish(tw_go(T, A, share(I, J), N, _));
        .abolish(tw_joint_aborted(T, A, share(I, J), N))
    }.
// A share of a joint action's item (not synchronised): claimed like an item and performed at
// once; the share's outcome is by(Me, Outcome), and the initiator records the item's outcome
// (the list of the shares') when every share is done.
+!tw_do(T, A, share(I, J)) <-
    !tw_claim(T, A, share(I, J), G);
    if (G == yes) {
        !tw_perform(T, A, I, V, S);
        .my_name(Me);
        if (S == ok) { !tw_inform(T, A, share(I, J), by(Me, V)) } else { !tw_release(T, A, share(I, J), S) }
    }.

// Ready, asked again every answer wait, until the go, an abort or the end.
+!tw_rendezvous(T, A, S, N, Go) <- ?tw_answer_wait(W); !tw_ready_loop(T, A, S, N, W, Go).
+!tw_ready_loop(T, A, S, N, W, Go) <-
    !tw_to_initiator(T, tw_ready(T, A, S, N));
    .wait(tw_go(T, A, S, N, _) | tw_joint_aborted(T, A, S, N) | tw_ended(T), W, _);
    if (tw_go(T, A, S, N, _) & not tw_joint_aborted(T, A, S, N) & not tw_ended(T)) { Go = go }
    elif (tw_joint_aborted(T, A, S, N) | tw_ended(T)) { Go = no }
    else { !tw_ready_loop(T, A, S, N, W, Go) }.

// Not stopped meanwhile: performing (atomic with the abort's check of tw_performing, so an
// abort either finds the perform running or is seen here).
@tw_begin_share[atomic]
+!tw_begin_share(T, A, S, N, yes) : not tw_joint_aborted(T, A, S, N) & not tw_ended(T) <- +tw_performing(T, A, S, N).
+!tw_begin_share(_, _, _, _, no).

// The go's moment (mission ms): the shares start together.
+!tw_start_at(T, A, S, N) : tw_go(T, A, S, N, At) <-
    .nano_time(Now); D = At - Now / 1000000;
    if (D > 0) { .wait(D) }.
+!tw_start_at(_, _, _, _).

// Done, told again every answer wait, until the item's outcome, an abort or the end (the
// member keeps its lane meanwhile: the item is not done before all its shares are).
+!tw_report_done(T, A, S, N, V) <- ?tw_answer_wait(W); !tw_done_loop(T, A, S, N, V, W).
+!tw_done_loop(T, A, share(I, J), N, V, W) <-
    !tw_to_initiator(T, tw_share_done(T, A, share(I, J), N, V));
    .wait(outcome(T, A, I, _) | tw_joint_aborted(T, A, share(I, J), N) | tw_ended(T), W, _);
    if (not outcome(T, A, I, _) & not tw_joint_aborted(T, A, share(I, J), N) & not tw_ended(T)) {
        !tw_done_loop(T, A, share(I, J), N, V, W)
    }.

+!tw_to_initiator(T, tw_ready(T, A, S, N)) : tw_is_initiator(T) <- .my_name(Me); !tw_got_ready(T, A, S, Me, N).
+!tw_to_initiator(T, tw_share_done(T, A, S, N, V)) : tw_is_initiator(T) <-
    .my_name(Me); !tw_got_done(T, A, S, Me, N, V).
+!tw_to_initiator(T, Msg) : initiator(T, L) <- !tw_send_quietly(L, achieve, Msg).
+!tw_to_initiator(_, _).

// The initiator stopped this share (a partner failed or was lost): a perform still running
// is dropped as abandoned, and the lane ends without a release (the initiator released it).
+!tw_joint_abort(T, A, S, N)[source(L)] : initiator(T, L) <- !tw_aborted(T, A, S, N).
+!tw_joint_abort(_, _, _, _).
@tw_aborted[atomic]
+!tw_aborted(T, A, share(I, J), N) <-
    +tw_joint_aborted(T, A, share(I, J), N);
    if (tw_performing(T, A, share(I, J), N)) { +tw_abandoning(T, A, I); .fail_goal(perform(T, A, I, _)) }.

// ---- at the initiator

+!tw_ready(T, A, S, N)[source(M)] <- !tw_got_ready(T, A, S, M, N).
@tw_got_ready_done[atomic]
+!tw_got_ready(T, A, share(I, _J), M, _N) : outcome(T, A, I, V) <- !tw_tell_one(M, outcome(T, A, I, V)).
@tw_got_ready[atomic]
+!tw_got_ready(T, A, share(I, J), M, N) : claimed(T, A, share(I, J), M) & tw_claim_no(T, A, share(I, J), M, N) <-
    if (not tw_ready_got(T, A, share(I, J), M, N)) { +tw_ready_got(T, A, share(I, J), M, N) };
    if (tw_going(T, A, I) & tw_go_at(T, A, I, At)) {
        !tw_tell_one(M, tw_go(T, A, share(I, J), N, At))
    } elif (tw_all_ready(T, A, I)) {
        +tw_going(T, A, I);
        ?tw_sync_margin(Margin); .nano_time(Now); At = Now / 1000000 + Margin;
        .abolish(tw_go_at(T, A, I, _)); +tw_go_at(T, A, I, At);
        ?tw_joint(A, K);
        .findall(g(M2, J2, N2), .range(J2, 1, K) & claimed(T, A, share(I, J2), M2) &
                 tw_claim_no(T, A, share(I, J2), M2, N2), Gs);
        !tw_say(["joint ", A, " on ", I, ": every share ready, go"]);
        for (.member(g(M2, J2, N2), Gs)) { !tw_tell_one(M2, tw_go(T, A, share(I, J2), N2, At)) }
    }.
+!tw_got_ready(T, A, S, M, N) <- !tw_tell_abort(T, A, S, M, N).

+!tw_share_done(T, A, S, N, V)[source(M)] <- !tw_got_done(T, A, S, M, N, V).
@tw_got_done_item[atomic]
+!tw_got_done(T, A, share(I, _J), M, _N, _V) : outcome(T, A, I, Vi) <- !tw_tell_one(M, outcome(T, A, I, Vi)).
@tw_got_done[atomic]
+!tw_got_done(T, A, share(I, J), M, N, V) :
        claimed(T, A, share(I, J), M) & tw_claim_no(T, A, share(I, J), M, N) & tw_going(T, A, I) <-
    .abolish(tw_share_result(T, A, share(I, J), _, _)); +tw_share_result(T, A, share(I, J), M, V);
    if (tw_all_shares_done(T, A, I)) {
        .findall(r(J2, B), tw_share_result(T, A, share(I, J2), _, B), Rs);
        .abolish(tw_going(T, A, I)); .abolish(tw_go_at(T, A, I, _)); .abolish(tw_share_result(T, A, share(I, _), _, _));
        .abolish(tw_ready_got(T, A, share(I, _), _, _));
        // the shares' outcomes (their event records the item's, tw_joint_done)
        for (.member(r(J2, B), Rs)) { !tw_inform(T, A, share(I, J2), B) }
    }.
+!tw_got_done(T, A, S, M, N, _V) <- !tw_tell_abort(T, A, S, M, N).

// Every share of item I returns to the pool; the holders are told to stop.
+!tw_abort_joint(T, A, I, Why) <-
    .abolish(tw_going(T, A, I)); .abolish(tw_go_at(T, A, I, _));
    .abolish(tw_share_result(T, A, share(I, _), _, _)); .abolish(tw_ready_got(T, A, share(I, _), _, _));
    .findall(h(J, M, N), claimed(T, A, share(I, J), M) & tw_claim_no(T, A, share(I, J), M, N), Hs);
    for (.member(h(J, M, N), Hs)) {
        .abolish(claimed(T, A, share(I, J), M)); .abolish(tw_claim_no(T, A, share(I, J), _, _));
        .abolish(tw_taken(T, A, share(I, J), _, _));
        !tw_news(T, A, share(I, J), none);
        !tw_tell_abort(T, A, share(I, J), M, N)
    };
    !tw_say(["joint ", A, " on ", I, " stopped (", Why, "): every share returns to the pool"]).

+!tw_tell_abort(T, A, S, M, N) : .my_name(M) <- !tw_aborted(T, A, S, N).
+!tw_tell_abort(T, A, S, M, N) <- !tw_send_quietly(M, achieve, tw_joint_abort(T, A, S, N)).
+!tw_tell_one(M, B) : .my_name(M) <- +B.
+!tw_tell_one(M, B) <- !tw_send_quietly(M, tell, B).

// Outcomes reach every member; at the initiator the last share of an item gives the item's.
+outcome(T, A, share(I, J), _V)[source(_S)] <-
    .abolish(claimed(T, A, share(I, J), _)); .abolish(tw_claim_no(T, A, share(I, J), _, _));
    if (tw_is_initiator(T)) { !tw_joint_done(T, A, I) }.

// At the initiator: every share of a joint action's item done -> the item's outcome, the
// shares' by(Member, Outcome) sorted.
@tw_joint_done[atomic]
+!tw_joint_done(T, A, I) :
        tw_joint(A, K) & not outcome(T, A, I, _) &
        .findall(B, outcome(T, A, share(I, _), B), Bs) & .length(Bs, N) & N >= K <-
    .sort(Bs, Sorted);
    !tw_inform(T, A, I, Sorted).
+!tw_joint_done(_, _, _).
