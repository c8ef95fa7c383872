// The public parsing API for agents, terms and plans: reading files, the pre-scan, the
// grammar, lowering, and the include directive (relative to the including file, then the
// library paths; cycles and missing files are errors).
#include "syntax/parse.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <utility>

#include "syntax/goal_patterns.h"
#include "syntax/grammar_entry.h"
#include "syntax/large_stack.h"
#include "syntax/lower.h"
#include "syntax/prescan.h"
#include "syntax/source_file.h"
#include "terms/term_print.h"

namespace teamd {
namespace syntax {
namespace {

namespace fs = std::filesystem;

// Runs `work` (which must not throw) on a large stack when the text is deep or long
// enough for X3's recursion, or the lowering and destruction of long chains, to matter.
void run_parse(std::string_view text, std::size_t depth, const std::function<void()>& work) {
  constexpr std::size_t large_stack = std::size_t{512} << 20;  // reserved; used lazily
  if (depth > 48 || text.size() > (std::size_t{32} << 10)) {
    run_with_large_stack(work, large_stack);
  } else {
    work();
  }
}

// Catches what the grammar or lowering might throw (std::bad_alloc) into a diagnostic.
void guarded(const SourceText& source, std::vector<Diagnostic>& diagnostics,
             const std::function<void()>& work) {
  try {
    work();
  } catch (const std::exception& e) {
    diagnostics.push_back(
        source.error(0, std::string("internal error while parsing: ") + e.what()));
  }
}

class AgentLoader {
 public:
  AgentLoader(const ParseOptions& options, AgentProgram& program,
              std::vector<Diagnostic>& diagnostics)
      : options_(options), program_(program), diagnostics_(diagnostics) {}

  void load_file(const std::string& path, const SourceText* from, std::uint32_t at,
                 AtomId ns = atoms::default_ns);
  void load_text(std::string_view text, const std::string& file, AtomId ns = atoms::default_ns);

 private:
  void lower_component(const ast::Component& component, Lowering& lower, const SourceText& source);
  void directive(const ast::Directive& directive, Lowering& lower, const SourceText& source);
  void include(const ast::Node& literal, Lowering& lower, const SourceText& source);
  void namespace_directive(const ast::Directive& directive, Lowering& lower);
  void register_function(const ast::Node& literal, Lowering& lower);
  void end_block(const ast::Directive& directive, Lowering& lower);

 public:
  // Jason labels plans (p__N) in the order it makes them: a goal-pattern block's own plans
  // when read, the plans its directive adds at its { end }. The rank of each plan in that order.
  std::vector<std::uint32_t> take_label_order() { return std::move(ranks_); }

 private:
  // An open { begin D } ... { end }: a namespace, or a goal pattern with where its block's
  // components start.
  struct OpenBlock {
    Term directive;  // nil for a namespace
    std::size_t plans_at = 0;
    std::size_t beliefs_at = 0;
    std::size_t goals_at = 0;
    std::uint32_t at = 0;
  };

