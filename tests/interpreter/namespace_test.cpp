// Namespaces (Jason's modules): ns::b in terms, files and directives, the unification of
// NS::b and ns::X, the belief base across namespaces, =.. with the namespace.
#include "terms/namespace.h"

#include <gtest/gtest.h>

#include "logic/belief_base.h"
#include "logic/unify.h"
#include "syntax/parse.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

Term term(std::string_view text) {
  auto parsed = parse_term(text);
  EXPECT_TRUE(parsed.ok()) << text;
  return parsed.value ? *parsed.value : Term();
}

AgentProgram program(std::string_view text, const std::string& ns = "") {
  ParseOptions options;
  options.module_namespace = ns;
  auto parsed = parse_agent_text(text, "m.asl", options);
  std::string errors;
  for (const Diagnostic& d : parsed.diagnostics) errors += format_diagnostic(d) + "\n";
  EXPECT_TRUE(parsed.ok()) << errors;
  return parsed.value ? *parsed.value : AgentProgram{};
}

TEST(NamespaceAtoms, a_qualified_functor_knows_its_namespace_and_local_name) {
  const AtomId q = intern("family::brother");
  EXPECT_TRUE(has_namespace(q));
  EXPECT_EQ(atom_name(namespace_of(q)), "family");
  EXPECT_EQ(atom_name(local_name(q)), "brother");
  EXPECT_FALSE(has_namespace(intern("brother")));
  EXPECT_EQ(namespace_of(intern("brother")), atoms::default_ns);
  EXPECT_EQ(qualified(atoms::default_ns, q), intern("brother"));
  EXPECT_EQ(qualified(intern("x"), q), intern("x::brother"));
  EXPECT_FALSE(has_namespace(intern("::")));
}

TEST(NamespaceTerms, parse_and_print_as_jason) {
  EXPECT_EQ(to_string(term("ns::b(1)[a]")), "ns::b(1)[a]");
  EXPECT_EQ(to_string(term("ns::~b")), "ns::~b");
  EXPECT_EQ(to_string(term("NS::b(X)")), "NS::b(X)");
  EXPECT_EQ(to_string(term("ns::X")), "ns::X");
  EXPECT_EQ(to_string(term("default::b")), "b");
  EXPECT_EQ(to_string(term("::b")), "b");  // the default namespace outside a module
  EXPECT_EQ(to_string(term("f(ns::a, [n::b])")), "f(ns::a,[n::b])");
  EXPECT_EQ(to_string(term("this_ns")), "default");
  EXPECT_FALSE(term("ns::b").is_structure());  // an atom: functor "ns::b"
}

TEST(NamespaceUnify, a_variable_namespace_takes_the_literal_namespace) {
  const Term pattern = term("NS::b(X)");  // X slot 0, NS slot 1 (the literal is lowered first)
  Bindings env;
  env.allocate(2);
  ASSERT_TRUE(unify(pattern, 0, term("fam::b(3)"), 2, env));
  EXPECT_EQ(to_string(resolve(pattern, 0, env)), "fam::b(3)");
  EXPECT_EQ(to_string(resolve(Term::var(1, intern("NS")), 0, env)), "fam");
  Bindings env2;
  env2.allocate(2);
  ASSERT_TRUE(unify(pattern, 0, term("b(3)"), 2, env2));
  EXPECT_EQ(to_string(resolve(Term::var(1, intern("NS")), 0, env2)), "default");
  Bindings env3;
  env3.allocate(2);
  EXPECT_FALSE(unify(term("fam::b(X)"), 0, term("other::b(3)"), 2, env3));
  EXPECT_FALSE(unify(term("b(X)"), 0, term("other::b(3)"), 2, env3));
}

TEST(NamespaceUnify, ns_var_takes_the_literal_without_its_namespace_and_a_plain_var_none) {
  Bindings env;
  env.allocate(2);
  ASSERT_TRUE(unify(term("fam::X"), 0, term("fam::b(3)[a]"), 1, env));
  EXPECT_EQ(to_string(resolve(Term::var(0, intern("X")), 0, env)), "b(3)[a]");
  Bindings env2;
  env2.allocate(1);
  EXPECT_FALSE(unify(Term::var(0, intern("X")), 0, term("fam::b"), 1, env2));  // Jason's bind
  EXPECT_TRUE(unify(Term::var(0, intern("X")), 0, term("b"), 1, env2));
}

