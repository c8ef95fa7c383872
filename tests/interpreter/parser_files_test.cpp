// Files on disk: includes (relative, library paths, cycles, missing), .mas2j projects
// (options, #N, aslSourcePath, errors), and `teamd check` over the conformance corpus.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "syntax/parse.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

namespace fs = std::filesystem;

class FilesFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("teamd_parser_" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  static std::string errors(const std::vector<Diagnostic>& diagnostics) {
    std::string out;
    for (const Diagnostic& d : diagnostics) out += format_diagnostic(d) + "\n";
    return out;
  }
  fs::path dir_;
};

using Include = FilesFixture;

TEST_F(Include, a_relative_include_is_expanded_in_place) {
  write("lib/util.asl", "greeting(hello).\n+!greet(W) <- .print(W).\n");
  const std::string main =
      write("main.asl", "first.\n{ include(\"lib/util.asl\") }\nlast.\n!start.\n");
  const ParseResult<AgentProgram> result = parse_agent_file(main);
  ASSERT_TRUE(result.ok()) << errors(result.diagnostics);
  const AgentProgram& program = *result.value;
  ASSERT_EQ(program.beliefs.size(), 3u);
  EXPECT_EQ(to_string(program.beliefs[0].head), "first");
  EXPECT_EQ(to_string(program.beliefs[1].head), "greeting(hello)");
  EXPECT_EQ(to_string(program.beliefs[2].head), "last");
  ASSERT_EQ(program.plans.size(), 1u);
  EXPECT_EQ(atom_name(program.plans[0]->pos.file), (dir_ / "lib/util.asl").string());
  EXPECT_EQ(program.plans[0]->pos.line, 2u);
  EXPECT_EQ(program.files.size(), 2u);
}

TEST_F(Include, library_paths_are_searched_after_the_including_files_directory) {
  write("libs/shared.asl", "shared(1).\n");
  const std::string main = write("agents/main.asl", "{ include(\"shared.asl\") }\n");
  ParseOptions options;
  options.library_paths = {(dir_ / "libs").string()};
  const ParseResult<AgentProgram> result = parse_agent_file(main, options);
  ASSERT_TRUE(result.ok()) << errors(result.diagnostics);
  EXPECT_EQ(result.value->beliefs.size(), 1u);
}

TEST_F(Include, a_jason_jar_path_is_found_in_the_library_then_by_its_name_beside_the_includer) {
  // Jason's test suite: { include("$jasonJar/test/jason/inc/test_assert.asl") } from inc/.
  write("inc/test_assert.asl", "assert_lib.\n");
  const std::string manager =
      write("inc/tester.asl", "{ include(\"$jasonJar/test/jason/inc/test_assert.asl\") }\n");
  const ParseResult<AgentProgram> beside = parse_agent_file(manager);
  ASSERT_TRUE(beside.ok()) << errors(beside.diagnostics);
  EXPECT_EQ(beside.value->beliefs.size(), 1u);

  write("lib/test/jason/inc/test_assert.asl", "from_library.\n");
  ParseOptions options;
  options.library_paths = {(dir_ / "lib").string()};
  const ParseResult<AgentProgram> library = parse_agent_file(manager, options);
  ASSERT_TRUE(library.ok()) << errors(library.diagnostics);
  ASSERT_EQ(library.value->beliefs.size(), 1u);
  EXPECT_EQ(to_string(library.value->beliefs[0].head), "from_library");
}

TEST_F(Include, a_missing_include_is_an_error_at_the_directive) {
  const std::string main = write("main.asl", "b.\n  { include(\"nowhere.asl\") }\n");
  const ParseResult<AgentProgram> result = parse_agent_file(main);
  ASSERT_FALSE(result.ok());
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_EQ(result.diagnostics[0].line, 2u);
  EXPECT_EQ(result.diagnostics[0].column, 13u);
  EXPECT_EQ(result.diagnostics[0].message.rfind("included file 'nowhere.asl' not found", 0), 0u);
}