  const ParseOptions& options_;
  AgentProgram& program_;
  std::vector<Diagnostic>& diagnostics_;
  std::vector<std::string> chain_;        // canonical paths of the files being loaded
  std::vector<std::string> chain_names_;  // the same, as written
  std::vector<OpenBlock> blocks_;         // innermost last
  std::vector<std::uint32_t> ranks_;      // parallel to program_.plans
  std::uint32_t next_rank_ = 0;
  std::size_t file_blocks_ = 0;  // blocks_ open before the file being read
};

void AgentLoader::load_file(const std::string& path, const SourceText* from, std::uint32_t at,
                            AtomId ns) {
  const std::string canonical = canonical_path(path);
  for (std::size_t i = 0; i < chain_.size(); ++i) {
    if (chain_[i] != canonical) continue;
    std::string cycle;
    for (std::size_t k = i; k < chain_names_.size(); ++k) cycle += chain_names_[k] + " -> ";
    cycle += path;
    diagnostics_.push_back(from->error(at, "include cycle: " + cycle));
    return;
  }
  if (!options_.allowed_roots.empty() && !path_inside(path, options_.allowed_roots)) {
    // Refused unread: nothing of a file outside the allowed folders reaches any message.
    const std::string why =
        "'" + path + "': it is outside the project folder and the library paths";
    diagnostics_.push_back(from ? from->error(at, "cannot include " + why)
                                : file_error(path, "cannot read " + why));
    return;
  }
  std::string text;
  std::string problem;
  if (!read_source_file(path, text, problem)) {
    diagnostics_.push_back(
        from ? from->error(at, "cannot read included file '" + path + "': " + problem)
             : file_error(path, "cannot read file: " + problem));
    return;
  }
  program_.files.push_back(path);
  chain_.push_back(canonical);
  chain_names_.push_back(path);
  load_text(text, path, ns);
  chain_.pop_back();
  chain_names_.pop_back();
}

void AgentLoader::load_text(std::string_view text, const std::string& file, AtomId ns) {
  SourceText source(text, file);
  const ScanResult scan = prescan(text, options_.max_nesting);
  if (scan.problem) {
    diagnostics_.push_back(source.error(scan.problem->offset, scan.problem->message));
    return;
  }
  run_parse(text, scan.max_depth, [&] {
    guarded(source, diagnostics_, [&] {
      Lowering lower(source, diagnostics_);
      lower.set_namespace(ns);
      for (const AgentProgram::Function& f : program_.functions)
        lower.add_function(f.name, f.arity);
      const std::function<void(ast::Component &&)> sink = [&](ast::Component&& component) {
        lower_component(component, lower, source);
      };
      Arena arena;
      ast::Agent unused;
      SyntaxError error;
      const std::size_t open = blocks_.size();
      const std::size_t outer_blocks = std::exchange(file_blocks_, open);
      if (!parse_agent_syntax(text, arena, unused, error,
                              static_cast<std::uint32_t>(options_.max_nesting), &sink))
        diagnostics_.push_back(source.error(error.offset, error.message));
      for (; blocks_.size() > open;
           blocks_.pop_back())  // Jason's parser wants the { end } in the same file
        if (!blocks_.back().directive.is_nil())
          lower.error(blocks_.back().at,
                      "{ begin " + to_string(blocks_.back().directive) + " } has no { end }");
      file_blocks_ = outer_blocks;
    });
  });
}

// Called by the grammar for each component as soon as it is parsed (includes are
// therefore loaded in place, in source order).
void AgentLoader::lower_component(const ast::Component& component, Lowering& lower,
                                  const SourceText& source) {
  if (const auto* clause = std::get_if<ast::Clause>(&component)) {
    program_.beliefs.push_back(lower.clause(*clause));
  } else if (const auto* goal = std::get_if<ast::Goal>(&component)) {
    program_.goals.push_back(lower.goal(*goal));
  } else if (const auto* plan = std::get_if<ast::Plan>(&component)) {
    program_.plans.push_back(lower.plan(*plan, options_.warn_singletons));
    ranks_.push_back(next_rank_++);
  } else {
    directive(std::get<ast::Directive>(component), lower, source);
  }
}

// { include("file.asl"[, ns]) }, { namespace(ns[, local|global]) },
// { begin namespace(ns[, local|global]) } ... { end } and Jason's goal patterns
// { begin dg(g) } ... { end } (syntax/goal_patterns.h): the directives teamd runs.
void AgentLoader::directive(const ast::Directive& directive, Lowering& lower,
                            const SourceText& source) {
  const ast::Node& literal = directive.literal;
  const std::uint32_t at = ast::offset_of(literal);
  if (directive.block == 'e') {
    end_block(directive, lower);
    return;
  }
  if (literal.text == "namespace") {
    if (directive.block == 'b') blocks_.push_back(OpenBlock{Term(), 0, 0, 0, at});
    namespace_directive(directive, lower);
    return;
  }
  if (directive.block == 'b') {
    if (!is_goal_pattern(literal.text) || literal.has_ns) {
      lower.error(at, "unsupported block directive '" + std::string(literal.text) +
                          "' (Jason's are namespace, dg, bdg, ebdg, bc, smc, rc, omc, mg and sga; "
                          "any other is a Java class of the project's)");
      return;
    }
    VarScope scope;
    blocks_.push_back(OpenBlock{lower.term(literal, scope), program_.plans.size(),
                                program_.beliefs.size(), program_.goals.size(), at});
    return;
  }
  if (literal.text == "register_function") {
    register_function(literal, lower);
    return;
  }
  if (literal.text != "include") {
    lower.error(at, "unsupported directive '" + std::string(literal.text) +
                        "' (only include, namespace and register_function are supported)");
    return;
  }
  include(literal, lower, source);
}

// { end }: closes the innermost block of this file; a goal pattern's block becomes the
// plans its directive makes of it.
void AgentLoader::end_block(const ast::Directive& directive, Lowering& lower) {
  const std::uint32_t at = ast::offset_of(directive);
  if (blocks_.size() <= file_blocks_) {
    lower.error(at, "{ end } without a { begin ... }");
    return;
  }
  OpenBlock block = std::move(blocks_.back());
  blocks_.pop_back();
  if (block.directive.is_nil()) {
    lower.end_namespace();  // false only when its { begin } was refused (already reported)
    return;
  }
  if (program_.beliefs.size() > block.beliefs_at || program_.goals.size() > block.goals_at)
    lower.warning(block.at, "the beliefs and initial goals inside { begin " +
                                to_string(block.directive) +
                                " } are left out, as Jason leaves them out");
  program_.beliefs.resize(block.beliefs_at);
  program_.goals.resize(block.goals_at);
  const std::vector<PlanPtr> inner(
      program_.plans.begin() + static_cast<std::ptrdiff_t>(block.plans_at), program_.plans.end());
  const std::vector<std::uint32_t> inner_ranks(
      ranks_.begin() + static_cast<std::ptrdiff_t>(block.plans_at), ranks_.end());
  program_.plans.resize(block.plans_at);
  ranks_.resize(block.plans_at);
  auto expansion = expand_goal_pattern(block.directive, inner);
  if (!expansion) {
    lower.error(block.at, expansion.error().message);
    return;
  }
  std::size_t next_inner = 0;
  for (PatternPlan& made : expansion->plans) {
    program_.plans.push_back(std::move(made.plan));
    ranks_.push_back(made.from_block && next_inner < inner_ranks.size() ? inner_ranks[next_inner++]
                                                                        : next_rank_++);
  }
  for (Clause& belief : expansion->beliefs) {
    belief.pos = lower.pos(block.at);
    program_.beliefs.push_back(std::move(belief));
  }
}

// namespace(ns, local) makes ns, in this file, a name of its own that no other file sees
// (#Nns, as Jason names it); global makes it shared again. With begin, the components up
// to { end } are in ns.
void AgentLoader::namespace_directive(const ast::Directive& directive, Lowering& lower) {
  const ast::Node& literal = directive.literal;
  const std::uint32_t at = ast::offset_of(literal);
  const auto arg = literal.args.begin();
  if (literal.args.empty() || literal.args.size() > 2 || arg->kind != ast::NodeKind::literal ||
      !arg->args.empty() || arg->has_ns) {
    lower.error(
        at,
        "namespace expects an atom and optionally local or global: { begin namespace(ns, local) }");
    return;
  }
  AtomId ns = intern(arg->text);
  if (literal.args.size() == 2) {
    const ast::Node& type = literal.args.back();
    if (type.kind != ast::NodeKind::literal || (type.text != "local" && type.text != "global")) {
      lower.error(ast::offset_of(type), "the second argument of namespace must be local or global");
      return;
    }
    if (type.text == "local") {
      ns = lower.declare_local(ns);
    } else {
      lower.declare_global(ns);
    }
  }
  if (directive.block == 'b') lower.begin_namespace(ns);
}

void AgentLoader::include(const ast::Node& literal, Lowering& lower, const SourceText& source) {
  const std::uint32_t at = ast::offset_of(literal);
  if (literal.args.empty() || literal.args.size() > 2 ||
      literal.args.front().kind != ast::NodeKind::string) {
    lower.error(
        at, "include expects a string and optionally a namespace: { include(\"file.asl\", ns) }");
    return;
  }
  // The including file's namespace, or the one given (a variable: a fresh one, nsN).
  AtomId ns = lower.current_namespace();
  if (literal.args.size() == 2) {
    const ast::Node& given = literal.args.back();
    if (given.kind == ast::NodeKind::var && !given.has_ns) {
      ns = intern("ns" + std::to_string(next_namespace_id()));
    } else if (given.kind == ast::NodeKind::literal && given.args.empty() && !given.has_ns &&
               !given.negated && !given.has_annots) {
      ns = intern(given.text);
    } else {
      lower.error(ast::offset_of(given), "the namespace of include must be an atom or a variable");
      return;
    }
  }
  const std::string name(literal.args.front().text);
  std::vector<fs::path> candidates;
  const fs::path written(name);
  constexpr std::string_view jason_jar = "$jasonJar/";
  if (name.rfind(jason_jar, 0) == 0) {
    // A file of Jason's jar (its test library, e.g. $jasonJar/test/jason/inc/test_assert.asl):
    // that path in teamd's library folders, else the file's name beside the including file
    // and in those folders (where a copy of the file is found unchanged).
    const fs::path inside(name.substr(jason_jar.size()));
    for (const std::string& dir : options_.library_paths)
      candidates.push_back(fs::path(dir) / inside);
    candidates.push_back(fs::path(source.file()).parent_path() / inside.filename());
    for (const std::string& dir : options_.library_paths)
      candidates.push_back(fs::path(dir) / inside.filename());
  } else if (written.is_absolute()) {
    candidates.push_back(written);
  } else {
    candidates.push_back(fs::path(source.file()).parent_path() / written);
    for (const std::string& dir : options_.library_paths)
      candidates.push_back(fs::path(dir) / written);
  }
  for (const fs::path& candidate : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) {
      const std::size_t known = program_.functions.size();
      load_file(candidate.lexically_normal().string(), &source, at, ns);
      // Functions the included file registered are the agent's: known here from now on.
      for (std::size_t i = known; i < program_.functions.size(); ++i)
        lower.add_function(program_.functions[i].name, program_.functions[i].arity);
      return;
    }
  }
  std::string searched;
  for (const fs::path& candidate : candidates)
    searched += (searched.empty() ? "" : ", ") + candidate.lexically_normal().string();
  lower.error(ast::offset_of(literal.args.front()),
              "included file '" + name + "' not found (searched " + searched + ")");
}

AtomId module_namespace(const ParseOptions& options) {
  return options.module_namespace.empty() ? atoms::default_ns : intern(options.module_namespace);
}

// { register_function("name", Arity, "rule") }: Jason's RuleToFunction. The one-argument
// form names a Java class, which teamd cannot load.
void AgentLoader::register_function(const ast::Node& literal, Lowering& lower) {
  const std::uint32_t at = ast::offset_of(literal);
  const auto& args = literal.args;
  if (args.size() == 1) {
    lower.error(at,
                "register_function of a Java class is not supported: register a rule, "
                "{ register_function(\"name\", Arity, \"rule\") }");
    return;
  }
  auto it = args.begin();
  const ast::Node& name = *it;
  const ast::Node& arity = *++it;
  const ast::Node& rule = *++it;
  if (args.size() != 3 || name.kind != ast::NodeKind::string ||
      arity.kind != ast::NodeKind::number || rule.kind != ast::NodeKind::string ||
      arity.number < 0) {
    lower.error(at,
                "register_function expects a name, an arity and a rule: "
                "{ register_function(\"name\", Arity, \"rule\") }");
    return;
  }
  // Jason's FunctionRegister.checkFunctionName: a warning, and the function is not registered.
  const std::string fname(name.text);
  if (fname.find('.') == std::string::npos || fname.front() == '.') {
    lower.warning(at, "The function " + fname + " was not registered! " +
                          (fname.front() == '.' ? "An user function name can not start with '.'."
                                                : "A function must have a '.' in its name."));
    return;
  }
  const AtomId id = intern(name.text);
  const auto n = static_cast<std::uint32_t>(arity.number);
  // One function per name (Jason's map): a second registration replaces the first.
  auto& functions = program_.functions;
  functions.erase(std::remove_if(functions.begin(), functions.end(),
                                 [&](const AgentProgram::Function& f) { return f.name == id; }),
                  functions.end());
  functions.push_back(AgentProgram::Function{id, n, intern(rule.text)});
  lower.add_function(id, n);
}

template <class T, class Parse>
ParseResult<T> parse_string(std::string_view text, const std::string& file, Parse parse) {
  ParseResult<T> result;
  SourceText source(text, file);
  const ScanResult scan = prescan(text, ParseOptions{}.max_nesting);
  if (scan.problem) {
    result.diagnostics.push_back(source.error(scan.problem->offset, scan.problem->message));
    return result;
  }
  run_parse(text, scan.max_depth,
            [&] { guarded(source, result.diagnostics, [&] { parse(source, result); }); });
  return result;
}

}  // namespace
}  // namespace syntax

