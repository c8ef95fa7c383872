// The collections family (.set.*, .queue.*, .map.*) through the real agent: each row runs a
// plan body and compares what it prints; the expected texts are Jason 3.3.2's
// (tests/jason/collections has the whole program with Jason's output).
#include "stdlib_fixture_test.h"

namespace teamd::testing {
namespace {

TEST(StdlibCollections, a_set_is_sorted_without_duplicates_and_changed_in_place) {
  EXPECT_EQ(
      mismatched_cases({
          {R"(.set.create(S); .print(S))", {"{}"}},
          {R"(.set.add_all(S, [5, b, p(2), a, "s", 1.5, a]); .print(S))",
           {R"({1.5,5,"s",a,b,p(2)})"}},
          {R"(.set.add(S, b); .set.union(S, [a, 1]); .length(S, N); .print(S, N))", {"{1,a,b}3"}},
          {R"(.set.add_all(S, [1, a, b]); .set.difference(S, [1, a]); .print(S))", {"{b}"}},
          {R"(.set.add_all(S, [1, a, b]); .set.intersection(S, [b, z, 1]); .print(S))", {"{1,b}"}},
          {R"(.set.add_all(S, [1, a]); .set.remove(S, a); .set.to_list(S, L); .print(L))", {"[1]"}},
          {R"(.set.add(S, x); X = S; .set.add(X, w); .print(S))", {"{w,x}"}},
          {R"(.set.add(S, x); .set.copy(S, C); .set.clear(S); .print(S, C))", {"{}{x}"}},
          {R"(.set.add(S, x); .type(S, T); .print(T))", {"set"}},
          {R"(.set.add_all(S, [c, a]); .findall(X, .member(X, S), L); .print(L))", {"[a,c]"}},
          {R"(.set.add(S, a); if (.member(a, S)) { .print(in) }; if (not .member(b, S)) { .print(out) })",
           {"in", "out"}},
          {R"(.set.add_all(S, [a, b]); .set.add_all(T, [b, a]); if (S == T & S = T) { .print(same) })",
           {"same"}},
          {R"(.set.create(a))", {"error ia_failed: "}},
          {R"(.set.add_all(S, [a]); N = .length(S) + 1; .print(N))", {"2"}},
      }),
      "");
}

TEST(StdlibCollections, queues_are_fifo_or_by_priority_in_javas_heap_order) {
  EXPECT_EQ(
      mismatched_cases({
          {R"(.queue.create(Q); .queue.add(Q, a); .queue.add_all(Q, [b, c]); .print(Q))",
           {"[a, b, c]"}},
          {R"(.queue.create(Q); .queue.add_all(Q, [a, b]); .queue.head(Q, H); .queue.remove(Q, R); .print(H, R, Q))",
           {"aa[b]"}},
          {R"(.queue.create(Q); if (.queue.remove(Q, _)) { .print(yes) } else { .print(empty) })",
           {"empty"}},
          {R"(.queue.create(Q, priority); .queue.add(Q, d); .queue.add(Q, c); .queue.add_all(Q, [b, d, a, s(3, x), s(1, y), 7]); .print(Q))",
           {"[7, a, c, b, d, s(3,x), s(1,y), d]"}},
          {R"(.queue.create(Q, priority); .queue.add_all(Q, [c, 7, a, b]); .queue.remove(Q, X); .queue.remove(Q, Y); .print(X, Y, Q))",
           {"7a[b, c]"}},
          {R"(.queue.create(Q); .queue.add_all(Q, [a]); .queue.to_list(Q, L); .type(Q, T); .length(Q, N); .print(L, T, N))",
           {"[a]queue1"}},
          {R"(.queue.add(Q, a))", {"error unknown: "}},
      }),
      "");
}

TEST(StdlibCollections, maps_keep_keys_sorted_and_backtrack_over_keys_and_values) {
  EXPECT_EQ(
      mismatched_cases({
          {R"(.map.put(M, a, 10); .map.put(M, b, ok); .map.put(M, a, 20); .print(M))",
           {"{a->20,b->ok}"}},
          {R"(.map.put(M, b, 1); .map.put(M, a, 2); .findall(K, .map.key(M, K), Ks); .findall(V, .map.value(M, V), Vs); .print(Ks, Vs))",
           {"[a,b][2,1]"}},
          {R"(.map.put(M, a, 1); .map.get(M, a, V); .map.get(M, c, D, 0); .print(V, D))", {"10"}},
          {R"(.map.put(M, a, 1); .map.get(M, c, _))", {"error ia_failed: "}},
          {R"(.map.put(M, a, 1); .map.remove(M, a, V); .length(M, N); .print(V, N))", {"10"}},
          {R"(.map.put(M, a, 1); .map.copy(M, C); .map.clear(M); .type(C, T); .print(M, C, T))",
           {"{}{a->1}map"}},
          {R"(.map.put(M, a, 1); if (.member(_, M)) { .print(member) } else { .print(none) })",
           {"none"}},
      }),
      "");
}

}  // namespace
}  // namespace teamd::testing
