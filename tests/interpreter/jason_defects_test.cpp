// Programs written from Jason's manual that teamd ran differently (issue 12, "Defects found
// on the way"), each with the output Jason 3.3.2 prints for it: list functions in
// expressions, -b binding from the removed belief, .wait on a self-told belief, the -?g
// failure event, nested sources of messages and answers, the default kqml handling beside
// a user's +!kqml_received plan, .create_agent from a bare project file, and the status of
// a MAS whose intentions wait for ever.
#include <gtest/gtest.h>

#include "agent_fixture.h"

namespace teamd {
namespace {

using testing::AgentSource;
using testing::run_agents;
using testing::run_program;
using Lines = std::vector<std::string>;

TEST(JasonFunctions, ListFunctionsAndInternalActionsAreEvaluatedInExpressions) {
  auto run = run_program(R"(
b(1). b(2). b(3).
!t.
+!t <- L = [5,32,30];
  X = math.max(L); .print(X);
  .print(math.min(L), " ", math.mean(L), " ", math.sum(L), " ", math.average(L));
  .print(math.median([3,1,2,4]), " ", math.std_dev([1,2,3]), " ", math.max([3,a,"s",5]), " ", math.sum([3,a,"s",5]));
  N = .count(b(_)); .print(N);
  .print(.count(b(_)) + 1, " ", .length([a,b]) * 2, " ", .length("abc"));
  if (.count(b(_)) > 2) { .print(yes) };
  ?b(.length([a,b])); .print(found);
  .print(math.round(2.5), " ", math.round(-2.5), " ", math.abs(-3));
  T = system.time; if (T > 1000000) { .print(time_ok) };
  .print(math.floor(2.7), " ", math.ceil(2.1), " ", math.sqrt(16), " ", math.log(1));
  .print(math.std_dev([1]));
  .print(math.average([])).
)");
  EXPECT_EQ(run.lines_of("ag"),
            (Lines{"32", "5 22.333333333333332 67 22.333333333333332", "2.5 1 5 8", "3", "4 4 3",
                   "yes", "found", "3 -2 3", "time_ok", "2 3 4 0", "NaN", "NaN"}));
}

TEST(JasonBeliefs, RemovingAPatternBindsItsVariablesFromTheRemovedBelief) {
  auto run = run_program(R"(
b(1, x)[source(bob)].
b(2, y).
!t.
+!t <- -b(X, From); .print(X, " ", From);
  -b(Y, F2)[source(S)]; .print(Y, " ", F2, " ", S).
)");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"2 y", "1 x bob"}));
}

TEST(JasonWait, WaitOnAnEventWakesOnABeliefTheAgentToldItself) {
  auto run = run_program(R"(
!w.
+!w <- !!tellme; .wait({+c(1)}, 5000); .print(woke).
+!tellme <- .wait(50); .send(ag, tell, c(1)).
)");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"woke"}));
}

TEST(JasonFailure, AFailingTestGoalPlanPostsTheTestGoalFailureEvent) {
  auto run = run_program(R"(
!w.
+!w <- ?g(Z); .print("g ", Z).
+?g(X) <- .print("in +?g"); .fail.
-?g(X) <- .print("in -?g"); X = 7.
)");
  EXPECT_EQ(run.lines_of("ag"), (Lines{"in +?g", "in -?g", "g 7"}));
}

TEST(JasonCommunication, SourcesNestAsJasonNestsThem) {
  auto run = run_agents({AgentSource{"q", R"(
!go.
+!go <- .wait(50);
  .send(r, askOne, w(1,_)); .wait(100);
  .send(r, askOne, v(X), A2); .print("one ", A2);
  .send(r, tell, t(1)[source(z)]); .send(r, achieve, g[source(y)]);
  .send(q, tell, self_fact); .send(q, achieve, self_goal);
  .wait(100);
  .send(r, askAll, t(_), L); .print("all ", L).
+w(X,Y)[source(S)] <- .print("async w ", X, " ", Y, " src ", S).
+self_fact[source(S)] <- .print("self_fact from ", S).
+!self_goal[source(S)] <- .print("self_goal from ", S).
)"},
                         AgentSource{"r", R"(
v(3). v(1). v(2).
w(1,a)[source(x)].
+t(X)[source(S)] <- .print("t ", X, " src ", S).
+!g[source(S)] <- .print("g src ", S).
)"}});
  EXPECT_EQ(run.lines_of("q"),
            (Lines{"async w 1 a src r", "one v(3)[source(r)]", "self_fact from self",
                   "self_goal from self", "all [t(1)[source(r)[source(q)[source(z)]]]]"}));
  EXPECT_EQ(run.lines_of("r"), (Lines{"t 1 src q", "g src q"}));
  EXPECT_TRUE(run.believes("q", "w(1,a)[source(r)[source(x)]]"))
      << ::testing::PrintToString(run.beliefs("q"));
}

TEST(JasonCommunication, AskAllAnswersInBeliefBaseOrder) {
  auto run =
      run_agents({AgentSource{"q", R"(
!go.
+!go <- .send(r, askAll, v(_), L); .print("all ", L);
  .send(r, askAll, w(_,_), L2); .print("all2 ", L2).
)"},
                  AgentSource{"r", "v(3). v(1). v(2).\nw(1,a)[source(x)]. w(2,b). w(0,c).\n"}});
  EXPECT_EQ(run.lines_of("q"),
            (Lines{"all [v(3)[source(r)],v(1)[source(r)],v(2)[source(r)]]",
                   "all2 [w(1,a)[source(r)[source(x)]],w(2,b)[source(r)],w(0,c)[source(r)]]"}));
}

TEST(JasonCommunication, AUserKqmlPlanForOneContentLeavesTheDefaultsForTheOthers) {
  auto run = run_agents({AgentSource{"q", R"(
!go.
+!go <- .send(r, askOne, fullname, A); .print("fullname ", A);
  .send(r, askOne, v(X), A2); .print("one ", A2, " ", X);
  .send(r, askOne, nothere(_), A3); .print("none ", A3);
  .send(r, tell, k(1)); .wait(50);
  .send(r, askOne, k(_), A4); .print("k ", A4).
)"},
                         AgentSource{"r", R"(
v(3). v(1).
+!kqml_received(Sender, askOne, fullname, MsgId) <- .send(Sender, tell, fullname("Rob Ert"), MsgId).
+k(X)[source(S)] <- .print("k ", X, " from ", S).
)"}});
  EXPECT_EQ(run.lines_of("q"),
            (Lines{"fullname fullname(\"Rob Ert\")[source(r)]", "one v(3)[source(r)] X<no-value>",
                   "none false", "k k(1)[source(r)[source(q)]]"}));
  EXPECT_EQ(run.lines_of("r"), (Lines{"k 1 from q"}));
}

TEST(JasonCommunication, TeacherAndStudentExchangePlansAndEnd) {
  auto run = run_agents({AgentSource{"teacher", R"(
!teach.
+!teach <- .send(student, tellHow, "+!greet(X) <- .print(\"hello \", X).");
  .send(student, tellHow, "@p2 +!bye <- .print(bye).");
  .wait(50);
  .send(student, achieve, greet(world));
  .wait(50);
  .send(student, askHow, {+!greet(_)}, Ans); .length(Ans, N); .print("plans ", N);
  .send(student, untellHow, p2);
  .wait(50);
  .send(student, achieve, bye);
  .wait(50);
  .send(student, tell, k(1)); .send(student, tell, k(2));
  .wait(50);
  .send(student, untell, k(1));
  .wait(50);
  .send(student, askAll, k(_), L); .print("all ", L).
)"},
                         AgentSource{"student", R"(
+k(X)[source(S)] <- .print("got k ", X, " from ", S).
-k(X)[source(S)] <- .print("lost k ", X, " from ", S).
)"}});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.lines_of("teacher"),
            (Lines{"plans 1", "all [k(2)[source(student)[source(teacher)]]]"}));
  const Lines student = run.lines_of("student");
  ASSERT_GE(student.size(), 4u) << run.output();
  EXPECT_EQ(student.front(), "hello world");
  EXPECT_TRUE(run.printed_containing(
      "Found a goal for which there is no relevant plan: +!bye[source(teacher)]"))
      << run.output();
  EXPECT_EQ(Lines(student.end() - 3, student.end()),
            (Lines{"got k 1 from teacher", "got k 2 from teacher", "lost k 1 from teacher"}));
}

TEST(JasonRuntime, CreateAgentFromABareProjectFileNameReadsTheProjectFolder) {
  testing::TempDir dir;
  dir.write("x.mas2j", "MAS x { agents: a; }\n");
  dir.write("a.asl", "!s.\n+!s <- .create_agent(bob, \"bob.asl\"); .print(created).\n");
  dir.write("bob.asl", "!hi.\n+!hi <- .print(hello).\n");
  dir.write("outside.asl", "");
  auto result =
      testing::run_teamd({"x.mas2j", "--threads", "1"}, -1, SIGTERM, 20000, dir.path().string());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("[a] created"), std::string::npos) << result.out << result.err;
  EXPECT_NE(result.out.find("[bob] hello"), std::string::npos) << result.out << result.err;
}

TEST(JasonRuntime, CreateAgentFromABareProjectFileStillRefusesFilesOutside) {
  testing::TempDir dir;
  testing::TempDir other;
  const std::string elsewhere = other.write("evil.asl", "!hi.\n+!hi <- .print(evil).\n");
  dir.write("x.mas2j", "MAS x { agents: a; }\n");
  dir.write("a.asl",
            "!s.\n+!s <- .create_agent(bob, \"" + elsewhere + "\").\n-!s <- .print(refused).\n");
  auto result =
      testing::run_teamd({"x.mas2j", "--threads", "1"}, -1, SIGTERM, 20000, dir.path().string());
  EXPECT_NE(result.out.find("[a] refused"), std::string::npos) << result.out << result.err;
  EXPECT_EQ(result.out.find("evil"), std::string::npos) << result.out;
}

TEST(JasonRuntime, AMasWhoseIntentionsWaitForEverEndsWithTheStalledStatusAndNamesThem) {
  testing::TempDir dir;
  const std::string project = dir.write("st.mas2j", "MAS st { agents: a; b; }\n");
  dir.write("a.asl", "!go.\n+!go <- .send(b, askOne, never(_), A); .print(A).\n");
  dir.write("b.asl",
            "!w.\n@waiter +!w <- .wait({+nothing}).\n"
            "+!kqml_received(S, askOne, never(_), M) <- .print(\"will not answer\").\n");
  auto result = testing::run_teamd({project, "--threads", "1"});
  EXPECT_EQ(result.exit_code, 5) << result.err;
  EXPECT_NE(result.out.find("[b] will not answer"), std::string::npos) << result.out;
  EXPECT_NE(result.err.find("2 intentions still wait"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("agent a, intention 1, plan p__1 for +!go[source(self)] ("),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("a.asl:2): waits for an answer"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("a.asl:2:9: .send(b,askOne,never(_"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("agent b, intention 1, plan waiter for +!w[source(self)] ("),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("b.asl:2): waits for an event"), std::string::npos) << result.err;
}

TEST(JasonRuntime, AMasThatEndsWithNothingWaitingStillEndsWithStatusZero) {
  auto run = run_program("!g.\n+!g <- .print(done).\n");
  EXPECT_EQ(run.exit_code, 0);
}

TEST(JasonProject, AgentOptionsTeamdDoesNotHonourAreWarnedWithTheirPosition) {
  testing::TempDir dir;
  const std::string project = dir.write("o.mas2j",
                                        "MAS o {\n  agents: a [verbose=2, events=requeue, "
                                        "beliefs=\"x(1)\", tro=false, colour=red];\n}\n");
  dir.write("a.asl", "!s.\n+!s : x(1) <- .print(ok).\n");
  auto result = testing::run_teamd({project, "--threads", "1"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("[a] ok"), std::string::npos) << result.out;
  EXPECT_NE(result.err.find("o.mas2j:2:22: warning: agent a: option verbose=2 is not honoured"),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("option events=requeue is not honoured"), std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("option colour=red is not an option of Jason or teamd"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(result.err.find("option beliefs"), std::string::npos) << result.err;
  EXPECT_EQ(result.err.find("option tro"), std::string::npos) << result.err;
}

TEST(JasonErrors, FailureTextsNameTheSourceAsJasonDoes) {
  auto run = run_program(R"(!s.
!t.
+!s <- .print(start);
  X = 1;
  X = 2.
-!s[code_src(S), error_msg(M), error(E), code(C)] <- .print(S, " ", E, " [", M, "] ", C).
+!t <- .nth(5, [a], X).
)");
  EXPECT_TRUE(run.printed(
      "[ag] file:ag.asl constraint_failed [Constraint (X = 2) was not satisfied (file:ag.asl:5) "
      "un={X=1}] (1 = 2)"))
      << run.output();
  EXPECT_TRUE(
      run.printed_containing(",code_line(7),code_src(\"file:ag.asl\"),error(internal_action),"
                             "error_msg(\"nth: index 5 is out of bounds (1)\"),source(self)]\n"
                             "intention 2: \n    +!t[source(self)] <- ... .nth(5,[a],X) / {}\n"))
      << run.output();
  EXPECT_TRUE(
      run.printed("[ag] Error in internal action '.nth(5,[a],X)' (file:ag.asl:7): nth: index 5 is "
                  "out of bounds (1)"))
      << run.output();
}

TEST(JasonProject, VerboseZeroPrintsRawTextAsJasonsWarningLevel) {
  testing::TempDir dir;
  const std::string project = dir.write("v.mas2j", "MAS v { agents: a [verbose=0]; b; }\n");
  dir.write("a.asl",
            "!s.\n+!s <- .print(\".\"); .print(\".\"); .println; .println(x, 1); .send(b, achieve, "
            "go).\n");
  dir.write("b.asl", "+!go <- .print(normal).\n");
  auto result = testing::run_teamd({project, "--threads", "1"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "..\nx1\n[b] normal\n") << result.err;
  EXPECT_EQ(result.err, "");
}

}  // namespace
}  // namespace teamd
