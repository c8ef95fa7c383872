// Agent construction, loading, the inbox, and the services internal actions use.
#include "agent/agent.h"

#include <algorithm>
#include <exception>
#include <filesystem>

#include "agent/reasoning_cycle.h"
#include "logic/unify.h"
#include "program/plan_as_term.h"
#include "terms/rule_term.h"
#include "terms/term_print.h"

namespace teamd {
Term source_self() { return Term::structure(atoms::source, {Term::atom(atoms::self)}); }

Term with_source_self(const Term& literal) {
  if (has_source(literal)) return literal;
  return with_annots(literal, add_annot(literal.annots(), source_self()));
}

Agent::Agent(std::string name, AgentHost& host, const IaRegistry& actions, AgentSettings settings)
    : name_(std::move(name)),
      name_atom_(intern(name_)),
      host_(host),
      actions_(actions),
      settings_(settings) {}

Agent::~Agent() = default;

namespace {

std::string_view agent_path_base(std::string_view path) {
  const std::size_t slash = path.find_last_of("/:");
  return slash == std::string_view::npos ? path : path.substr(slash + 1);
}

// Jason's url(...) of a plan from an included file is that file's path as opened (relative to
// the project, as the agent's own url is): the agent's url folder and the file's path relative
// to the agent file's folder.
std::string included_plan_url(const AgentProgram& program, const std::string& url, AtomId file) {
  const std::string_view path = atom_name(file);
  const std::string_view url_base = agent_path_base(url);
  if (agent_path_base(path) == url_base) return url;
  for (const PlanPtr& other : program.plans) {
    const std::string_view main = atom_name(other->pos.file);
    if (other->pos.file == atoms::nil || agent_path_base(main) != url_base) continue;
    const std::string rel = std::filesystem::path(path)
                                .lexically_relative(std::filesystem::path(main).parent_path())
                                .generic_string();
    if (rel.empty()) break;
    return url.substr(0, url.size() - url_base.size()) + rel;
  }
  return url.substr(0, url.size() - url_base.size()) + std::string(agent_path_base(path));
}

}  // namespace

Expected<std::vector<PlanPtr>> Agent::labelled_plans(const AgentProgram& program,
                                                     const std::string& url) {
  const std::vector<Term> label_annots =
      url.empty()
          ? std::vector<Term>{source_self()}
          : std::vector<Term>{source_self(), Term::structure(atoms::url, {Term::string(url)})};
  PlanLibrary scratch;
  std::vector<PlanPtr> plans(program.plans.size());
  // Labels are generated in Jason's order (program.h, label_order), the plans stay in theirs.
  std::vector<std::size_t> order(program.plans.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (program.label_order.size() == order.size())
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return program.label_order[a] < program.label_order[b];
    });
  for (const std::size_t i : order) {
    const PlanPtr& plan = program.plans[i];
    if (plan->pos.file == atoms::nil && !url.empty()) [[unlikely]] {  // made by a directive: no url
      auto added = scratch.add(plan, false, {source_self()});
      if (!added) return added.error();
      plans[i] = *added;
      continue;
    }
    if (!url.empty() && plan->pos.file != atoms::nil &&
        agent_path_base(atom_name(plan->pos.file)) != agent_path_base(url)) [[unlikely]] {
      const std::vector<Term> included = {
          source_self(),
          Term::structure(atoms::url,
                          {Term::string(included_plan_url(program, url, plan->pos.file))})};
      auto added = scratch.add(plan, false, included);
      if (!added) return added.error();
      plans[i] = *added;
      continue;
    }
    auto added = scratch.add(plan, false, label_annots);
    if (!added) return added.error();
    plans[i] = *added;
  }
  return plans;
}

Expected<bool> Agent::load(const AgentProgram& program, const std::string& url) {
  auto plans = labelled_plans(program, url);
  if (!plans) return plans.error();
  return load(program, url, *plans);
}

Expected<bool> Agent::load(const AgentProgram& program, const std::string& url,
                           const std::vector<PlanPtr>& labelled_plans) {
  (void)url;
  functions_ = program.functions;
  std::vector<Term> initial_events;
  for (const Clause& clause : program.beliefs) {
    if (clause.is_rule() || clause.var_count > 0) {
      Clause rule = clause;
      rule.head = with_source_self(clause.head);
      beliefs_.add_rule(rule);
      continue;
    }
    Term fact = with_source_self(resolve(clause.head, 0, Bindings()));
    if (beliefs_.add(fact, BeliefBase::Where::back)) initial_events.push_back(fact);
  }
  // Jason queues the events of initial beliefs in reverse source order.
  for (auto it = initial_events.rbegin(); it != initial_events.rend(); ++it)
    push_event(Event{Trigger{TriggerOp::add, TriggerType::belief, *it}, nullptr, false});
  for (const PlanPtr& plan : labelled_plans) {
    plans_.add_labelled(plan);
    if (plan->trigger.type == TriggerType::achieve &&
        atom_name(plan->trigger.literal.functor()) == "kqml_received")
      state_.kqml_overridden = true;
  }
  for (const InitialGoal& goal : program.goals) {
    Term literal = with_source_self(resolve(goal.literal, 0, Bindings()));
    add_external_event(Trigger{TriggerOp::add, TriggerType::achieve, literal});
  }
  return true;
}