TEST_F(Include, an_include_cycle_is_an_error_naming_the_chain) {
  const std::string a = write("a.asl", "a.\n{ include(\"b.asl\") }\n");
  write("b.asl", "b.\n{ include(\"a.asl\") }\n");
  const ParseResult<AgentProgram> result = parse_agent_file(a);
  ASSERT_FALSE(result.ok());
  ASSERT_EQ(result.diagnostics.size(), 1u) << errors(result.diagnostics);
  const Diagnostic& d = result.diagnostics[0];
  EXPECT_EQ(d.file, (dir_ / "b.asl").string());
  EXPECT_EQ(d.line, 2u);
  const std::string chain = a + " -> " + (dir_ / "b.asl").string() + " -> " + a;
  EXPECT_EQ(d.message, "include cycle: " + chain);
  const std::string self = write("self.asl", "{ include(\"self.asl\") }\n");
  EXPECT_FALSE(parse_agent_file(self).ok());
}

TEST_F(Include, errors_in_an_included_file_name_that_file) {
  write("broken.asl", "ok.\n+!g <- a b.\n");
  const std::string main = write("main.asl", "{ include(\"broken.asl\") }\n");
  const ParseResult<AgentProgram> result = parse_agent_file(main);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.diagnostics.at(0).file, (dir_ / "broken.asl").string());
  EXPECT_EQ(result.diagnostics.at(0).line, 2u);
  EXPECT_EQ(result.diagnostics.at(0).column, 10u);
}

TEST_F(Include, an_unreadable_agent_file_is_a_diagnostic) {
  const ParseResult<AgentProgram> result = parse_agent_file((dir_ / "absent.asl").string());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.diagnostics.at(0).line, 0u);
  EXPECT_NE(format_diagnostic(result.diagnostics.at(0)).find("cannot read file"),
            std::string::npos);
}

using Mas2j = FilesFixture;

TEST_F(Mas2j, a_project_with_options_classes_instances_and_source_paths) {
  write("boss.asl", "!start.\n");
  write("src/worker.asl", "+!w.\n");
  write("src/scout.asl", "+!s.\n");
  const std::string path = write("team.mas2j",
                                 "// a team\n"
                                 "MAS team {\n"
                                 "  infrastructure: Centralised\n"
                                 "  environment: my.Env(1, \"a\", [x, 2])\n"
                                 "  executionControl: jason.control.ExecutionControl\n"
                                 "  agents:\n"
                                 "    boss [verbose=2, beliefs=\"b(1)\", events=discard] "
                                 "agentArchClass my.Arch agentClass my.Ag;\n"
                                 "    worker #3;\n"
                                 "    s1 scout.asl at \"host\";\n"
                                 "  classpath: \"lib/x.jar\";\n"
                                 "  aslSourcePath: \"src\";\n"
                                 "}\n");
  const ParseResult<MasProject> result = parse_mas2j_file(path);
  ASSERT_TRUE(result.ok()) << errors(result.diagnostics);
  const MasProject& project = *result.value;
  EXPECT_EQ(project.name, "team");
  EXPECT_EQ(to_string(project.infrastructure), "Centralised");
  EXPECT_EQ(to_string(project.environment), "my.Env(1,\"a\",[x,2])");
  EXPECT_EQ(to_string(project.execution_control), "jason.control.ExecutionControl");
  ASSERT_EQ(project.asl_source_paths.size(), 1u);
  ASSERT_EQ(project.agents.size(), 3u);
  const AgentDecl& boss = project.agents[0];
  EXPECT_EQ(boss.source_file, (dir_ / "boss.asl").string());
  EXPECT_EQ(to_string(boss.options.at("verbose")), "2");
  EXPECT_EQ(boss.options.at("beliefs").string_value(), "b(1)");
  EXPECT_EQ(to_string(boss.options.at("events")), "discard");
  EXPECT_EQ(boss.arch_class, "my.Arch");
  EXPECT_EQ(boss.agent_class, "my.Ag");
  EXPECT_FALSE(boss.numbered);
  EXPECT_EQ(boss.pos.line, 7u);
  EXPECT_EQ(boss.pos.column, 5u);
  const AgentDecl& worker = project.agents[1];
  EXPECT_TRUE(worker.numbered);
  EXPECT_EQ(worker.instances, 3);
  EXPECT_EQ(worker.source_file, (dir_ / "src/worker.asl").string())
      << "found through aslSourcePath";
  EXPECT_EQ(project.agents[2].source_file, (dir_ / "src/scout.asl").string());
}

