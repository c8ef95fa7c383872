// Scenario tests of the whole rescue team in `teamd test` form: this agent is the rescuer
// (the initiator); each test creates its doctors, schedules faults at mission times
// (!at(Ms, Fault): lose a member, drop a robot link and bring it back, tell the initiator a
// member is lost), may run under message faults (@[test, message_faults("...")], or
// `teamd test --message-faults SPEC`), runs the mission to its end and checks the final
// beliefs: how the task ended, who was lost, and that every patient went through every
// action exactly once.
// Run: teamd test tests/teamwork/projects/rescue/scenario_test.asl
{ include("rescuer.asl") }
{ include("test_assert.asl") }
team_policy(p, all).
heartbeat(200, 600).

// ---- faults at mission times (from the test's start)
+!at(Ms, F) <- .wait(Ms); !fault(F).
+!fault(kill(A)) <- .kill_agent(A).
+!fault(link_down(A)) <- .send(A, untell, body_up(A)); .send(A, tell, body_down(A, link_lost)).
+!fault(link_up(A)) <- .send(A, untell, body_down(A, link_lost)); .send(A, tell, body_up(A)).
+!fault(member_lost(A)) <- +member_lost(A).
+!fault(tell(A, B)) <- .send(A, tell, B).

// ---- outcomes
// Every patient found, attended and discharged exactly once.
+!assert_every_patient_once <-
    for (.member(A, [a1, a2, a3])) {
        .findall(I, outcome(rescue, A, I, _), Is);
        .sort(Is, S);
        !assert_equals([injured(1), injured(2), injured(3)], S)
    }.
// The mission, expected to be achieved.
+!mission_achieved <- !check_requirements(rescue); !assert_every_patient_once.
// The mission, expected to end impossible with reason R.
+!mission_impossible(_R) <- !check_requirements(rescue); !force_failure("the task was achieved").
-!mission_impossible(R)[error(task_impossible), reason(Why)] <- !assert_equals(R, Why).
+!create_doctors(Ds) <- for (.member(D, Ds)) { .create_agent(D, "doctor.asl") }.

@[test, timeout(20000)]
+!test_no_fault_every_patient_once <-
    !create_doctors([doctor1, doctor2]);
    !mission_achieved;
    !assert_false(lost(rescue, _, _)).

@[test, timeout(20000)]
+!test_a_doctor_lost_at_400_ms_the_other_takes_over <-
    !create_doctors([doctor1, doctor2]);
    !!at(400, kill(doctor2));
    !mission_achieved;
    !assert_true(lost(rescue, doctor2, _));
    ?team(rescue, p, Team);
    !assert_false(.member([doctor2, _], Team)).

@[test, timeout(20000)]
+!test_the_only_doctor_lost_the_task_is_impossible <-
    !create_doctors([doctor1]);
    !!at(400, kill(doctor1));
    !mission_impossible(uncovered([r2])).

@[test, timeout(20000)]
+!test_a_member_lost_belief_dismisses_the_doctor <-
    !create_doctors([doctor1, doctor2]);
    !!at(300, member_lost(doctor1));
    !mission_achieved;
    !assert_true(lost(rescue, doctor1, lost)).

@[test, timeout(20000)]
+!test_a_robot_link_dropped_for_good_the_doctor_leaves <-
    !create_doctors([doctor1, doctor2]);
    !!at(400, link_down(doctor2));
    !mission_achieved;
    ?lost(rescue, doctor2, Why);
    !assert_equals(left(body_down(link_lost)), Why).

@[test, timeout(20000)]
+!test_a_robot_link_back_within_the_grace_is_no_loss <-
    !create_doctors([doctor1, doctor2]);
    !fault(tell(doctor2, link_grace(1000)));
    !!at(300, link_down(doctor2));
    !!at(600, link_up(doctor2));
    !mission_achieved;
    !assert_false(lost(rescue, _, _)).

@[test, timeout(30000), message_faults("delay=0-50,reorder=0.2,dup=0.1,seed=3")]
+!test_delayed_reordered_duplicated_messages_every_patient_once <-
    !create_doctors([doctor1, doctor2]);
    !mission_achieved;
    !assert_false(lost(rescue, _, _)).

@[test, timeout(30000), message_faults("delay=0-50,reorder=0.2,dup=0.1,seed=5")]
+!test_delayed_messages_and_a_doctor_lost <-
    !create_doctors([doctor1, doctor2]);
    !!at(500, kill(doctor1));
    !mission_achieved;
    !assert_true(lost(rescue, doctor1, _)).