void Agent::reasoning_cycle() { ReasoningCycle(*this).run_once(); }

std::size_t Agent::run(std::size_t budget) {
  const ArithContextScope arith(this);  // .count and math.random in resolve() see this agent
  std::size_t cycles = 0;
  while (cycles < budget && !stopped_ && has_work()) {
    if (state_.sleeping) ReasoningCycle(*this).check_awaking();
    reasoning_cycle();
    ++cycles;
  }
  if (!state_.sleeping && !stopped_ && !has_work()) ReasoningCycle(*this).check_sleeping();
  state_.cycles_run += cycles;
  return cycles;
}

bool Agent::has_work() {
  return state_.inbox_size.load(std::memory_order_acquire) > 0 || !state_.mailbox.empty() ||
         !state_.events.empty() || !state_.running.empty() || !state_.goal_state_events.empty() ||
         !state_.deferred_messages.empty();
}

bool Agent::post_message(Message message) {
  std::lock_guard lock(state_.inbox_mutex);
  // The mailbox belongs to the agent's thread: the sender counts with queued_messages.
  if (state_.queued_messages.load(std::memory_order_relaxed) >= settings_.max_mailbox) return false;
  state_.queued_messages.fetch_add(1, std::memory_order_relaxed);
  state_.inbox_messages.push_back(std::move(message));
  state_.inbox_size.fetch_add(1, std::memory_order_release);
  return true;
}

void Agent::post_task(std::function<void(Agent&)> task) {
  std::lock_guard lock(state_.inbox_mutex);
  state_.inbox_tasks.push_back(std::move(task));
  state_.inbox_size.fetch_add(1, std::memory_order_release);
}

void Agent::print(std::string_view line) { host_.output(*this, line); }

void Agent::add_external_event(Trigger trigger) {
  push_event(Event{std::move(trigger), nullptr, false});
}

bool Agent::add_belief(const Term& literal, BeliefBase::Where where,
                       const IntentionPtr& intention) {
  if (is_rule_term(literal)) [[unlikely]] {  // +{a :- b}, a told rule: the rule, no event
    // As Jason: at the front of its key for `+` (`+>` at the end), its variables fresh
    // (printed _N, not the sender's names).
    const Term fresh = with_unnamed_vars(literal);
    Clause rule;
    rule.head = with_annots(fresh.arg(0), fresh.annots());
    rule.body = fresh.arg(1);
    rule.var_count = var_span(fresh);
    beliefs_.add_rule(rule, where);
    return false;  // no event: the adding intention goes on
  }
  auto delta = beliefs_.add(literal, where);
  if (!delta) return false;
  push_event(Event{Trigger{TriggerOp::add, TriggerType::belief, *delta}, intention, false});
  if (intention) intention->state = IntentionState::waiting_event;
  return true;
}

bool Agent::remove_belief(const Term& literal, const IntentionPtr& intention) {
  auto removed = beliefs_.remove(literal);
  if (!removed) return false;
  push_event(Event{Trigger{TriggerOp::remove, TriggerType::belief, *removed}, intention, false});
  if (intention) intention->state = IntentionState::waiting_event;
  return true;
}

std::uint64_t Agent::suspend(Intention& intention, IntentionState why, const Term& reason) {
  intention.state = why;
  if (IntendedMeans* top = intention.top();
      plans_.has_goal_state_plans() && top && why != IntentionState::waiting_event) [[unlikely]] {
    if (why == IntentionState::suspended) {
      goal_state(top->trigger, "suspended", reason);
    } else {
      // Jason's reason of a wait: wait(Id)[time(Ms)], the .send, action(Act) ...
      Term what = reason.is_nil() ? wait_reason(intention) : reason;
      if (why == IntentionState::waiting_action && reason.is_nil() && !what.is_nil())
        what = Term::structure(intern("action"), {what});
      goal_state(top->trigger, "waiting", what);
    }
  }
  return ++intention.wait_token;
}

