#include "random_hierarchy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <Eigen/QR>

namespace crowdwalk::lexls::testing {
namespace {

Index uniform_index(Random& rng, Index lo, Index hi) {
  if (hi <= lo) return lo;
  const Index k = lo + static_cast<Index>(rng.uniform() * static_cast<double>(hi - lo + 1));
  return std::min(k, hi);
}

bool chance(Random& rng, double p) { return rng.uniform() < p; }

Vector normal_vector(Random& rng, Index n) {
  Vector v(n);
  for (Index i = 0; i < n; ++i) v[i] = rng.normal();
  return v;
}

struct DraftRow {
  Vector a;
  double lo, hi;
};

enum class BoundKind { kEquality, kLower, kUpper, kTwoSided, kFree };

BoundKind draw_kind(Random& rng, const RandomHierarchySpec& s) {
  const double total = s.weight_equality + s.weight_lower + s.weight_upper + s.weight_two_sided + s.weight_free;
  double u = rng.uniform() * total;
  if ((u -= s.weight_equality) < 0) return BoundKind::kEquality;
  if ((u -= s.weight_lower) < 0) return BoundKind::kLower;
  if ((u -= s.weight_upper) < 0) return BoundKind::kUpper;
  if ((u -= s.weight_two_sided) < 0) return BoundKind::kTwoSided;
  return BoundKind::kFree;
}

/// Bounds of a row around `center` = a·x_ref (+ noise for conflicting levels). With
/// `planted`, x_ref satisfies them and, with some probability, exactly at a bound.
void draw_bounds(Random& rng, BoundKind kind, double center, double scale, bool planted, double& lo, double& hi) {
  const double w1 = scale * std::abs(rng.normal());
  const double w2 = scale * std::abs(rng.normal());
  const bool at_bound = planted && chance(rng, 0.4);
  switch (kind) {
    case BoundKind::kEquality: lo = hi = center; break;
    case BoundKind::kLower:
      lo = at_bound ? center : center - w1;
      hi = kInfinity;
      break;
    case BoundKind::kUpper:
      lo = -kInfinity;
      hi = at_bound ? center : center + w1;
      break;
    case BoundKind::kTwoSided:
      if (at_bound) {
        if (chance(rng, 0.5)) {
          lo = center;
          hi = center + w2 + 1e-3 * scale;
        } else {
          lo = center - w1 - 1e-3 * scale;
          hi = center;
        }
      } else {
        lo = center - w1;
        hi = center + w2;
      }
      break;
    case BoundKind::kFree:
      lo = -kInfinity;
      hi = kInfinity;
      break;
  }
}

Hierarchy to_hierarchy(Index n, const std::vector<std::vector<DraftRow>>& levels) {
  std::vector<Index> sizes;
  for (const auto& level : levels) sizes.push_back(static_cast<Index>(level.size()));
  Hierarchy h(n, sizes);
  Index row = 0;
  for (const auto& level : levels) {
    for (const DraftRow& r : level) h.set_row(row++, r.a, r.lo, r.hi);
  }
  return h;
}

/// Shared body of random_hierarchy and planted_feasible.
Hierarchy draw_hierarchy(Random& rng, const RandomHierarchySpec& spec, bool planted, Vector& x_ref) {
  const Index n = uniform_index(rng, spec.min_variables, spec.max_variables);
  const Index P = uniform_index(rng, spec.min_levels, spec.max_levels);
  x_ref = normal_vector(rng, n);
  std::vector<std::vector<DraftRow>> levels(static_cast<std::size_t>(P));
  std::vector<DraftRow> earlier;  // every row drawn so far, for duplicates and parallels
  Index total = 0;
  for (Index j = 0; j < P; ++j) {
    Index size = uniform_index(rng, spec.min_rows_per_level, spec.max_rows_per_level);
    bool overdetermined = false;
    if (chance(rng, spec.p_empty_level)) size = 0;
    if (j < 2 && chance(rng, spec.p_overdetermined_level)) {
      size = n + uniform_index(rng, 1, 2);
      overdetermined = true;
    }
    if (spec.max_total_rows > 0) size = std::min(size, spec.max_total_rows - total);
    size = std::max<Index>(size, 0);
    total += size;
    const bool conflicting = !planted && chance(rng, spec.p_conflicting_level);
    const double noise = conflicting ? rng.uniform(0.3, 2.0) : 0.0;
    Matrix directions;
    if (n > 1 && chance(rng, spec.p_rank_deficient_level)) {
      const Index k = uniform_index(rng, 1, n - 1);
      directions.resize(k, n);
      for (Index d = 0; d < k; ++d) directions.row(d) = normal_vector(rng, n).transpose();
    }
    auto& rows = levels[static_cast<std::size_t>(j)];
    for (Index r = 0; r < size; ++r) {
      DraftRow row;
      const double u = rng.uniform();
      if (!earlier.empty() && u < spec.p_duplicate) {
        row = earlier[static_cast<std::size_t>(uniform_index(rng, 0, static_cast<Index>(earlier.size()) - 1))];
        if (!planted && chance(rng, 0.5)) {
          // Same row, shifted bounds: a conflict with its copy (or a tighter/looser twin).
          const double shift = rng.normal() * std::max(1.0, row.a.norm());
          row.lo += shift;
          row.hi += shift;
        }
      } else if (!earlier.empty() && u < spec.p_duplicate + spec.p_parallel) {
        row = earlier[static_cast<std::size_t>(uniform_index(rng, 0, static_cast<Index>(earlier.size()) - 1))];
        double c = rng.uniform(0.2, 5.0) * (chance(rng, 0.5) ? 1.0 : -1.0);
        row.a *= c;
        double lo = row.lo * c, hi = row.hi * c;
        if (c < 0) std::swap(lo, hi);
        row.lo = lo;
        row.hi = hi;
        if (!planted && chance(rng, 0.5)) {
          const double shift = rng.normal() * std::max(1.0, row.a.norm());
          row.lo += shift;
          row.hi += shift;
        }
      } else {
        if (chance(rng, spec.p_simple_bound)) {
          row.a = Vector::Zero(n);
          row.a[uniform_index(rng, 0, n - 1)] = rng.uniform(0.5, 2.0) * (chance(rng, 0.5) ? 1.0 : -1.0);
        } else if (directions.rows() > 0) {
          row.a = directions.transpose() * normal_vector(rng, directions.rows());
        } else {
          row.a = normal_vector(rng, n);
        }
        const BoundKind kind = overdetermined ? BoundKind::kEquality : draw_kind(rng, spec);
        const double scale = std::max(1e-3, row.a.norm());
        const double center = row.a.dot(x_ref) + noise * scale * rng.normal();
        draw_bounds(rng, kind, center, scale, planted, row.lo, row.hi);
      }
      if (chance(rng, spec.p_bad_scaling)) {
        const double s = std::pow(10.0, rng.uniform(-3.0, 3.0));
        row.a *= s;
        row.lo *= s;
        row.hi *= s;
      }
      earlier.push_back(row);
      rows.push_back(row);
    }
  }
  return to_hierarchy(n, levels);
}

Matrix random_orthonormal(Random& rng, Index n) {
  Matrix M(n, n);
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < n; ++j) M(i, j) = rng.normal();
  Eigen::HouseholderQR<Matrix> qr(M);
  return qr.householderQ();
}

}  // namespace

