// The one owner of the solver's run-time choice of SIMD width: whether this CPU (and its operating
// system) runs AVX. The kernels that use it (rotate_q_chain, colmajor_times, the dual path's
// elementwise) are element-wise: each lane does the scalar IEEE multiplications and additions in
// the scalar code's order, and AVX has no FMA, so nothing can be contracted: four lanes give the
// bits of two (SSE2, the x86-64 baseline) and of one. q_transpose_times_row's AVX kernel holds
// the SSE2 kernel's accumulator lanes, two columns a value, and sums them as Eigen's predux. A kernel compiled for AVX is a function with [[gnu::target("avx")]],
// called only where cpu_has_avx() is true.
#pragma once

#include <cstddef>
#include <cstring>

namespace crowdwalk::lexls::detail {

// A SIMD value V (Pair, Quad: a GCC/Clang vector of doubles) loaded from and stored to unaligned
// memory, and a double in every lane: the one way the kernels that use them move their values.
// Through locals and by reference, so that the kernel's values stay in registers and no AVX value
// crosses a call's ABI; always inlined, so that they are compiled for the caller's instruction set.
template <typename V>
[[gnu::always_inline]] inline void load_vector(const double* p, V& out) {
  V v;
  std::memcpy(&v, p, sizeof v);
  out = v;
}
template <typename V>
[[gnu::always_inline]] inline void store_vector(double* p, const V& in) {
  const V v = in;
  std::memcpy(p, &v, sizeof v);
}
template <typename V>
[[gnu::always_inline]] inline void broadcast(double a, V& out) {
  for (std::size_t l = 0; l < sizeof(V) / sizeof(double); ++l) out[l] = a;
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define CROWDWALK_LEXLS_AVX 1
// True when this CPU runs AVX (__builtin_cpu_supports: the CPUID flag and the OS's saving of the
// YMM state), found at the first call (a function-local static: no order of static initializers
// to depend on).
inline bool cpu_has_avx() {
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx") != 0;
  }();
  return has;
}
// Four doubles as one SIMD value (GCC/Clang vector extension, as Pair in solver_workspace.hpp:
// each lane the scalar IEEE operation), for code inlined into an AVX function only (a Quad passed
// to or returned from a function compiled without AVX changes the ABI).
using Quad = double __attribute__((vector_size(32)));
#else
inline bool cpu_has_avx() { return false; }
#endif

}  // namespace crowdwalk::lexls::detail
