// .eval(Result, Formula) (Jason's eval.java): Result = true when Formula has a solution,
// false otherwise; the solution's bindings are not kept.
#include "stdlib/queries/formula.h"
#include "stdlib/queries/queries.h"
#include "stdlib/queries/solution_collector.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

void register_eval(IaRegistry& registry) {
  registry.add(".eval", [](IaCall& call) {
    if (auto error = check_arity(call, "eval", 2, 2)) return std::move(*error);
    if (!is_formula_arg(call, 1))
      return wrong_argument("eval", "second argument must be a logical formula");
    bool holds = false;
    {
      Bindings& env = call.env();
      const Bindings::Mark mark = env.mark();
      Query query(call.query_host(), env, call.raw_arg(1), call.offset());
      holds = query.next();
      if (query.error()) {
        env.undo(mark);
        return jason_exception(query.error()->message);
      }
      env.undo(mark);
    }
    return truth(unify_arg(call, 0, Term::atom(holds ? atoms::true_ : atoms::false_)));
  });
}

}  // namespace teamd::stdlib
