// Evaluation of arithmetic expressions and of Jason's math.* and list functions.
#include "logic/arith.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "terms/collection.h"
#include "terms/term_print.h"

namespace teamd {
namespace {

thread_local ArithContext* thread_context = nullptr;

double fallback_random() {
  thread_local std::mt19937_64 rng{std::random_device{}()};
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

Error not_a_number(const Term& t) { return Error{"arithmetic on a non-number: " + to_string(t)}; }

// The numbers of a list (Jason's list functions skip the elements that are not numbers;
// `all_numbers` is cleared when there is one, for math.median, which fails then).
Expected<std::vector<double>> number_list(const Term& t, std::uint32_t offset, const Bindings& env,
                                          std::string_view name, bool* all_numbers = nullptr) {
  std::vector<double> out;
  auto c = env.deref(t, offset);
  if (!c.term->is_cons() && !c.term->is_nil())
    return Error{std::string(name) + " is not implemented for type '" +
                 to_string(resolve(t, offset, env)) + "'."};
  for (; c.term->is_cons(); c = env.deref(c.term->tail(), c.offset)) {
    auto d = env.deref(c.term->head(), c.offset);
    if (d.term->is_number()) {
      out.push_back(d.term->number_value());
    } else if (all_numbers) {
      *all_numbers = false;
    }
  }
  if (!c.term->is_nil()) return Error{"expected a list, got " + to_string(*c.term)};
  return out;
}

bool is_list_arg(const Term& t, std::uint32_t offset, const Bindings& env) {
  const Term& d = *env.deref(t, offset).term;
  return d.is_cons() || d.is_nil();
}

// Java's (int) cast of a double: truncates toward zero, saturates, NaN becomes 0.
std::int32_t java_int(double v) {
  if (std::isnan(v)) return 0;
  if (v >= static_cast<double>(std::numeric_limits<std::int32_t>::max()))
    return std::numeric_limits<std::int32_t>::max();
  if (v <= static_cast<double>(std::numeric_limits<std::int32_t>::min()))
    return std::numeric_limits<std::int32_t>::min();
  return static_cast<std::int32_t>(v);
}

class Evaluator {
 public:
  Evaluator(const Bindings& env, ArithContext* context) : env_(env), context_(context) {}

  Expected<double> eval(const Term& t_in, std::uint32_t offset_in, int depth = 0) {
    if (depth > 10000) return Error{"arithmetic expression nested too deeply"};
    auto [t, offset] = env_.deref(t_in, offset_in);
    if (t->is_number()) return t->number_value();
    if (t->is_var()) return Error{"unbound variable " + to_string(*t) + " in arithmetic"};
    if (!t->is_expr() || !is_arithmetic(t->op())) return not_a_number(*t);
    const Term expr = *t;
    const auto ops = expr.operands();
    if (expr.op() == Op::call) return call(expr, offset, depth);
    auto x = eval(ops[0], offset, depth + 1);
    if (!x) return x;
    if (expr.op() == Op::neg) return -*x;
    auto y = eval(ops[1], offset, depth + 1);
    if (!y) return y;
    const double a = *x, b = *y;
    switch (expr.op()) {
      case Op::add:
        return a + b;
      case Op::sub:
        return a - b;
      case Op::mul:
        return a * b;
      case Op::div:
        return a / b;
      case Op::pow:
        return std::pow(a, b);
      case Op::int_div: {
        // Jason: (int) x / (int) y, Java's saturating double-to-int cast and int division.
        const std::int32_t la = java_int(a), lb = java_int(b);
        if (lb == 0) return Error{"division by zero in div"};
        if (la == std::numeric_limits<std::int32_t>::min() && lb == -1)
          return static_cast<double>(la);
        return static_cast<double>(la / lb);
      }
      // Jason: Java's double remainder (sign of the dividend, 7.5 mod 2 is 1.5, x mod 0 is NaN).
      case Op::mod:
        return std::fmod(a, b);
      default:
        return not_a_number(expr);
    }
  }

 private:
  Expected<double> call(const Term& expr, std::uint32_t offset, int depth) {
    const std::string_view name = atom_name(expr.function());
    const auto ops = expr.operands();
    auto arg = [&](std::size_t i) { return eval(ops[i], offset, depth + 1); };
    auto unary = [&](double (*f)(double)) -> Expected<double> {
      auto x = arg(0);
      if (!x) return x;
      return f(*x);
    };
    if (name == "math.abs") return unary([](double v) { return std::fabs(v); });
    if (name == "math.sqrt") return unary([](double v) { return std::sqrt(v); });
    if (name == "math.floor") return unary([](double v) { return std::floor(v); });
    if (name == "math.ceil") return unary([](double v) { return std::ceil(v); });
    if (name == "math.round") return unary([](double v) { return std::floor(v + 0.5); });
    if (name == "math.log") return unary([](double v) { return std::log(v); });
    if (name == "math.exp") return unary([](double v) { return std::exp(v); });
    if (name == "math.sin") return unary([](double v) { return std::sin(v); });
    if (name == "math.cos") return unary([](double v) { return std::cos(v); });
    if (name == "math.tan") return unary([](double v) { return std::tan(v); });
    if (name == "math.asin") return unary([](double v) { return std::asin(v); });
    if (name == "math.acos") return unary([](double v) { return std::acos(v); });
    if (name == "math.atan") return unary([](double v) { return std::atan(v); });
    if (name == "math.e") return std::exp(1.0);
    if (name == "math.pi") return M_PI;
    if ((name == "math.max" || name == "math.min") &&
        (ops.size() == 1 || is_list_arg(ops[0], offset, env_))) {
      // The list form (Jason takes it whenever the first argument is a list), starting from
      // Double.MIN_VALUE / MAX_VALUE: [] gives 4.9E-324 / 1.79E308.
      auto list = number_list(ops[0], offset, env_, name);
      if (!list) return list.error();
      const bool max = name == "math.max";
      double best =
          max ? std::numeric_limits<double>::denorm_min() : std::numeric_limits<double>::max();
      for (double v : *list) best = max ? (v > best ? v : best) : (v < best ? v : best);
      return best;
    }
    if (name == "math.max" || name == "math.min" || name == "math.pow") {
      auto x = arg(0);
      if (!x) return x;
      auto y = arg(1);
      if (!y) return y;
      if (name == "math.pow") return std::pow(*x, *y);
      return name == "math.max" ? std::max(*x, *y) : std::min(*x, *y);
    }
    if (name == "system.time")
      return static_cast<double>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                     std::chrono::system_clock::now().time_since_epoch())
                                     .count());
    if (!context_) context_ = thread_context;  // only functions that need the agent look
    if (name == "math.random") {
      const double r = context_ ? context_->random_unit() : fallback_random();
      if (ops.empty()) return r;
      auto x = arg(0);
      if (!x) return x;
      return r * *x;
    }
    if (name == "math.sum" || name == "math.average" || name == "math.mean" ||
        name == "math.median" || name == "math.std_dev") {
      bool all_numbers = true;
      auto list = number_list(ops[0], offset, env_, name, &all_numbers);
      if (!list) return list.error();
      if (name == "math.median" && !all_numbers)
        return Error{std::string(name) + " needs '" + to_string(resolve(ops[0], offset, env_)) +
                     "' made of numeric elements."};
      if (list->empty() && (name == "math.mean" || name == "math.median"))
        return Error{std::string(name) + " could not define a median for the empty set '" +
                     to_string(resolve(ops[0], offset, env_)) + "'."};
      return statistic(name, *list);
    }
    if (name == ".length") return length(ops[0], offset);
    if (name == ".count") {
      if (!context_) return Error{".count needs an agent"};
      return context_->count_solutions(resolve(ops[0], offset, env_));
    }
    if (context_) {
      std::vector<Term> args;
      args.reserve(ops.size());
      for (const Term& op : ops) args.push_back(resolve(op, offset, env_));
      return context_->user_function(expr.function(), args);
    }
    return Error{"unknown arithmetic function " + std::string(name)};
  }