void Agent::resume(std::uint64_t intention_id, std::uint64_t token,
                   std::function<bool(IntendedMeans&)> on_resume) {
  IntentionPtr intention = find_intention(intention_id);
  if (!intention || intention->wait_token != token || intention->state == IntentionState::done ||
      intention->state == IntentionState::running)
    return;
  ++intention->wait_token;
  IntendedMeans* top = intention->top();
  if (!top) return;
  if (on_resume && !on_resume(*top)) {
    intention->state = IntentionState::running;
    fail_step(intention, Failure{intern("ask_failed"), "the answer does not unify", {}});
    return;
  }
  top->advance();
  if (intention->suspended_by_user) {
    intention->state = IntentionState::suspended;
    return;
  }
  if (plans_.has_goal_state_plans()) [[unlikely]]
    goal_state(top->trigger, "executing");
  requeue(intention);
}

void Agent::fail_suspended(std::uint64_t intention_id, std::uint64_t token, Failure failure) {
  IntentionPtr intention = find_intention(intention_id);
  if (!intention || intention->wait_token != token || intention->state == IntentionState::done ||
      intention->state == IntentionState::running)
    return;
  ++intention->wait_token;
  intention->state = IntentionState::running;
  fail_step(intention, std::move(failure));
}

void Agent::requeue(const IntentionPtr& intention) {
  intention->state = IntentionState::running;
  state_.running.push_back(intention);
}

void Agent::fail_step(const IntentionPtr& intention, Failure failure) {
  ReasoningCycle(*this).generate_goal_deletion(intention, std::move(failure));
}

IaResult call_internal_action(Agent& agent, const Term& literal, std::uint32_t offset,
                              Bindings& env, Intention* intention, SourcePos pos) {
  const InternalAction* action = agent.actions().find(literal.functor());
  if (!action) {
    return IaResult::error("The internal action '" + std::string(atom_name(literal.functor())) +
                           "' was not found!");
  }
  IaCall call(agent.action_context(), intention, env, offset, literal, pos);
  try {
    return (*action)(call);
  } catch (const std::exception& e) {
    // As Jason does for an exception that is not a JasonException: report it, and the
    // step fails with error(unknown) (the agent and its other intentions go on).
    agent.print("Error in internal action '" + to_string(literal) + "' (" + to_string(pos) +
                "): " + e.what());
    return IaResult::fail(Failure{intern("unknown"), "", {}});
  }
}

namespace {

// An internal action used as a formula: it runs when the solver asks for its first
// solution (so the bindings it makes are the solver's to undo).
class FormulaAction final : public SolutionSource {
 public:
  FormulaAction(Agent& agent, Term literal, std::uint32_t offset)
      : agent_(agent), literal_(std::move(literal)), offset_(offset) {}

  bool next(Bindings& env) override {
    if (!started_) {
      started_ = true;
      IaResult result =
          call_internal_action(agent_, literal_, offset_, env, agent_.current_intention(), {});
      switch (result.kind()) {
        case IaResult::Kind::succeeded:
          return true;
        case IaResult::Kind::failed:
          return false;
        case IaResult::Kind::solutions:
          inner_ = std::move(result.source());
          break;
        case IaResult::Kind::suspended:
          error_ = Error{to_string(literal_) + " cannot be used in a formula"};
          return false;
      }
    }
    return inner_ && inner_->next(env);
  }
  std::optional<Error> error() const override {
    if (error_) return error_;
    return inner_ ? inner_->error() : std::nullopt;
  }

 private:
  Agent& agent_;
  Term literal_;
  std::uint32_t offset_;
  bool started_ = false;
  std::unique_ptr<SolutionSource> inner_;
  std::optional<Error> error_;
};

}  // namespace

Expected<std::unique_ptr<SolutionSource>> Agent::formula_action(const Term& literal,
                                                                std::uint32_t offset,
                                                                Bindings& env) {
  (void)env;
  if (!actions_.find(literal.functor()))
    return Error{"unknown internal action " + std::string(atom_name(literal.functor()))};
  return std::unique_ptr<SolutionSource>(std::make_unique<FormulaAction>(*this, literal, offset));
}

Expected<double> Agent::count_solutions(const Term& query) {
  Bindings env;
  env.allocate(var_span(query));
  Query q(*this, env, query, 0, settings_.query_limits);
  double n = 0;
  while (q.next()) ++n;
  if (q.error()) return *q.error();
  return n;
}

JavaRandom& Agent::rng() {
  if (!rng_) rng_.emplace(static_cast<std::int64_t>(std::hash<std::string>{}(name_)));
  return *rng_;
}

double Agent::random_unit() { return rng().next_double(); }

}  // namespace teamd
