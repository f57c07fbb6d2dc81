// Internal: rows that keep a planar quantity (CoP or capture point) of one sample inside the
// support polygon of that sample; shared by blocks F and S_N.
#pragma once

#include "crowdwalk/lexls/hierarchy.hpp"
#include "crowdwalk/walking/horizon_problem.hpp"
#include "crowdwalk/walking/preview.hpp"
#include "crowdwalk/walking/support_polygon.hpp"

namespace crowdwalk::walking::detail {

/// The support polygon of schedule interval `interval` (for a variable footstep the strips are
/// right but the centre is the decision variable, not `centre`).
SupportPolygon interval_polygon(const HorizonProblem& problem, Index interval);

/// Writes |u_r·(q_i − centre)| ≤ w_r for the polygon of sample i into rows row, row+1, …;
/// returns the number of rows written.
Index write_polygon_rows(const HorizonProblem& problem, Quantity q, Index i, lexls::Hierarchy& h, Index row);

}  // namespace crowdwalk::walking::detail