  // As Jason's: average and std_dev of no numbers are NaN (0/0), std_dev divides by n - 1.
  static Expected<double> statistic(std::string_view name, std::vector<double>& xs) {
    const double sum = std::accumulate(xs.begin(), xs.end(), 0.0);
    if (name == "math.sum") return sum;
    const double n = static_cast<double>(xs.size());
    const double mean = sum / n;
    if (name == "math.average" || name == "math.mean") return mean;
    if (name == "math.median") {
      std::sort(xs.begin(), xs.end());
      const std::size_t k = xs.size();
      return k % 2 ? xs[k / 2] : (xs[k / 2 - 1] + xs[k / 2]) / 2;
    }
    double sq = 0;
    for (double x : xs) sq += (x - mean) * (x - mean);
    return std::sqrt(sq / (n - 1));
  }

  Expected<double> length(const Term& t, std::uint32_t offset) {
    auto d = env_.deref(t, offset);
    if (d.term->is_string()) return static_cast<double>(d.term->string_value().size());
    if (d.term->is_object()) return static_cast<double>(collection_of(*d.term).size());
    double n = 0;
    auto c = d;
    for (; c.term->is_cons(); c = env_.deref(c.term->tail(), c.offset)) ++n;
    if (!c.term->is_nil()) return Error{".length of a non-list: " + to_string(*d.term)};
    return n;
  }

  const Bindings& env_;
  ArithContext* context_;
};

}  // namespace

namespace {

// `N + 1` and the like, with both operands numbers once dereferenced: the common case in
// plan bodies, computed without the general evaluator's error plumbing.
bool simple_binary(const Term& t, std::uint32_t offset, const Bindings& env, double& out) {
  if (!t.is_expr()) return false;
  const Op op = t.op();
  if (op != Op::add && op != Op::sub && op != Op::mul) return false;
  const auto ops = t.operands();
  if (ops.size() != 2) return false;
  const Term& x = *env.deref(ops[0], offset).term;
  if (!x.is_number()) return false;
  const Term& y = *env.deref(ops[1], offset).term;
  if (!y.is_number()) return false;
  const double a = x.number_value(), b = y.number_value();
  out = op == Op::add ? a + b : (op == Op::sub ? a - b : a * b);
  return true;
}

}  // namespace

ArithContextScope::ArithContextScope(ArithContext* context) : previous_(thread_context) {
  thread_context = context;
}
ArithContextScope::~ArithContextScope() { thread_context = previous_; }

Expected<double> evaluate(const Term& t, std::uint32_t offset, const Bindings& env,
                          ArithContext* context) {
  if (double value; simple_binary(t, offset, env, value)) return value;
  return Evaluator(env, context).eval(t, offset);
}

}  // namespace teamd
