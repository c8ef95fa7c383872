// Formation (tests/teamwork/teamwork_test.cpp, formation_two) in `teamd test` form: this
// agent is the rescuer (its initial goal is not run); each test creates its doctors and
// runs the recognition, formation and execution of the rescue itself.
// Run: teamd test tests/teamwork/projects/rescue/formation_test.asl
{ include("rescuer.asl") }
{ include("test_assert.asl") }

@[test, timeout(20000)]
+!test_two_volunteers_one_chosen_by_name <-
    .create_agent(doctor2, "doctor.asl");
    .create_agent(doctor1, "doctor.asl");
    !check_requirements(rescue);
    .findall(I-W, outcome(rescue, a2, I, attended(W)), L);
    .sort(L, S);
    !assert_equals([injured(1)-doctor1, injured(2)-doctor1, injured(3)-doctor1], S);
    .findall(I, outcome(rescue, a3, I, discharged), D);
    !assert_equals(3, .length(D)).

@[test, timeout(20000)]
+!test_no_volunteer_no_team <- !expect_impossible.
// nobody volunteers for r2: the goal fails with task_impossible
+!expect_impossible <- !check_requirements(rescue); !force_failure("a team without r2").
-!expect_impossible[error(task_impossible)] <- !force_pass.
