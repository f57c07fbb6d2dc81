// A user's program against the installed package: a 2-variable hierarchy with a known answer.
//   level 1: x₀ + x₁ = 1 and x₁ ≥ 0;  level 2: x₀ = 2, x₁ = 0 (least squares).
// min (x₀ − 2)² + x₁² on the line x₀ = 1 − x₁ is at x₁ = −1/2, cut off by x₁ ≥ 0: the answer
// is x = (1, 0) with the bound active and a level-2 violation ‖v₂‖² = 1.
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include <crowdwalk/lexls/hierarchy.hpp>
#include <crowdwalk/lexls/solver.hpp>

int main() {
  using crowdwalk::Index;
  using crowdwalk::Vector;
  using crowdwalk::kInfinity;
  const std::array<Index, 2> level_sizes{2, 2};
  crowdwalk::lexls::Hierarchy h(2, level_sizes);
  h.set_row(0, Vector{{1.0, 1.0}}, 1.0, 1.0);
  h.set_row(1, Vector{{0.0, 1.0}}, 0.0, kInfinity);
  h.set_row(2, Vector{{1.0, 0.0}}, 2.0, 2.0);
  h.set_row(3, Vector{{0.0, 1.0}}, 0.0, 0.0);

  crowdwalk::lexls::Solver solver(2, 4, 2);
  const crowdwalk::lexls::Result& r = solver.solve(h);
  std::printf("status %s, x = (%.12g, %.12g), level violations (%.3g, %.12g)\n",
              std::string(crowdwalk::lexls::to_string(r.info.status)).c_str(), r.x[0], r.x[1],
              r.level_violation_sq[0], r.level_violation_sq[1]);
  const bool ok = r.is_success() && std::abs(r.x[0] - 1.0) < 1e-9 && std::abs(r.x[1]) < 1e-9 &&
                  r.level_violation_sq[0] < 1e-18 && std::abs(r.level_violation_sq[1] - 1.0) < 1e-9;
  std::printf("%s\n", ok ? "consumer: OK" : "consumer: WRONG ANSWER (expected x = (1, 0), violations (0, 1))");
  return ok ? 0 : 1;
}
