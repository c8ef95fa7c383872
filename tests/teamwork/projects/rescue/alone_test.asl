// Recognition (tests/teamwork/teamwork_test.cpp, alone) in `teamd test` form: this agent is
// the medic, with every requirement of plan p; a doctor is there, and is not called.
{ include("medic.asl") }
{ include("test_assert.asl") }

@[test, timeout(20000)]
+!test_nothing_missing_performs_alone <-
    .create_agent(doctor1, "doctor.asl");
    .my_name(Me);
    !check_requirements(rescue);
    .findall(I-W, outcome(rescue, a2, I, attended(W)), L);
    .sort(L, S);
    !assert_true(S == [injured(1)-Me, injured(2)-Me, injured(3)-Me]).
