// The belief base: facts and rules indexed by functor, arity and strong negation, in
// Jason's order (initial beliefs in source order, `+b` at the front, `+>b` at the back).
// Adding a belief that exists merges annotations; removing annotations removes a belief
// left without a source. Not thread-safe: owned by one agent.
// A key with many beliefs is also indexed by its first argument (built on the first
// look-up, addition or removal with a bound first argument, then kept up to date): these
// see only the beliefs whose first argument may match, still in Jason's order.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "program/program.h"
#include "terms/term.h"

namespace teamd {

struct Belief {
  Term literal;  // with annotations; a rule's head
  Term body;     // atom `true` for facts
  std::uint32_t var_count = 0;
  bool is_rule() const { return !(body.is_atom() && body.atom_id() == atoms::true_); }
};

using BeliefPtr = std::shared_ptr<const Belief>;
// A stable view of one key's beliefs: queries iterate it while the base may change.
using BeliefSnapshot = std::shared_ptr<const std::vector<BeliefPtr>>;

class BeliefBase {
 public:
  enum class Where { front, back };

  // Beliefs and rules whose head has the literal's functor, arity and negation.
  BeliefSnapshot candidates(const Term& literal) const;
  // The same, narrowed to those whose first argument may unify with `first_arg` (the
  // literal's first argument as bound; null or a variable: no narrowing).
  BeliefSnapshot candidates(const Term& literal, const Term* first_arg) const;

  // Adds a literal, merging annotations into an existing equal belief when its arguments
  // are ground (with free variables it is always a new belief, as in Jason). Returns the
  // literal with the annotations that were new, or nothing when nothing changed.
  std::optional<Term> add(const Term& literal, Where where = Where::front);
  // A rule: after the others of its key (a program's, in source order), or before them
  // (a rule added by `+R` at run time, as Jason's `+`).
  void add_rule(const Clause& rule, Where where = Where::back);

  // Removes `literal`'s annotations from the first belief it matches (by unification;
  // its annotations must be a subset). A belief left without a source is deleted.
  // Returns the belief as removed (with the removed annotations), or nothing.
  std::optional<Term> remove(const Term& literal);
  // Deletes every belief (not rule) that unifies with `pattern`; returns them.
  std::vector<Term> abolish(const Term& pattern);

  // Namespaces (Jason's modules): the beliefs and rules of `local` (a literal of the
  // default namespace) in every namespace, or every one for a variable; for NS::b with NS
  // still free. Namespace by namespace, in the order of namespaces().
  // `only`: that namespace alone (ns::X, every belief of ns).
  BeliefSnapshot candidates_in_any_namespace(const Term& local, AtomId only = atoms::nil) const;
  // `default` and every namespace a belief or rule was put in, in the order Jason's
  // belief base lists them (see java_hash_order).
  std::vector<AtomId> namespaces() const;
  bool has_namespace(AtomId ns) const;
  // Properties of namespaces (.namespace_set_prop): set replaces; get gives null if none.
  void set_namespace_prop(AtomId ns, AtomId key, Term value);
  const Term* namespace_prop(AtomId ns, AtomId key) const;
  std::vector<AtomId> namespace_prop_keys(AtomId ns) const;

  // Every belief and rule, key by key, for listing and .findall over everything.
  std::vector<BeliefPtr> all() const;
  std::size_t size() const { return size_; }

 private:
  struct Key {
    AtomId functor;
    std::uint32_t arity;
    bool negated;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return (std::size_t{k.functor} << 17) ^ (std::size_t{k.arity} << 1) ^ k.negated;
    }
  };
  static Key key_of(const Term& literal) {
    return {literal.functor(), static_cast<std::uint32_t>(literal.arity()), literal.negated()};
  }
  using Beliefs = std::shared_ptr<std::vector<BeliefPtr>>;
  struct Entry {
    Beliefs all;
    // First-argument index: beliefs by a hash of their first argument, each bucket in
    // the order of `all`. Only when every first argument can be hashed (no variable).
    mutable std::unordered_map<std::uint64_t, Beliefs> by_first;
    mutable bool indexed = false;
    // Beliefs and rules whose first argument cannot be hashed: while any, no index.
    std::size_t unhashable = 0;
    // Whole-value index of the beliefs (not rules), for find_equal: built once a look-up
    // would scan value_index_threshold beliefs (b(0, I) shares one first argument), then
    // kept up to date.
    mutable std::unordered_multimap<std::size_t, BeliefPtr> by_value;
    mutable bool value_indexed = false;
  };
  static constexpr std::size_t value_index_threshold = 32;
  // The key's vector, copied first when a query still holds a snapshot of it.
  std::vector<BeliefPtr>& writable(Entry& entry);
  Entry& entry(const Key& key);
  bool build_first_index(const Entry& entry) const;
  // The key's beliefs that may unify with a literal whose first argument is `first_arg`
  // (null or a variable: all of them), in Jason's order.
  BeliefSnapshot matching(const Entry& entry, const Term* first_arg) const;
  // The key's belief (not rule) equal to `literal` but for annotations, or null.
  BeliefPtr find_equal(const Entry& entry, const Term& literal) const;
  // Replaces or deletes one belief of the key, in `all` and in the index.
  void replace(Entry& entry, const BeliefPtr& old_belief, BeliefPtr new_belief);
  void erase(Entry& entry, const BeliefPtr& belief);
  // Keeps the first-argument index in step with a change of `all`.
  void index_insert(Entry& entry, const BeliefPtr& belief, bool front);
  void index_replace(Entry& entry, const BeliefPtr& old_belief, const BeliefPtr& new_belief);
  void index_erase(Entry& entry, const BeliefPtr& belief);
  // The same for the whole-value index.
  static std::size_t literal_hash(const Term& literal);
  void value_insert(const Entry& entry, const BeliefPtr& belief);
  void value_erase(const Entry& entry, const BeliefPtr& belief);

  std::unordered_map<Key, Entry, KeyHash> index_;
  std::size_t size_ = 0;
  // `kqml` holds Jason's kqml rules (teamd's KQML handling is built in): listed as Jason does.
  std::vector<AtomId> namespaces_{atoms::default_ns, atoms::kqml};
  struct NamespaceProp {
    AtomId ns;
    AtomId key;
    Term value;
  };
  std::vector<NamespaceProp> namespace_props_;
};

// True when a literal's annotations hold a source(...) term.
bool has_source(const Term& literal);

}  // namespace teamd
