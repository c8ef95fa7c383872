// bound_size: an explicit stack (terms built one level per goal can be a million deep).
#include "logic/term_size.h"

#include <boost/container/small_vector.hpp>
#include <utility>

namespace teamd {

std::uint64_t bound_size(const Term& t, std::uint32_t offset, const Bindings& env,
                         std::uint64_t limit) {
  std::uint64_t total = 0;
  boost::container::small_vector<std::pair<const Term*, std::uint32_t>, 32> todo;
  todo.emplace_back(&t, offset);
  while (!todo.empty() && total <= limit) {
    auto [term, at] = todo.back();
    todo.pop_back();
    const Bindings::Deref d = env.deref(*term, at);
    const Term& u = *d.term;
    if (u.is_plain() || u.is_var() || u.is_atom() || u.is_number() || u.is_string()) {
      total += u.size();
      continue;
    }
    total += 1;
    switch (u.kind()) {
      case TermKind::structure:
        for (const Term& a : u.args()) todo.emplace_back(&a, d.offset);
        if (!u.annots().is_nil()) todo.emplace_back(&u.annots(), d.offset);
        break;
      case TermKind::cons:
        todo.emplace_back(&u.head(), d.offset);
        todo.emplace_back(&u.tail(), d.offset);
        break;
      case TermKind::expr:
        for (const Term& o : u.operands()) todo.emplace_back(&o, d.offset);
        break;
      default:
        break;
    }
  }
  return total;
}

}  // namespace teamd
