// Common numeric types of crowdwalk: double throughout, signed Eigen::Index for sizes.
#pragma once

#include <Eigen/Core>

namespace crowdwalk {

using Index = Eigen::Index;
using Vector = Eigen::VectorXd;
using Vector2 = Eigen::Vector2d;
using Matrix = Eigen::MatrixXd;
/// Row-major dense matrix: the storage of stacked constraint rows (one row = one a_i).
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace crowdwalk