TEST_F(Mas2j, problems_are_errors_with_positions) {
  struct Case {
    std::string text;
    std::uint32_t line, column;
    std::string message;
  };
  write("a.asl", "");
  const std::vector<Case> cases{
      {"MAS m {\n  agents: a;\n  flavour: vanilla\n}", 3, 3, "unknown section"},
      {"MAS m {\n  agents: a [verbose 2];\n}", 2, 22, "expected '='"},
      {"MAS m {\n  agents: a\n}", 3, 1, "expected ';'"},
      {"MAS m {\n  agents: ghost;\n}", 2, 11, "source file 'ghost.asl' of agent 'ghost' not found"},
      {"MAS m {\n  agents: a; a;\n}", 2, 14, "agent 'a' is declared more than once"},
      {"MAS m {\n  directives: d = x;\n}", 2, 3, "the directives: section is not supported"},
      {"MAS m { agents: a; ", 1, 20, "expected a section"},
      {"mas m {}", 1, 1, "expected 'MAS'"}};
  for (const Case& c : cases) {
    const ParseResult<MasProject> result = parse_mas2j_text(c.text, (dir_ / "p.mas2j").string());
    ASSERT_FALSE(result.ok()) << c.text;
    const Diagnostic& d = result.diagnostics.at(0);
    EXPECT_EQ(d.line, c.line) << c.text << "\n" << format_diagnostic(d);
    EXPECT_EQ(d.column, c.column) << c.text << "\n" << format_diagnostic(d);
    EXPECT_NE(d.message.find(c.message), std::string::npos) << d.message;
  }
}

// ---- teamd check, run as a program ----

int run(const std::string& command) {
  const int status = std::system((command + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

using Check = FilesFixture;

TEST_F(Check, exits_0_when_clean_and_2_on_errors) {
  const std::string good = write("good.asl", "+!g(X) <- .print(Y).\n");  // warnings only
  const std::string bad = write("bad.asl", "+!g <- .print(.\n");
  const std::string project = write("p.mas2j", "MAS p { agents: bad; }");
  EXPECT_EQ(run(std::string(TEAMD_BINARY) + " check " + good), 0);
  EXPECT_EQ(run(std::string(TEAMD_BINARY) + " check " + bad), 2);
  EXPECT_EQ(run(std::string(TEAMD_BINARY) + " check " + good + " " + bad), 2);
  EXPECT_EQ(run(std::string(TEAMD_BINARY) + " check " + project), 2)
      << "agents of a project are checked";
  EXPECT_EQ(run(std::string(TEAMD_BINARY) + " check"), 2);
}

TEST(Conformance, every_program_passes_teamd_check) {
  const fs::path corpus = fs::path(TEAMD_SOURCE_DIR) / ".." / "shared" / "conformance";
  if (!fs::is_directory(corpus)) GTEST_SKIP() << "no conformance corpus at " << corpus;
  int projects = 0;
  for (const auto& entry : fs::recursive_directory_iterator(corpus)) {
    if (entry.path().extension() != ".mas2j") continue;
    ++projects;
    EXPECT_EQ(run(std::string(TEAMD_BINARY) + " check " + entry.path().string()), 0)
        << entry.path();
  }
  EXPECT_GT(projects, 0);
}

}  // namespace
}  // namespace teamd