RandomHierarchySpec small_spec() { return RandomHierarchySpec{}; }

RandomHierarchySpec large_spec() {
  RandomHierarchySpec s;
  s.min_variables = 20;
  s.max_variables = 40;
  s.min_levels = 5;
  s.max_levels = 20;
  s.min_rows_per_level = 5;
  s.max_rows_per_level = 30;
  s.max_total_rows = 300;
  s.p_overdetermined_level = 0.1;
  s.p_empty_level = 0.05;
  return s;
}

Hierarchy random_hierarchy(Random& rng, const RandomHierarchySpec& spec) {
  Vector x_ref;
  return draw_hierarchy(rng, spec, false, x_ref);
}

PlantedFeasible planted_feasible(Random& rng, const RandomHierarchySpec& spec) {
  PlantedFeasible out;
  out.hierarchy = draw_hierarchy(rng, spec, true, out.x_star);
  return out;
}

ScalarOptimum minimize_scalar(const std::vector<ScalarTerm>& terms, double domain_lo, double domain_hi) {
  auto phi = [&](double z) {
    double sum = 0.0;
    for (const ScalarTerm& t : terms) {
      const double d = z - std::min(std::max(z, t.lo), t.hi);
      sum += t.weight * d * d;
    }
    return sum;
  };
  auto clamp_domain = [&](double z) { return std::min(std::max(z, domain_lo), domain_hi); };
  std::vector<double> breaks;
  for (const ScalarTerm& t : terms) {
    if (std::isfinite(t.lo)) breaks.push_back(t.lo);
    if (std::isfinite(t.hi)) breaks.push_back(t.hi);
  }
  if (std::isfinite(domain_lo)) breaks.push_back(domain_lo);
  if (std::isfinite(domain_hi)) breaks.push_back(domain_hi);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  // Candidates: every breakpoint, and each segment's stationary point.
  std::vector<double> candidates;
  for (double b : breaks) candidates.push_back(clamp_domain(b));
  std::vector<std::pair<double, double>> segments;
  if (breaks.empty()) {
    segments.emplace_back(-kInfinity, kInfinity);
  } else {
    segments.emplace_back(-kInfinity, breaks.front());
    for (std::size_t k = 0; k + 1 < breaks.size(); ++k) segments.emplace_back(breaks[k], breaks[k + 1]);
    segments.emplace_back(breaks.back(), kInfinity);
  }
  for (const auto& [a, b] : segments) {
    double mid;
    if (std::isinf(a) && std::isinf(b)) mid = 0.0;
    else if (std::isinf(a)) mid = b - 1.0;
    else if (std::isinf(b)) mid = a + 1.0;
    else mid = 0.5 * (a + b);
    double alpha = 0.0, beta = 0.0;
    for (const ScalarTerm& t : terms) {
      if (mid < t.lo) {
        alpha += t.weight;
        beta += t.weight * t.lo;
      } else if (mid > t.hi) {
        alpha += t.weight;
        beta += t.weight * t.hi;
      }
    }
    double z = alpha > 0.0 ? beta / alpha : mid;
    z = std::min(std::max(z, a), b);
    candidates.push_back(clamp_domain(z));
  }
  double best = kInfinity, best_z = 0.0;
  for (double z : candidates) {
    const double value = phi(z);
    if (value < best) {
      best = value;
      best_z = z;
    }
  }
  ScalarOptimum out{best, best_z, best_z};
  if (best == 0.0) {
    out.lo = domain_lo;
    out.hi = domain_hi;
    for (const ScalarTerm& t : terms) {
      out.lo = std::max(out.lo, t.lo);
      out.hi = std::min(out.hi, t.hi);
    }
  }
  return out;
}

