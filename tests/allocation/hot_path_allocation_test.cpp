// Allocations on the message path (issue 18): what a token ring's hop does to a message's
// literal (its annotations matched, source(S) added, the belief removed) must not allocate
// buffers beyond the term nodes it builds. A binary of its own, because it counts every
// operator new of the process.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "agent/cycle_state.h"
#include "agent/intention.h"
#include "agent/lazy_deque.h"
#include "logic/belief_base.h"
#include "logic/bindings.h"
#include "logic/unify.h"
#include "terms/term.h"

namespace {
std::atomic<long> allocation_count{0};
}  // namespace

void* operator new(std::size_t size) {
  allocation_count.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace teamd {
namespace {

long allocations() { return allocation_count.load(std::memory_order_relaxed); }

Term source_of(std::string_view who) { return Term::structure(atoms::source, {Term::atom(who)}); }

class HotPathAllocation : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* name : {"token", "ring1", "ring2", "ring3", "K", "S", "source", "b", "c"})
      (void)intern(name);
  }
};

// try_plan's trigger unification: +token(K)[source(S)] against a told token(5)[source(ring1)].
TEST_F(HotPathAllocation, UnifyingAnAnnotatedLiteralInFreshBindingsAllocatesNothing) {
  const Term told =
      Term::structure(intern("token"), {Term::number(5)}, Term::list({source_of("ring1")}));
  const Term pattern =
      Term::structure(intern("token"), {Term::var(0, intern("K"))},
                      Term::list({Term::structure(atoms::source, {Term::var(1, intern("S"))})}));
  const long before = allocations();
  {
    Bindings env;
    const std::uint32_t offset = env.allocate(2);
    ASSERT_TRUE(unify(pattern, offset, told, 0, env));
    EXPECT_TRUE(env.is_bound(offset + 1));
  }
  EXPECT_EQ(allocations() - before, 0);
}

// add_nested_source on a message's literal: source(S) into its annotations.
TEST_F(HotPathAllocation, AddingAnAnnotationBuildsOnlyTheCellsBeforeIt) {
  const Term b = Term::atom("b");
  const Term c = Term::atom("c");
  const Term annots = Term::list({b, c});
  const Term src = source_of("ring1");
  long before = allocations();
  const Term one = add_annot(Term::nil(), src);
  EXPECT_EQ(allocations() - before, 1);  // its cell
  ASSERT_TRUE(one.is_cons());
  EXPECT_TRUE(one.head().same_as(src));

  before = allocations();
  const Term grown = add_annot(annots, src);  // [b, c, source(ring1)]: b < c < source(_)
  EXPECT_EQ(allocations() - before, 3);
  EXPECT_EQ(list_items(grown).size(), 3u);

  const Term a = Term::atom("a");
  before = allocations();
  const Term first = add_annot(annots, a);  // [a, b, c]: shares [b, c]
  EXPECT_EQ(allocations() - before, 1);
  EXPECT_TRUE(first.tail().same_as(annots));
  EXPECT_TRUE(add_annot(annots, c).same_as(annots));  // already there
}

TEST_F(HotPathAllocation, AStructureFromABracedListAllocatesOnlyItsNode) {
  const Term sender = Term::atom("ring2");
  const long before = allocations();
  const Term t = Term::structure(atoms::source, {sender});
  EXPECT_EQ(allocations() - before, 1);
  EXPECT_EQ(t.arity(), 1u);
}

// -token(K)[source(S)] of a told belief: its annotation lists are built without buffers.
TEST_F(HotPathAllocation, RemovingATokenBeliefAllocatesOnlyTheRemovedLiteral) {
  BeliefBase bb;
  const Term told =
      Term::structure(intern("token"), {Term::number(5)}, Term::list({source_of("ring1")}));
  bb.add(told, BeliefBase::Where::back);
  const long before = allocations();
  std::optional<Term> removed = bb.remove(told);
  const long used = allocations() - before;
  ASSERT_TRUE(removed);
  EXPECT_EQ(bb.size(), 0u);
  // The removed literal (node, annotation cell) and the index bookkeeping; the old code's
  // kept/removed vectors and unification buffers took 4 more.
  EXPECT_LE(used, 3);
}

// The pool of intended means is the thread's: what one agent finished, another takes.
TEST_F(HotPathAllocation, IntendedMeansFinishedByOneAgentServeAnother) {
  CycleState sender;
  CycleState receiver;
  std::unique_ptr<IntendedMeans> means = sender.take_means();
  IntendedMeans* address = means.get();
  sender.recycle(std::move(means));
  const long before = allocations();
  std::unique_ptr<IntendedMeans> taken = receiver.take_means();
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_EQ(taken.get(), address);
}

// An agent's queues (events, intentions, mailbox): none holds a heap block before its
// first push; drained, each keeps only a small one, so that an idle agent that handled a
// message stays small and the next message allocates no queue (issue 18: a libstdc++
// deque kept ~580 bytes a queue).
TEST_F(HotPathAllocation, AnAgentQueueStartsWithoutABlockAndKeepsOnlyASmallOneDrained) {
  LazyDeque<Event> events;
  EXPECT_EQ(events.capacity(), 0u);
  const Event e{Trigger{TriggerOp::add, TriggerType::belief, Term::atom("b")}};
  events.push_back(e);
  events.pop_front();
  EXPECT_TRUE(events.empty());
  EXPECT_LE(events.capacity() * sizeof(Event), LazyDeque<Event>::kept_bytes);
  const long before = allocations();
  for (int i = 0; i < 100; ++i) {  // one event in flight at a time: no queue allocation
    events.push_back(Event{Trigger{TriggerOp::add, TriggerType::belief, Term()}});
    events.pop_front();
  }
  EXPECT_EQ(allocations() - before, 0);
  for (int i = 0; i < 1000; ++i) events.push_back(e);
  while (!events.empty()) events.pop_front();
  EXPECT_LE(events.capacity() * sizeof(Event), LazyDeque<Event>::kept_bytes);
}

}  // namespace
}  // namespace teamd
