// The three-role team's own project, chain.mas2j, as scenario tests (`@[test, mas2j(...)]`):
// each test runs the project's agents as `teamd chain.mas2j` would (the boss starts the job
// itself), injects faults at mission times from this agent, waits for the project's
// .stopMAS (kept from ending the run: it is the percept mas_stopped(Agent, Status) here) and
// asks the agents for their final beliefs.
// Run: teamd test tests/teamwork/projects/property/chain_project_test.asl
{ include("teamwork.asl") }   // so that this agent answers the boss's calls (it refuses)
{ include("test_assert.asl") }

+!at(Ms, F) <- .wait(Ms); !fault(F).
+!fault(kill(A)) <- .kill_agent(A).
+!fault(link_down(A)) <- .send(A, untell, body_up(A)); .send(A, tell, body_down(A, link_lost)).

// Agent Who's final outcomes: every item through every action exactly once.
+!assert_each_item_once(Who) <-
    for (.member(A, [find, fix, check])) {
        .send(Who, askAll, outcome(job, A, _, _), Os);
        .findall(I, .member(outcome(job, A, I, _), Os), Is);
        !assert_equals([item(1), item(2), item(3), item(4)], Is);
        !assert_equals(4, .length(Is))
    }.
+!ended(Status) <- .wait(mas_stopped(boss, S)); !assert_equals(Status, S).

@[test, mas2j("chain.mas2j"), timeout(30000), message_faults("delay=0-50,reorder=0.2,dup=0.1,seed=11")]
+!test_the_project_under_message_faults <-
    !ended(0);
    !assert_each_item_once(boss);
    !assert_each_item_once(checker);
    .send(boss, askOne, lost(job, _, _), L);
    !assert_equals(false, L).

@[test, mas2j("chain.mas2j"), timeout(30000)]
+!test_a_fixer_lost_at_150_ms <-
    !!at(150, kill(fixer2));
    !ended(0);
    !assert_each_item_once(boss);
    .send(boss, askOne, lost(job, fixer2, _), L);
    !assert_true(L \== false).

@[test, mas2j("chain.mas2j"), timeout(30000)]
+!test_a_fixers_link_dropped_for_good <-
    !!at(150, link_down(fixer1));
    !ended(0);
    !assert_each_item_once(boss);
    .send(boss, askOne, lost(job, fixer1, _), lost(job, fixer1, Why));
    !assert_equals(left(body_down(link_lost)), Why).

@[test, mas2j("chain.mas2j"), timeout(30000)]
+!test_the_only_checker_lost <-
    !!at(150, kill(checker));
    !ended(3);
    .send(boss, askOne, impossible_reason(job, _), impossible_reason(job, R));
    !assert_equals(uncovered([gauge]), R).
