// .include(File[, NS]) (Jason's include.java): loads an .asl file into the running agent,
// its beliefs, rules, plans and goals in namespace NS (an atom; a free variable gets a
// fresh namespace nsN; none: the default one, or the module's the call is written in).
// A relative name is read from the project's folder; only files inside it are read.
#include <filesystem>

#include "agent/action_context.h"
#include "agent/own_source.h"
#include "stdlib/namespaces/namespaces.h"
#include "stdlib/support/ia_support.h"
#include "syntax/lower.h"
#include "syntax/parse.h"

namespace teamd::stdlib {
namespace {

namespace fs = std::filesystem;

IaResult include(IaCall& call) {
  if (auto error = check_arity(call, "include", 1, 2)) return std::move(*error);
  const Term file = arg_value(call, 0);
  if (!file.is_string()) return wrong_argument("include", "first argument must be a string.");
  Term ns = call.arity() > 1 ? arg_value(call, 1) : Term::atom(atoms::default_ns);
  if (!ns.is_atom() && !ns.is_var())
    return wrong_argument("include",
                          "second argument (the namespace) must be an atom or a variable.");
  const bool fresh = ns.is_var();
  if (fresh) ns = Term::atom(intern("ns" + std::to_string(syntax::next_namespace_id())));
  ActionContext& agent = call.agent();
  const std::string project = agent.project_folder();
  const fs::path folder = project.empty() ? fs::current_path() : fs::path(project);
  fs::path path(std::string(file.string_value()));
  if (path.is_relative()) path = folder / path;
  ParseOptions options;
  options.warn_singletons = false;
  options.allowed_roots = {folder.string()};
  if (ns.atom_id() != atoms::default_ns)
    options.module_namespace = std::string(atom_name(ns.atom_id()));
  auto parsed = parse_agent_file(path.lexically_normal().string(), options);
  if (!parsed.ok()) {
    std::string text;
    for (const Diagnostic& d : parsed.diagnostics) text += (text.empty() ? "" : "\n") + d.message;
    return jason_exception("as2j: error including \"" + std::string(file.string_value()) +
                           "\": " + text);
  }
  const AgentProgram& program = *parsed.value;
  for (const Clause& clause : program.beliefs) {
    if (clause.is_rule() || clause.var_count > 0) {
      Clause rule = clause;
      rule.head = with_source_self(clause.head);
      agent.beliefs().add_rule(rule);
    } else {
      agent.add_belief(with_source_self(clause.head), BeliefBase::Where::back, nullptr);
    }
  }
  const std::vector<Term> annots = {
      Term::structure(atoms::source, {Term::atom(atoms::self)}),
      Term::structure(atoms::url, {Term::string("file:" + path.string())})};
  for (const PlanPtr& plan : program.plans)
    if (auto added = agent.plans().add(plan, false, annots); !added)
      return jason_exception(added.error().message);
  for (const InitialGoal& goal : program.goals)
    agent.add_external_event(
        Trigger{TriggerOp::add, TriggerType::achieve, with_source_self(goal.literal)});
  return truth(!fresh || unify_arg(call, 1, ns));
}

}  // namespace

void register_include(IaRegistry& registry) { registry.add(".include", include); }

}  // namespace teamd::stdlib
