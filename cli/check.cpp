// The check command: one pass of the real parser over each file and what it reaches.
#include "check.h"

#include <cstdio>
#include <filesystem>
#include <set>

#include "cli/library_path.h"
#include "mas/project_check.h"
#include "mas/runtime.h"
#include "syntax/parse.h"

namespace teamd {
namespace {

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

struct Tally {
  int errors = 0;
  int warnings = 0;
};

void report(const std::vector<Diagnostic>& diagnostics, Tally& tally) {
  for (const Diagnostic& d : diagnostics) {
    std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
    (d.severity == Diagnostic::Severity::error ? tally.errors : tally.warnings) += 1;
  }
}

void check_agent(const std::string& path, const ParseOptions& options, Tally& tally) {
  report(parse_agent_file(path, options).diagnostics, tally);
}

void check_project(const std::string& path, Tally& tally) {
  const ParseResult<MasProject> project = parse_mas2j_file(path);
  report(project.diagnostics, tally);
  if (!project.value) return;
  report(check_project(*project.value, RuntimeOptions{}.max_agents), tally);
  if (!project.value->environment.is_nil()) {
    std::fprintf(stderr,
                 "%s: warning: environment %s: teamd has no C++ environment of that name (Jason's "
                 "Java classes are not run); agents without a robot act without one\n",
                 path.c_str(),
                 std::string(atom_name(project.value->environment.functor())).c_str());
    ++tally.warnings;
  }
  ParseOptions options;
  options.library_paths = project.value->asl_source_paths;
  for (const std::string& dir : library_paths()) options.library_paths.push_back(dir);
  std::set<std::string> done;  // agents sharing a source file are checked once
  for (const AgentDecl& agent : project.value->agents) {
    if (!done.insert(agent.source_file).second) continue;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(agent.source_file, ec)) continue;  // reported above
    check_agent(agent.source_file, options, tally);
  }
}

}  // namespace

int run_check(const std::vector<std::string>& args) {
  if (args.empty()) {
    std::fputs("usage: teamd check FILE.asl|FILE.mas2j ...\n", stderr);
    return 2;
  }
  Tally tally;
  for (const std::string& file : args) {
    if (ends_with(file, ".mas2j")) {
      check_project(file, tally);
    } else {
      ParseOptions agent_options;
      agent_options.library_paths = library_paths();
      check_agent(file, agent_options, tally);
    }
  }
  if (tally.errors > 0 || tally.warnings > 0)
    std::fprintf(stderr, "teamd check: %d error(s), %d warning(s)\n", tally.errors, tally.warnings);
  return tally.errors > 0 ? 2 : 0;
}

}  // namespace teamd
