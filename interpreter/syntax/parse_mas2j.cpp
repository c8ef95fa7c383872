// .mas2j projects: the grammar's tree lowered to a MasProject, with each agent's source
// file resolved against the project directory and then the aslSourcePath entries.
#include <filesystem>
#include <set>

#include "syntax/grammar_entry.h"
#include "syntax/lower.h"
#include "syntax/mas2j_options.h"
#include "syntax/parse.h"
#include "syntax/prescan.h"
#include "syntax/source_file.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

namespace fs = std::filesystem;

std::string normal(const fs::path& path) { return path.lexically_normal().string(); }

// Finds `file` (relative to the project directory, then each source path).
bool resolve_source(const std::string& file, const fs::path& project_dir,
                    const std::vector<std::string>& source_paths, std::string& resolved,
                    std::string& searched) {
  std::vector<fs::path> candidates;
  if (fs::path(file).is_absolute()) {
    candidates.emplace_back(file);
  } else {
    candidates.push_back(project_dir / file);
    for (const std::string& dir : source_paths) candidates.push_back(fs::path(dir) / file);
  }
  for (const fs::path& candidate : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) {
      resolved = normal(candidate);
      return true;
    }
    searched += (searched.empty() ? "" : ", ") + normal(candidate);
  }
  resolved = normal(candidates.front());
  return false;
}

void lower_project(const syntax::ast::Mas& mas, const syntax::SourceText& source,
                   MasProject& project, std::vector<Diagnostic>& diagnostics) {
  syntax::Lowering lower(source, diagnostics);
  syntax::VarScope scope;
  const fs::path project_dir = fs::path(source.file()).parent_path();
  project.name = mas.name;
  project.file = source.file();
  std::set<std::string> seen_sections;
  for (const syntax::ast::MasSection& section : mas.sections) {
    if (!seen_sections.insert(section.key).second)
      lower.error(syntax::ast::offset_of(section),
                  "section '" + section.key + "' is given more than once");
    if (section.key == "infrastructure") {
      project.infrastructure = lower.term(section.value, scope);
    } else if (section.key == "environment") {
      project.environment = lower.term(section.value, scope);
    } else if (section.key == "executionControl") {
      project.execution_control = lower.term(section.value, scope);
    } else if (section.key == "aslSourcePath") {
      for (const syntax::ast::Node& dir : section.value.args)
        project.asl_source_paths.push_back(normal(project_dir / dir.text));
    }  // classpath: Java class paths mean nothing to teamd
  }
  std::set<std::string> names;
  for (const syntax::ast::MasAgent& agent : mas.agents) {
    AgentDecl decl;
    decl.name = agent.name;
    decl.pos = lower.pos(syntax::ast::offset_of(agent));
    decl.instances = agent.instances;
    decl.numbered = agent.numbered;
    if (!names.insert(agent.name).second)
      lower.error(syntax::ast::offset_of(agent),
                  "agent '" + agent.name + "' is declared more than once");
    if (agent.numbered && agent.instances < 1)
      lower.error(syntax::ast::offset_of(agent), "the number of instances (#N) must be at least 1");
    for (const syntax::ast::MasOption& option : agent.options) {
      const Term& value = decl.options[option.key] = lower.term(option.value, scope);
      if (std::string w = syntax::agent_option_warning(option.key, value); !w.empty())
        lower.warning(syntax::ast::offset_of(option.value), "agent " + agent.name + ": " + w);
    }
    for (const syntax::ast::MasOption& setting : agent.settings) {
      const Term value = lower.term(setting.value, scope);
      if (setting.key == "agentArchClass")
        decl.arch_class = to_string(value);
      else if (setting.key == "agentClass")
        decl.agent_class = to_string(value);
      else
        decl.options[setting.key] = value;  // beliefBaseClass, at
    }
    std::string file = agent.file ? *agent.file : agent.name;
    if (fs::path(file).extension().empty()) file += ".asl";
    std::string searched;
    if (!resolve_source(file, project_dir, project.asl_source_paths, decl.source_file, searched))
      lower.error(syntax::ast::offset_of(agent), "source file '" + file + "' of agent '" +
                                                     agent.name + "' not found (searched " +
                                                     searched + ")");
    project.agents.push_back(std::move(decl));
  }
}

}  // namespace

ParseResult<MasProject> parse_mas2j_text(std::string_view text, const std::string& file_name) {
  ParseResult<MasProject> result;
  syntax::SourceText source(text, file_name);
  try {
    const syntax::ScanResult scan = syntax::prescan(text, 64);
    if (scan.problem) {
      result.diagnostics.push_back(source.error(scan.problem->offset, scan.problem->message));
      return result;
    }
    syntax::Arena arena;
    syntax::ast::Mas mas;
    syntax::SyntaxError error;
    if (!syntax::parse_mas_syntax(text, arena, mas, error)) {
      result.diagnostics.push_back(source.error(error.offset, error.message));
      return result;
    }
    MasProject project;
    lower_project(mas, source, project, result.diagnostics);
    result.value = std::move(project);
  } catch (const std::exception& e) {
    result.diagnostics.push_back(
        source.error(0, std::string("internal error while parsing: ") + e.what()));
  }
  return result;
}

ParseResult<MasProject> parse_mas2j_file(const std::string& path) {
  std::string text;
  std::string problem;
  if (!syntax::read_source_file(path, text, problem)) {
    ParseResult<MasProject> result;
    result.diagnostics.push_back(syntax::file_error(path, "cannot read file: " + problem));
    return result;
  }
  return parse_mas2j_text(text, path);
}

}  // namespace teamd