PlantedConflict planted_conflict(Random& rng, const PlantedConflictSpec& spec) {
  const Index n = uniform_index(rng, spec.min_variables, spec.max_variables);
  const Index P = uniform_index(rng, spec.min_levels, spec.max_levels);
  PlantedConflict out;
  // Directions: some coordinate axes (their rows are simple bounds), the rest a random rotation
  // of the remaining coordinates.
  out.Q = Matrix::Zero(n, n);
  std::vector<Index> axes, rotated;
  for (Index c = 0; c < n; ++c) (chance(rng, spec.p_identity_direction) ? axes : rotated).push_back(c);
  for (Index c : axes) out.Q(c, c) = 1.0;
  if (!rotated.empty()) {
    const Index k = static_cast<Index>(rotated.size());
    const Matrix R = random_orthonormal(rng, k);
    for (Index a = 0; a < k; ++a)
      for (Index b = 0; b < k; ++b) out.Q(rotated[static_cast<std::size_t>(a)], rotated[static_cast<std::size_t>(b)]) = R(a, b);
  }
  out.z_lo = Vector::Constant(n, -kInfinity);
  out.z_hi = Vector::Constant(n, kInfinity);
  out.level_violation_sq = Vector::Zero(P);
  std::vector<std::vector<DraftRow>> levels(static_cast<std::size_t>(P));
  for (Index j = 0; j < P; ++j) {
    if (chance(rng, spec.p_empty_level)) continue;
    const Index groups = uniform_index(rng, 1, spec.max_groups_per_level);
    std::vector<std::vector<ScalarTerm>> terms(static_cast<std::size_t>(n));
    auto& rows = levels[static_cast<std::size_t>(j)];
    for (Index g = 0; g < groups; ++g) {
      const Index d = uniform_index(rng, 0, n - 1);
      const Index count = uniform_index(rng, 1, spec.max_rows_per_group);
      for (Index r = 0; r < count; ++r) {
        // In z = q_d·x: an interval J; the row is w·z ∈ w·J.
        double lo, hi;
        const double c = 2.0 * rng.normal();
        const double kind = rng.uniform();
        if (kind < 0.35) {
          lo = hi = c;
        } else if (kind < 0.55) {
          lo = c;
          hi = kInfinity;
        } else if (kind < 0.75) {
          lo = -kInfinity;
          hi = c;
        } else {
          lo = c;
          hi = c + 2.0 * std::abs(rng.normal());
        }
        double w = rng.uniform(0.5, 2.0) * (chance(rng, 0.5) ? 1.0 : -1.0);
        if (chance(rng, spec.p_bad_scaling)) w *= std::pow(10.0, rng.uniform(-3.0, 3.0));
        terms[static_cast<std::size_t>(d)].push_back({w * w, lo, hi});
        DraftRow row;
        row.a = w * out.Q.col(d);
        row.lo = w > 0 ? w * lo : w * hi;
        row.hi = w > 0 ? w * hi : w * lo;
        if (lo == hi) row.hi = row.lo;  // an exact equality row
        if (chance(rng, 0.15)) {
          rows.push_back(row);  // an exact duplicate as well
          terms[static_cast<std::size_t>(d)].push_back({w * w, lo, hi});
        }
        rows.push_back(row);
      }
    }
    // Shuffle the rows of the level (Fisher-Yates with our generator).
    for (Index k = static_cast<Index>(rows.size()) - 1; k > 0; --k) {
      std::swap(rows[static_cast<std::size_t>(k)], rows[static_cast<std::size_t>(uniform_index(rng, 0, k))]);
    }
    for (Index d = 0; d < n; ++d) {
      const auto& t = terms[static_cast<std::size_t>(d)];
      if (t.empty()) continue;
      const ScalarOptimum opt = minimize_scalar(t, out.z_lo[d], out.z_hi[d]);
      out.level_violation_sq[j] += opt.value;
      out.z_lo[d] = opt.lo;
      out.z_hi[d] = opt.hi;
    }
  }
  out.hierarchy = to_hierarchy(n, levels);
  Vector z(n);
  for (Index d = 0; d < n; ++d) z[d] = std::min(std::max(0.0, out.z_lo[d]), out.z_hi[d]);
  out.x_least_norm = out.Q * z;
  return out;
}

