/* LD_PRELOAD counter of malloc/calloc/realloc calls, printed to stderr at exit as
   "ALLOCS N": the allocation counts of docs/performance.md (issue 18). Built by
   bench/per_unit/cost.sh; load-independent, unlike wall time. */
#define _GNU_SOURCE
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

static atomic_ulong n_allocs;
extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);

void *malloc(size_t s) {
  atomic_fetch_add_explicit(&n_allocs, 1, memory_order_relaxed);
  return __libc_malloc(s);
}
void *calloc(size_t a, size_t b) {
  atomic_fetch_add_explicit(&n_allocs, 1, memory_order_relaxed);
  return __libc_calloc(a, b);
}
void *realloc(void *p, size_t s) {
  atomic_fetch_add_explicit(&n_allocs, 1, memory_order_relaxed);
  return __libc_realloc(p, s);
}
__attribute__((destructor)) static void report(void) {
  char buf[64];
  int n = snprintf(buf, sizeof buf, "ALLOCS %lu\n", (unsigned long)n_allocs);
  if (write(2, buf, (size_t)n) < 0) return;
}