TEST(NamespaceBeliefs, beliefs_of_namespaces_are_apart_and_listed_in_jason_order) {
  BeliefBase beliefs;
  beliefs.add(term("a::count(1)"));
  beliefs.add(term("b::count(2)"));
  beliefs.add(term("count(3)"));
  EXPECT_EQ(beliefs.candidates(term("count(_)"))->size(), 1u);
  EXPECT_EQ(beliefs.candidates(term("a::count(_)"))->size(), 1u);
  std::vector<std::string> names;
  for (AtomId ns : beliefs.namespaces()) names.emplace_back(atom_name(ns));
  EXPECT_EQ(names, (std::vector<std::string>{"kqml", "b", "a", "default"}));  // Jason's hash order
  const auto all = beliefs.candidates_in_any_namespace(term("count(_)"));
  ASSERT_EQ(all->size(), 3u);
  EXPECT_EQ(to_string((*all)[0]->literal), "b::count(2)");
  EXPECT_TRUE(beliefs.has_namespace(intern("a")));
  EXPECT_FALSE(beliefs.has_namespace(intern("zzz")));
  EXPECT_EQ(beliefs.abolish(term("a::count(_)")).size(), 1u);
  EXPECT_EQ(beliefs.candidates(term("count(_)"))->size(), 1u);
  EXPECT_EQ(beliefs.abolish(term("_::count(_)")).size(), 2u);  // b's and the default one
  EXPECT_EQ(beliefs.size(), 0u);
}

TEST(NamespaceFiles, a_module_puts_its_components_into_its_namespace) {
  const AgentProgram p = program(
      "c(0).\n"
      "r(X) :- c(X) & X = y & .member(X, [z]).\n"
      "!g(this_ns).\n"
      "+!g(X) : c(0) <- +d(f(e)); .print(::c, default::c, k::c); !h; X = m.\n",
      "mod");
  ASSERT_EQ(p.beliefs.size(), 2u);
  EXPECT_EQ(to_string(p.beliefs[0].head), "mod::c(0)");
  EXPECT_EQ(to_string(p.beliefs[1].head), "mod::r(X)");
  EXPECT_EQ(to_string(p.beliefs[1].body), "(mod::c(X) & ((X = y) & .member(X,[z])))");
  ASSERT_EQ(p.goals.size(), 1u);
  EXPECT_EQ(to_string(p.goals[0].literal), "mod::g(mod)");
  ASSERT_EQ(p.plans.size(), 1u);
  EXPECT_EQ(to_string(p.plans[0]->trigger.literal), "mod::g(X)");
  EXPECT_EQ(to_string(p.plans[0]->context), "mod::c(0)");
  const Body& body = *p.plans[0]->body;
  ASSERT_EQ(body.size(), 4u);
  EXPECT_EQ(to_string(body[0].term), "mod::d(f(e))");
  EXPECT_EQ(to_string(body[1].term), ".print(mod::c,c,k::c)");
  EXPECT_EQ(to_string(body[2].term), "mod::h");
  EXPECT_EQ(to_string(body[3].term), "(X = m)");
}

TEST(NamespaceFiles, begin_end_blocks_and_local_namespaces) {
  const AgentProgram p = program(
      "{ namespace(priv, local) }\n"
      "a.\n"
      "priv::s(1).\n"
      "{ begin namespace(pub) }\n"
      "b. +!g <- ::x; priv::y.\n"
      "{ end }\n"
      "{ begin namespace(other, local) } c. { end }\n"
      "source(1). tell.\n");
  ASSERT_EQ(p.beliefs.size(), 6u);
  EXPECT_EQ(to_string(p.beliefs[0].head), "a");
  const std::string local = to_string(p.beliefs[1].head);
  EXPECT_EQ(local.substr(0, 1), "#");
  EXPECT_NE(local.find("priv::s(1)"), std::string::npos) << local;
  EXPECT_EQ(to_string(p.beliefs[2].head), "pub::b");
  EXPECT_EQ(to_string(p.plans[0]->trigger.literal), "pub::g");
  EXPECT_EQ(to_string((*p.plans[0]->body)[0].term), "pub::x");
  EXPECT_EQ(to_string((*p.plans[0]->body)[1].term), local.substr(0, local.find("::")) + "::y");
  EXPECT_NE(to_string(p.beliefs[3].head).find("other::c"), std::string::npos);
  EXPECT_EQ(to_string(p.beliefs[3].head).substr(0, 1), "#");
  EXPECT_EQ(to_string(p.beliefs[4].head), "source(1)");  // Jason's keywords
  EXPECT_EQ(to_string(p.beliefs[5].head), "tell");
}

TEST(NamespaceUniv, the_first_element_is_the_namespace) {
  Bindings env;
  env.allocate(1);
  EXPECT_EQ(to_string(in_namespace(term("ns"), term("b(1)[x]"))), "ns::b(1)[x]");
  EXPECT_EQ(to_string(literal_namespace(term("ns::b(1)"))), "ns");
  EXPECT_EQ(to_string(literal_namespace(term("b(1)"))), "default");
  EXPECT_EQ(
      to_string(normalise_ns_term(Term::structure(atoms::ns_functor, {term("n"), term("b")}))),
      "n::b");
}

}  // namespace
}  // namespace teamd