Hierarchy append_equality_level(Random& rng, const Hierarchy& prefix, Index rows, double p_simple) {
  const Index n = prefix.num_variables();
  std::vector<Index> sizes;
  for (Index j = 0; j < prefix.num_levels(); ++j) sizes.push_back(prefix.level_size(j));
  sizes.push_back(rows);
  Hierarchy h(n, sizes);
  const Index m0 = prefix.num_rows();
  h.A.topRows(m0) = prefix.A;
  h.lower.head(m0) = prefix.lower;
  h.upper.head(m0) = prefix.upper;
  Vector target(n);
  for (Index c = 0; c < n; ++c) target[c] = rng.normal(0.0, 2.0);
  for (Index r = 0; r < rows; ++r) {
    Vector a = Vector::Zero(n);
    if (n > 0 && rng.uniform() < p_simple) {
      const Index c = uniform_index(rng, 0, n - 1);
      a[c] = rng.uniform(0.5, 2.0);
    } else {
      for (Index c = 0; c < n; ++c) a[c] = rng.normal();
    }
    const double b = a.dot(target) + rng.normal(0.0, 0.5);
    h.set_row(m0 + r, a, b, b);
  }
  return h;
}

std::string describe(const Hierarchy& h) {
  std::ostringstream out;
  out << "n=" << h.num_variables() << " m=" << h.num_rows() << " levels=[";
  for (Index j = 0; j < h.num_levels(); ++j) out << (j ? "," : "") << h.level_size(j);
  out << "]";
  return out.str();
}

std::string dump(const Hierarchy& h) {
  std::ostringstream out;
  out << describe(h) << "\n";
  char buffer[64];
  for (Index j = 0; j < h.num_levels(); ++j) {
    for (Index i = h.level_begin(j); i < h.level_end(j); ++i) {
      out << "L" << j << " [";
      for (Index c = 0; c < h.num_variables(); ++c) {
        std::snprintf(buffer, sizeof buffer, "%s%.17g", c ? " " : "", h.A(i, c));
        out << buffer;
      }
      std::snprintf(buffer, sizeof buffer, "] in [%.17g, %.17g]\n", h.lower[i], h.upper[i]);
      out << buffer;
    }
  }
  return out.str();
}

}  // namespace crowdwalk::lexls::testing