bool path_inside(const std::string& path, const std::vector<std::string>& roots) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path wanted = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) return false;
  for (const std::string& root_text : roots) {
    std::error_code root_ec;
    const fs::path root = fs::weakly_canonical(fs::absolute(root_text, root_ec), root_ec);
    if (root_ec || root.empty()) continue;
    auto r = root.begin(), w = wanted.begin();
    bool inside = true;
    for (; r != root.end() && !r->empty(); ++r, ++w) {
      if (w == wanted.end() || *r != *w) {
        inside = false;
        break;
      }
    }
    if (inside) return true;
  }
  return false;
}

ParseResult<AgentProgram> parse_agent_file(const std::string& path, const ParseOptions& options) {
  ParseResult<AgentProgram> result;
  AgentProgram program;
  syntax::AgentLoader loader(options, program, result.diagnostics);
  loader.load_file(path, nullptr, 0, syntax::module_namespace(options));
  program.label_order = loader.take_label_order();
  if (!program.files.empty()) result.value = std::move(program);
  return result;
}

ParseResult<AgentProgram> parse_agent_text(std::string_view text, const std::string& file_name,
                                           const ParseOptions& options) {
  ParseResult<AgentProgram> result;
  AgentProgram program;
  if (!file_name.empty()) program.files.push_back(file_name);
  syntax::AgentLoader loader(options, program, result.diagnostics);
  loader.load_text(text, file_name, syntax::module_namespace(options));
  program.label_order = loader.take_label_order();
  result.value = std::move(program);
  return result;
}

