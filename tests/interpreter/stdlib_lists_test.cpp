// The lists family through the real agent: each row runs a plan body and compares what
// it prints (failures print "error <id>: <message>").
#include "stdlib_fixture_test.h"

namespace teamd::testing {
namespace {

TEST(StdlibLists, member_and_nth_backtrack_over_matching_elements) {
  EXPECT_EQ(
      mismatched_cases({
          {R"(.member(X, [a,b,c]); .print(X))", {"a"}},
          {R"(.findall(X, .member(X, [a,b,c]), L); .print(L))", {"[a,b,c]"}},
          {R"(.findall(X, .member(f(X), [f(1),g(2),f(3)]), L); .print(L))", {"[1,3]"}},
          {R"(.member(d, [a,b]))", {"error ia_failed: "}},
          {R"(.member(b[x], [b[x,y]]); .print(subset))", {"subset"}},
          {R"(.member(b[x,y], [b[x]]))", {"error ia_failed: "}},
          {R"(.member(a, b))",
           {"error wrong_arguments: Wrong argument for internal action 'member': second argument "
            "must be a list or a set"}},
          {R"(.nth(1, [a,b,c], X); .print(X))", {"b"}},
          {R"(.nth(0, "hey", X); .print(X))", {"h"}},
          {R"(.findall(I, .nth(I, [a,b,a], a), L); .print(L))", {"[0,2]"}},
          {R"(.nth(10, [a,b], X))", {"error internal_action: nth: index 10 is out of bounds (2)"}},
          {R"(.member(X, [a,b], c))",
           {"error wrong_arguments: The internal action 'member' has not received the required "
            "number of "
            "argument(s). 2 arguments are expected."}},
      }),
      "");
}

TEST(StdlibLists, concat_delete_and_reverse_on_lists_and_strings) {
  EXPECT_EQ(mismatched_cases({
                {R"(.concat([a], [b,c], [d], L); .print(L))", {"[a,b,c,d]"}},
                {R"(.concat("ab", c, 1, S); .print(S))", {"abc1"}},
                {R"(.concat([a], [b], [a,b]); .print(ok))", {"ok"}},
                {R"(.concat([a], b, L))",
                 {"error wrong_arguments: Wrong argument for internal action 'concat': arg[1] is "
                  "not a list"}},
                {R"(.delete(b, [a,b,c,b], L); .print(L))", {"[a,c]"}},
                {R"(.delete(1, [a,b,c], L); .print(L))", {"[a,c]"}},
                {R"(.delete(0, 2, [a,b,c], L); .print(L))", {"[c]"}},
                {R"(.delete("b", "abcb", S); .print(S))", {"ac"}},
                {R"(.delete(1, "abc", S); .print(S))", {"ac"}},
                {R"(.delete(f(X), [f(1),f(2),f(1)], L); .print(L, X))", {"[f(2)]X<no-value>"}},
                {R"(.reverse([a,b,c], L); .print(L))", {"[c,b,a]"}},
                {R"(.reverse("abc", S); .print(S))", {"cba"}},
            }),
            "");
}

TEST(StdlibLists, sort_min_and_max_use_jasons_standard_order) {
  EXPECT_EQ(
      mismatched_cases({
          {R"(.sort([C,b(4),A,4,b(1,1),"x",[],[c],[a],[b,c],[a,b],~a(3),a(e,f),b,a(3),b(3),a(10)[30],a(10)[5],a,a(d,e)], L); .print(L))",
           {R"([4,"x",[],[a],[a,b],[b,c],[c],a,a(3),a(10)[5],a(10)[30],a(d,e),a(e,f),~a(3),b,b(1,1),b(3),b(4),A,C])"}},
          {R"(.sort([b,[1,1,1],c,10,g,casa,f(10),5,[3,10],f(4),[3,4]], L); .print(L))",
           {"[5,10,[1,1,1],[3,4],[3,10],b,c,casa,f(4),f(10),g]"}},
          {R"(.sort([b,a,b], L); .print(L))", {"[a,b,b]"}},
          {R"(.sort(a, L))",
           {"error wrong_arguments: Wrong argument for internal action 'sort': first argument must "
            "be a list"}},
          {R"(.max([1,3,2], M); .min([c,a,b], N); .print(M, N))", {"3a"}},
          {R"(.max([f(1),"s",3], M); .print(M))", {"f(1)"}},
          {R"(.min([], M))", {"error ia_failed: "}},
          {R"(.max(X, .member(X, [2,7,4]), M); .print(M))", {"7"}},
      }),
      "");
}

TEST(StdlibLists, set_operations_give_sorted_lists_without_duplicates) {
  EXPECT_EQ(mismatched_cases({
                {R"(.union([c,a], [b,a], L); .print(L))", {"[a,b,c]"}},
                {R"(.intersection([a,b,c,b], [c,b,d], L); .print(L))", {"[b,c]"}},
                {R"(.difference([c,a,b,a], [b], L); .print(L))", {"[a,c]"}},
                {R"(.union(a, [b], L))",
                 {"error wrong_arguments: Wrong argument for internal action 'union': first "
                  "argument 'a'is not a list."}},
            }),
            "");
}

TEST(StdlibLists, sublist_prefix_and_suffix_enumerate_in_jasons_order) {
  EXPECT_EQ(mismatched_cases({
                {R"(.findall(S, .sublist(S, [a,b,c]), L); .print(L))",
                 {"[[a,b,c],[a,b],[a],[b,c],[b],[c],[]]"}},
                {R"(.sublist([b,c], [a,b,c]); .print(yes))", {"yes"}},
                {R"(.findall(P, .prefix(P, [a,b]), L); .print(L))", {"[[a,b],[a],[]]"}},
                {R"(.findall(S, .suffix(S, [a,b]), L); .print(L))", {"[[a,b],[b],[]]"}},
                {R"(.findall(P, .prefix(P, "ab"), L); .print(L))", {R"(["ab","a",""])"}},
                {R"(.findall(S, .suffix(S, "ab"), L); .print(L))", {R"(["ab","b",""])"}},
            }),
            "");
}

TEST(StdlibLists, range_backtracks_in_findall_and_for) {
  EXPECT_EQ(mismatched_cases({
                {R"(.findall(I, .range(I, 1, 5), L); .print(L))", {"[1,2,3,4,5]"}},
                {R"(.findall(I, .range(I, 5, 1, -2), L); .print(L))", {"[5,3,1]"}},
                {R"(for (.range(I, 1, 3)) { .print(I) })", {"1", "2", "3"}},
                {R"(.range(3, 1, 5); .print(in))", {"in"}},
                {R"(.range(7, 1, 5))", {"error ia_failed: "}},
                {R"(.range(I, a, 5))",
                 {"error wrong_arguments: Wrong argument for internal action 'range': second "
                  "parameter ('a') must be a number!"}},
            }),
            "");
}

TEST(StdlibLists, length_empty_and_shuffle) {
  EXPECT_EQ(mismatched_cases({
                {R"(.length([a,b], N); .length("hello", M); .print(N, M))", {"25"}},
                {R"(.length(a, N))", {"error ia_failed: "}},
                {R"(.empty([]); .empty(""); .print(yes))", {"yes"}},
                {R"(.empty([a]))", {"error ia_failed: "}},
                {R"(.shuffle([c,a,b], L); .length(L, N); .sort(L, S); .print(N, S))", {"3[a,b,c]"}},
            }),
            "");
}

TEST(StdlibLists, backtracking_actions_work_in_plan_contexts) {
  const auto lines = lines_printed_by(
      "!t.\n"
      "+!t : .member(X, [a,b,c]) & X \\== a & .nth(I, [c,b], X) <- .print(X, I).\n");
  EXPECT_EQ(lines, std::vector<std::string>{"b1"});
}

}  // namespace
}  // namespace teamd::testing
