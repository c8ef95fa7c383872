// .queue.create .queue.add .queue.add_all .queue.head .queue.remove .queue.clear .queue.copy
// .queue.to_list (Jason's jason/stdlib/queue): a first-in first-out queue, or with
// `.queue.create(Q, priority)` one that gives its least element first (Jason's order of
// terms). Only create makes a queue: the others need one (else an error, Jason's
// NullPointerException); head and remove fail on an empty queue.
#include "stdlib/collections/collections.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {

namespace {

using QueueStep = IaResult (*)(IaCall& call, Collection& queue);

void add_queue_action(IaRegistry& registry, std::string_view name, std::size_t arity,
                      QueueStep step) {
  std::string full = ".queue.";
  full += name;
  registry.add(full, [name, arity, step](IaCall& call) {
    if (auto error = check_arity(call, name, arity, arity)) return std::move(*error);
    auto queue = collection_arg(call, CollectionKind::queue, false);
    if (!queue) return java_exception();
    return step(call, collection_of(*queue));
  });
}

}  // namespace

void register_queue_actions(IaRegistry& registry) {
  registry.add(".queue.create", [](IaCall& call) {
    if (auto error = check_arity(call, "create", 1, 2)) return std::move(*error);
    if (!arg_value(call, 0).is_var()) return IaResult::fail();
    const bool priority = call.arity() == 2 && plain_text(arg_value(call, 1)) == "priority";
    return truth(unify_arg(
        call, 0,
        make_collection(priority ? CollectionKind::priority_queue : CollectionKind::queue)));
  });
  add_queue_action(registry, "add", 2, [](IaCall& call, Collection& queue) {
    queue.add(arg_value(call, 1));
    return IaResult::success();
  });
  add_queue_action(registry, "add_all", 2, [](IaCall& call, Collection& queue) {
    const Term list = arg_value(call, 1);
    if (!list.is_list()) return java_exception();
    for (const Term& t : list_items(list)) queue.add(t);
    return IaResult::success();
  });
  add_queue_action(registry, "head", 2, [](IaCall& call, Collection& queue) {
    auto head = queue.head();
    return truth(head && unify_arg(call, 1, *head));
  });
  add_queue_action(registry, "remove", 2, [](IaCall& call, Collection& queue) {
    auto head = queue.poll();
    return truth(head && unify_arg(call, 1, *head));
  });
  add_queue_action(registry, "clear", 1, [](IaCall&, Collection& queue) {
    queue.clear();
    return IaResult::success();
  });
  add_queue_action(registry, "copy", 2, [](IaCall& call, Collection& queue) {
    return truth(unify_arg(call, 1, queue.copy()));
  });
  add_queue_action(registry, "to_list", 2, [](IaCall& call, Collection& queue) {
    return truth(unify_arg(call, 1, Term::list(queue.items())));
  });
}

}  // namespace teamd::stdlib