ParseResult<Term> parse_term(std::string_view text) {
  return syntax::parse_string<Term>(
      text, "", [&](const syntax::SourceText& source, ParseResult<Term>& result) {
        syntax::Arena arena;
        syntax::ast::Node node;
        syntax::SyntaxError error;
        if (!syntax::parse_term_syntax(text, arena, node, error, ParseOptions{}.max_nesting)) {
          result.diagnostics.push_back(source.error(error.offset, error.message));
          return;
        }
        syntax::Lowering lower(source, result.diagnostics);
        syntax::VarScope scope;
        result.value = lower.term(node, scope);
      });
}

ParseResult<Term> parse_formula(std::string_view text) {
  ParseResult<Term> result = parse_term(text);
  if (!result.value) return result;
  const Term& t = *result.value;
  const bool formula = t.is_literal() || t.is_var() ||
                       (t.is_expr() && (is_relational(t.op()) || is_logical(t.op())));
  if (!formula) {
    syntax::SourceText source(text, "");
    result.diagnostics.push_back(
        source.error(0, "expected a logical formula (a literal, a relation, or not/&/| of them)"));
    result.value.reset();
  }
  return result;
}

ParseResult<PlanPtr> parse_plan(std::string_view text, const std::string& file_name) {
  return syntax::parse_string<PlanPtr>(
      text, file_name, [&](const syntax::SourceText& source, ParseResult<PlanPtr>& result) {
        syntax::Arena arena;
        syntax::ast::Plan plan;
        syntax::SyntaxError error;
        if (!syntax::parse_plan_syntax(text, arena, plan, error, ParseOptions{}.max_nesting)) {
          result.diagnostics.push_back(source.error(error.offset, error.message));
          return;
        }
        syntax::Lowering lower(source, result.diagnostics);
        result.value = lower.plan(plan, false);
      });
}

}  // namespace teamd
