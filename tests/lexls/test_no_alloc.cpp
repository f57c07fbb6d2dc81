// solve() does not allocate once the Solver is sized (house-style habit 2). The malloc family is
// interposed by counting versions (Eigen allocates through malloc, and so does the default
// operator new), and the count must not move across cold and warm solves after one warm-up solve.
// A separate executable (test_lexls_noalloc), so that the counting functions affect nothing else.
// glibc-specific: the counting functions forward to __libc_malloc and friends.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/lexls/solver.hpp"
#include "random_hierarchy.hpp"

namespace {
constinit std::atomic<long> g_allocations{0};
void count() { g_allocations.fetch_add(1, std::memory_order_relaxed); }
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) {
  count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  count();
  return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
void* memalign(std::size_t alignment, std::size_t size) {
  count();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  count();
  *out = __libc_memalign(alignment, size);
  return *out != nullptr ? 0 : ENOMEM;
}
}

namespace crowdwalk::lexls {
namespace {

struct Problem {
  Hierarchy h;
  const char* family;
};

std::vector<Problem> problems() {
  std::vector<Problem> out;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    Random rng(derive_seed(3001, seed));
    out.push_back({testing::random_hierarchy(rng, testing::small_spec()), "small random"});
    out.push_back({testing::random_hierarchy(rng, testing::large_spec()), "large random"});
    out.push_back({testing::planted_feasible(rng, testing::large_spec()).hierarchy, "planted feasible"});
    testing::PlantedConflictSpec spec;
    spec.max_variables = 12;
    spec.max_levels = 10;
    out.push_back({testing::planted_conflict(rng, spec).hierarchy, "planted conflict"});
    // The dual path, taken (a satisfiable prefix) and abandoned (a conflicting one).
    const Hierarchy feasible = testing::planted_feasible(rng, testing::large_spec()).hierarchy;
    out.push_back({testing::append_equality_level(rng, feasible, feasible.num_variables() + 5), "dual path"});
    const Hierarchy conflicting = testing::random_hierarchy(rng, testing::large_spec());
    out.push_back({testing::append_equality_level(rng, conflicting, conflicting.num_variables() + 5), "dual path, abandoned"});
  }
  return out;
}

TEST(LexlsNoAlloc, CountingWorks) {
  // The counter sees operator new and Eigen's allocations (else the test below proves nothing).
  long before = g_allocations.load();
  auto* p = new std::vector<int>(10);
  asm volatile("" : : "g"(p) : "memory");  // keep the compiler from eliding the pair
  delete p;
  EXPECT_GE(g_allocations.load() - before, 2);  // the vector and its buffer
  before = g_allocations.load();
  {
    Eigen::MatrixXd M = Eigen::MatrixXd::Identity(7, 7);
    asm volatile("" : : "g"(M.data()) : "memory");
    EXPECT_EQ(M.rows(), 7);
  }
  EXPECT_GE(g_allocations.load() - before, 1);
}

TEST(LexlsNoAlloc, SolveDoesNotAllocateOnceSized) {
  const auto list = problems();
  Index n = 0, m = 0, P = 0;
  for (const auto& p : list) {
    n = std::max(n, p.h.num_variables());
    m = std::max(m, p.h.num_rows());
    P = std::max(P, p.h.num_levels());
  }
  Solver solver(n, m, P);
  // Buffers for the warm starts, sized before the measured window.
  Vector x(n);
  std::vector<RowState> ws(static_cast<std::size_t>(m));
  for (const auto& p : list) {
    SCOPED_TRACE(std::string(p.family) + " n=" + std::to_string(p.h.num_variables()) +
                 " m=" + std::to_string(p.h.num_rows()));
    (void)solver.solve(p.h);  // warm-up
    const Index pn = p.h.num_variables(), pm = p.h.num_rows();
    x.head(pn) = solver.result().x;
    std::copy(solver.result().working_set.begin(), solver.result().working_set.end(), ws.begin());
    const Eigen::Ref<const Vector> x_ref(x.head(pn));
    const std::span<const RowState> ws_span(ws.data(), static_cast<std::size_t>(pm));

    const long before = g_allocations.load();
    const Status cold = solver.solve(p.h).info.status;
    const long after_cold = g_allocations.load();
    const Status warm = solver.solve(p.h, WarmStart{x_ref, ws_span}).info.status;
    const long after_warm = g_allocations.load();
    const Status warm_x = solver.solve(p.h, WarmStart{x_ref, {}}).info.status;
    const long after_warm_x = g_allocations.load();

    EXPECT_EQ(after_cold - before, 0) << "allocations in a cold solve";
    EXPECT_EQ(after_warm - after_cold, 0) << "allocations in a warm solve (x and working set)";
    EXPECT_EQ(after_warm_x - after_warm, 0) << "allocations in a warm solve (x only)";
    EXPECT_EQ(cold, Status::kSolved);
    EXPECT_EQ(warm, Status::kSolved);
    EXPECT_EQ(warm_x, Status::kSolved);
  }
  // Switching between problems of other sizes that fit: the workspace is not touched; only the
  // Result's three Eigen vectors (x, violation, level_violation_sq), which have no spare
  // capacity, are reallocated when a dimension changes (the working set keeps its capacity).
  for (const auto& p : list) {
    const long before = g_allocations.load();
    (void)solver.solve(p.h);
    EXPECT_LE(g_allocations.load() - before, 3) << "allocations when switching to a problem that fits";
    const long again = g_allocations.load();
    (void)solver.solve(p.h);
    EXPECT_EQ(g_allocations.load() - again, 0) << "allocations on a second solve of the same shape";
  }
}

}  // namespace
}  // namespace crowdwalk::lexls
