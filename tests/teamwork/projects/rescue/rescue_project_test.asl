// The rescue's own project, agents/rescue.mas2j, as scenario tests on fake NXTs
// (`@[test, mas2j(...), fake_nxt]`): the rescuer starts the mission itself, the test injects
// faults at mission times, waits for the rescuer's .stopMAS (the percept mas_stopped here)
// and asks it for its final beliefs: every patient found, attended and discharged once.
// Run: teamd test tests/teamwork/projects/rescue/rescue_project_test.asl
{ include("teamwork.asl") }   // so that this agent answers the rescuer's calls (it refuses)
{ include("test_assert.asl") }

+!at(Ms, F) <- .wait(Ms); !fault(F).
+!fault(kill(A)) <- .kill_agent(A).

+!assert_every_patient_once <-
    for (.member(A, [a1, a2, a3])) {
        .send(rescuer, askAll, outcome(rescue, A, _, _), Os);
        .findall(I, .member(outcome(rescue, A, I, _), Os), Is);
        !assert_equals([injured(1), injured(2), injured(3), injured(4)], Is);
        !assert_equals(4, .length(Is))
    }.

@[test, mas2j("../../../../agents/rescue.mas2j"), fake_nxt, speed(20), timeout(90000)]
+!test_the_rescue_on_fake_nxts <-
    .wait(mas_stopped(rescuer, S));
    !assert_equals(0, S);
    !assert_every_patient_once;
    .send(rescuer, askOne, lost(rescue, _, _), L);
    !assert_equals(false, L).

// doctor2's agent killed 20 mission seconds in: doctor1 attends everyone.
@[test, mas2j("../../../../agents/rescue.mas2j"), fake_nxt, speed(20), timeout(90000)]
+!test_a_doctor_lost_during_the_rescue <-
    !!at(20000, kill(doctor2));
    .wait(mas_stopped(rescuer, S));
    !assert_equals(0, S);
    !assert_every_patient_once;
    .send(rescuer, askOne, lost(rescue, doctor2, _), lost(rescue, doctor2, Why));
    !assert_true(.ground(Why)).
