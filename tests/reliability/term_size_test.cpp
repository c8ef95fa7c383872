// Issue 14: a general bound on the size of a term. A term that shares its parts,
// `+!g(T, N) <- !g(f(T, T), N + 1)`, is 64 nodes in memory after 64 goals but 2^64 when
// printed, compared, stored or copied: before, `.print` of it (or an error report, or a
// `+b(T)`) walked every path and never ended. Terms now carry their walk size
// (Term::size(), saturating), steps are checked against max_term_size before they run, and
// error reports stop printing a term after 2,000 bytes (PrintCap).
#include "logic/term_size.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "process_fixture.h"
#include "terms/term_print.h"

namespace teamd::reliability {
namespace {

// f(T, T) `levels` times over `leaf`: levels + 1 nodes in memory.
Term doubled(int levels, Term leaf = Term::atom("a")) {
  Term t = std::move(leaf);
  for (int i = 0; i < levels; ++i) t = Term::structure(intern("f"), {t, t});
  return t;
}

TEST(TermSize, counts_what_a_walk_visits_shared_parts_each_time) {
  EXPECT_EQ(Term::atom("a").size(), 1u);
  EXPECT_EQ(Term::number(2).size(), 1u);
  EXPECT_EQ(Term::var(0, intern("X")).size(), 1u);
  EXPECT_EQ(Term::string("long text").size(), 1u);
  EXPECT_EQ(doubled(1).size(), 3u);  // f(a, a)
  EXPECT_EQ(doubled(10).size(), 2047u);
  // f(a)[b, c]: the node, its argument and the annotation list [b, c] (two cells, two atoms, nil).
  EXPECT_EQ(Term::structure(intern("f"), {Term::atom("a")},
                            Term::list({Term::atom("b"), Term::atom("c")}))
                .size(),
            2u + 5u);
  EXPECT_EQ(Term::list({Term::number(1), Term::number(2), Term::number(3)}).size(),
            7u);  // 3 cells, 3 numbers, []
  EXPECT_EQ(Term::expr(Op::add, {Term::number(1), Term::number(2)}).size(), 3u);
  // 2^65 - 1 saturates; so does anything built on it.
  EXPECT_EQ(doubled(64).size(), Term::max_size);
  EXPECT_EQ(Term::structure(intern("g"), {doubled(64), Term::atom("x")}).size(), Term::max_size);
  EXPECT_EQ(doubled(31).size(), 0xffffffffu);  // 2^32 - 1, the largest exact size
}

TEST(TermSize, bound_size_follows_bindings_without_building_the_term) {
  Bindings env;
  const std::uint32_t at = env.allocate(2);
  env.bind(at, doubled(20), 0);  // X = 2^21 - 1 nodes, 21 in memory
  const Term x = Term::var(0, intern("X"));
  const Term fxx = Term::structure(intern("f"), {x, x});
  const auto start = std::chrono::steady_clock::now();
  EXPECT_GT(bound_size(fxx, at, env, 1'000'000), 1'000'000u);
  EXPECT_EQ(bound_size(fxx, at, env, std::uint64_t{1} << 50),
            2 * ((std::uint64_t{1} << 21) - 1) + 1);
  env.bind(at + 1, doubled(40), 0);  // stored sizes saturate at 2^32 - 1; a sum of them does not
  const Term y = Term::var(1, intern("Y"));
  EXPECT_EQ(bound_size(Term::structure(intern("f"), {y, y}), at, env, std::uint64_t{1} << 50),
            2 * std::uint64_t{Term::max_size} + 1);
  Bindings free_env;
  const std::uint32_t free_at = free_env.allocate(1);
  EXPECT_EQ(
      bound_size(Term::structure(intern("g"), {Term::var(0, intern("Z"))}), free_at, free_env, 100),
      2u);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST(TermSize, a_print_cap_prints_a_term_of_2_to_the_64_nodes_at_once) {
  const Term huge = doubled(64);
  const auto start = std::chrono::steady_clock::now();
  std::string text;
  {
    PrintCap cap(100);
    print_term(text, huge);
    EXPECT_TRUE(cap.cut());
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
  EXPECT_GE(text.size(), 100u);
  EXPECT_LT(text.size(), 100u + 2 * 64 + 8);  // then only the open levels' "," and ")"
  EXPECT_EQ(text.rfind("f(f(f(f(", 0), 0u) << text;
  PrintCap roomy(1000);
  EXPECT_EQ(to_string(doubled(2)), "f(f(a,a),f(a,a))");
  EXPECT_FALSE(roomy.cut());
}

struct SizeRun {
  int status = -1;
  std::string out, err;
  double seconds = 0;
};

SizeRun run_sized(std::vector<std::string> args, int limit_ms = 60000) {
  const auto start = std::chrono::steady_clock::now();
  ChildProcess teamd(teamd_args(std::move(args)));
  const auto status = teamd.wait_exit(limit_ms);
  wait_for_end_of_output(teamd);
  SizeRun r;
  r.status = status ? *status : -1;
  r.out = teamd.out();
  r.err = teamd.err();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::string size_text(const SizeRun& r) {
  return "status " + std::to_string(r.status) + "\n" + r.out.substr(0, 20000) +
         r.err.substr(0, 5000);
}

// The program: doubling 64 times, then printing. With the default budget (50 million)
// the step that would make the term of 2^26 - 1 nodes fails, naming agent, plan and line; the
// report is short; the run ends by itself with status 6 (a budget hit, unhandled).
TEST(TermSize, a_term_doubled_64_times_is_refused_with_the_position) {
  MissionDir dir;
  const std::string asl = dir.write("twice.asl",
                                    "!g(a, 0).\n"
                                    "+!g(T, N) : N < 64 <- !g(f(T, T), N + 1).\n"
                                    "+!g(T, 64) <- .print(T).\n");
  const SizeRun run = run_sized({asl, "--max-time", "60"});
  EXPECT_EQ(run.status, 6) << size_text(run);
  EXPECT_LT(run.seconds, 30) << size_text(run);
  EXPECT_NE(run.out.find("[twice] No failure event was generated for +!g(f(f(f("),
            std::string::npos)
      << size_text(run);
  EXPECT_NE(run.out.find("nodes)"), std::string::npos)
      << size_text(run);  // "... (a term of N nodes)"
  EXPECT_NE(
      run.out.find(
          "(file:twice.asl:2): the term of this step has more than 50000000 nodes when printed, "
          "compared or copied (shared parts count each time they are reached; max_term_size)"),
      std::string::npos)
      << size_text(run);
  EXPECT_LT(run.out.size(), 40000u) << size_text(run);
  EXPECT_NE(
      run.err.find(
          "teamd: agent twice: 1 intention dropped by a budget, no failure plan (term_too_big 1)"),
      std::string::npos)
      << size_text(run);
}

// The budget as an agent option; a failure plan handles it (status 0); storing, sending and
// printing such a term are refused the same way (each its own intention).
TEST(TermSize, max_term_size_is_an_agent_option_and_a_failure_plan_handles_it) {
  MissionDir dir;
  dir.write("big.asl",
            "!g(a, 0).\n"
            "+!g(T, N) <- !g(f(T, T), N + 1).\n"
            "-!g(T, N)[error(term_too_big)] <- .print(\"refused at \", N); !!store(T); !!say(T); "
            "!!tell(T).\n"
            "+!store(T) <- +big(f(T, T)).\n"
            "+!say(T) <- .print(f(T, T)).\n"
            "+!tell(T) <- .send(big, tell, big(f(T, T))).\n"
            "-!store(_)[error(E)] <- .print(\"store \", E).\n"
            "-!say(_)[error(E)] <- .print(\"say \", E).\n"
            "-!tell(_)[error(E)] <- .print(\"tell \", E).\n");
  const std::string mas2j =
      dir.write("big.mas2j", "MAS big { agents: big [max_term_size=1000]; }\n");
  const SizeRun run = run_sized({mas2j, "--max-time", "30"});
  EXPECT_EQ(run.status, 0) << size_text(run);
  // g(f^9(a), 9) is 1 + 1023 + 1 = 1025 nodes: the step making it fails.
  EXPECT_NE(run.out.find("[big] refused at 8"), std::string::npos) << size_text(run);
  EXPECT_NE(run.out.find("[big] store term_too_big"), std::string::npos) << size_text(run);
  EXPECT_NE(run.out.find("[big] say term_too_big"), std::string::npos) << size_text(run);
  EXPECT_NE(run.out.find("[big] tell term_too_big"), std::string::npos) << size_text(run);
}

}  // namespace
}  // namespace teamd::reliability
