// check_project: one pass over the declarations; names are expanded only once the total
// is known to be within the budget.
#include "mas/project_check.h"

#include <fstream>
#include <string>
#include <unordered_map>

#include "terms/atom.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

std::string line_of_file(const std::string& file, std::uint32_t line) {
  std::ifstream in(file);
  std::string text;
  for (std::uint32_t i = 0; i < line && std::getline(in, text); ++i) {
  }
  return text;
}

Diagnostic at(const MasProject& project, const SourcePos& pos, Diagnostic::Severity severity,
              std::string message) {
  Diagnostic d;
  d.severity = severity;
  d.file = pos.file != atoms::nil ? std::string(atom_name(pos.file)) : project.file;
  d.line = pos.line;
  d.column = pos.column;
  d.message = std::move(message);
  if (d.line > 0) d.source_line = line_of_file(d.file, d.line);
  return d;
}

}  // namespace

std::vector<Diagnostic> check_project(const MasProject& project, std::size_t max_agents) {
  std::vector<Diagnostic> out;
  // MQTT(...): a MAS on several hosts (docs/distributed.md, cli/distributed.cpp).
  if (!project.infrastructure.is_nil() &&
      atom_name(project.infrastructure.functor()) != "Centralised" &&
      atom_name(project.infrastructure.functor()) != "MQTT") {
    out.push_back(at(project, SourcePos{}, Diagnostic::Severity::warning,
                     "infrastructure " + to_string(project.infrastructure) +
                         " is not supported: teamd runs every MAS in one process (Centralised)"));
  }
  std::size_t total = 0;
  for (const AgentDecl& decl : project.agents) {
    total += decl.instances > 0 ? static_cast<std::size_t>(decl.instances) : 0;
    if (total > max_agents) {
      out.push_back(at(project, decl.pos, Diagnostic::Severity::error,
                       "agent " + decl.name + ": the MAS would have more than " +
                           std::to_string(max_agents) + " agents (" + std::to_string(total) +
                           " declared so far; --max-agents)"));
      return out;
    }
  }
  std::unordered_map<std::string, const AgentDecl*> names;
  for (const AgentDecl& decl : project.agents) {
    const int count = decl.numbered ? decl.instances : 1;
    for (int i = 1; i <= count; ++i) {
      const std::string name = decl.numbered ? decl.name + std::to_string(i) : decl.name;
      auto [it, fresh] = names.emplace(name, &decl);
      if (fresh) continue;
      const AgentDecl& first = *it->second;
      out.push_back(at(
          project, decl.pos, Diagnostic::Severity::error,
          "agent name " + name + " is declared twice (" +
              (first.numbered ? first.name + " #" + std::to_string(first.instances) + " makes it, "
                              : std::string()) +
              "first at line " + std::to_string(first.pos.line) + ")"));
      return out;
    }
  }
  return out;
}

}  // namespace teamd
