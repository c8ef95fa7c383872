// The public parsing API: .asl agent files, .mas2j projects, and terms, formulas and
// plans given as strings at run time. Results are values; nothing throws.
//
// Errors and warnings come back as Diagnostics (`file:line:column: error: message`, the
// source line, a caret). A result is ok() when it has a value and no error.
//
// Braced plan terms in a program, `.add_plan({ @l +!g : c <- b })`, `{+!g}` and `{ a; b }`,
// lower to plan, trigger and body terms (terms/plan_term.h) in the variables of the
// enclosing plan: they unify by structure and take the bindings of those variables.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "program/mas_project.h"
#include "program/program.h"
#include "syntax/diagnostics.h"

namespace teamd {

template <class T>
struct ParseResult {
  std::optional<T> value;
  std::vector<Diagnostic> diagnostics;
  bool ok() const { return value.has_value() && !has_errors(diagnostics); }
};

struct ParseOptions {
  // Searched for include("file") after the including file's directory.
  std::vector<std::string> library_paths;
  // Deepest bracket nesting, and deepest term tree, accepted (keeps recursion bounded).
  std::size_t max_nesting = 2000;
  // Warn about named variables that occur once in a plan or rule.
  bool warn_singletons = true;
  // When not empty, every file read (the agent file and its includes) must resolve, symbolic
  // links followed, inside one of these folders; any other is refused unread (.create_agent).
  std::vector<std::string> allowed_roots;
  // The namespace the file's components go into (Jason's include(F, ns) and .include/2);
  // empty for the default namespace.
  std::string module_namespace;
};

// Whether `path` resolves (symbolic links followed) inside one of `roots`.
bool path_inside(const std::string& path, const std::vector<std::string>& roots);

// An agent file with its includes expanded in place. A missing include is an error.
ParseResult<AgentProgram> parse_agent_file(const std::string& path,
                                           const ParseOptions& options = {});
ParseResult<AgentProgram> parse_agent_text(std::string_view text, const std::string& file_name,
                                           const ParseOptions& options = {});

// A project file; each agent's source is resolved against the project's directory, then
// its aslSourcePath entries (an agent file that cannot be found is an error).
ParseResult<MasProject> parse_mas2j_file(const std::string& path);
ParseResult<MasProject> parse_mas2j_text(std::string_view text, const std::string& file_name);

// One term (as for .term2string, message contents, beliefs= options); variables are
// numbered 0..n-1 in order of appearance.
ParseResult<Term> parse_term(std::string_view text);
// A logical formula (a context or condition): a literal, relation or not/&/| of them.
ParseResult<Term> parse_formula(std::string_view text);
// A plan (optional label, trigger, context, body, optional final '.'), as in tellHow
// and .add_plan strings; or a trigger alone.
ParseResult<PlanPtr> parse_plan(std::string_view text, const std::string& file_name = "");

}  // namespace teamd
