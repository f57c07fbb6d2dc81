// The walking MPC on single cycles: the plan against an independent simulation, layouts,
// registered blocks (a hand-made wall), replay of an exported hierarchy, and no allocation in
// the control step once sized.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <sstream>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/lexls/io.hpp"
#include "crowdwalk/walking/half_plane_block.hpp"
#include "crowdwalk/walking/plant.hpp"
#include "crowdwalk/walking/walking_mpc.hpp"

// Counting global allocation, switched on only inside the measured section.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace
void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace crowdwalk::walking {
namespace {

// Walks `cycles` cycles with the default layout; returns the plant.
Plant walk(WalkingMpc& mpc, Index cycles, const Vector2& reference = {0.5, 0.0}) {
  Plant plant(mpc.robot());
  for (Index k = 0; k < cycles; ++k) {
    const Plan& plan = mpc.step(plant.state(), reference);
    plant.advance(plan.jerk.row(0).transpose(), plan.next_footstep() ? plan.next_footstep()->foot : Foot{});
  }
  return plant;
}

TEST(WalkingMpc, PlanAgreesWithThePlantAndSatisfiesItsConstraints) {
  const RobotSettings robot;
  WalkingMpc mpc(robot, ControllerSettings{});
  Plant plant = walk(mpc, 37);
  const Plan& plan = mpc.step(plant.state(), {0.5, 0.0});
  ASSERT_EQ(plan.status(), lexls::Status::kSolved);
  ASSERT_EQ(plan.level_satisfied.size(), 2u);
  EXPECT_TRUE(plan.satisfied(0));
  EXPECT_FALSE(plan.satisfied(1));  // the objectives conflict (CoP centring vs velocity)
  // Apply the whole plan open loop: the plant reproduces the predicted trajectory, and each
  // sample's CoP lies in the support the plan assumed.
  Plant copy = plant;
  const auto& schedule = mpc.problem().schedule();
  for (Index i = 1; i <= plan.num_samples; ++i) {
    Foot landing = plan.footsteps.empty() ? Foot{} : plan.footsteps[0].foot;
    for (const auto& f : plan.footsteps) {
      if (f.first_sample <= i) landing = f.foot;
    }
    copy.advance(plan.jerk.row(i - 1).transpose(), landing);
    EXPECT_NEAR((copy.state().com_position() - plan.com.row(i - 1).transpose()).norm(), 0.0, 1e-10) << i;
    EXPECT_NEAR((copy.cop() - plan.cop.row(i - 1).transpose()).norm(), 0.0, 1e-10) << i;
    EXPECT_NEAR((copy.capture_point() - plan.capture_point.row(i - 1).transpose()).norm(), 0.0, 1e-10) << i;
    EXPECT_EQ(copy.state().gait.support, schedule.at_sample(i).kind) << i;
    EXPECT_TRUE(copy.check().feasible(1e-9))
        << "sample " << i << ": CoP " << copy.check().cop_violation << ", leg " << copy.check().leg_excess;
  }
  // S_N: the capture point at the end lies in the last support.
  EXPECT_LE(copy.support_polygon().violation(copy.capture_point()), 1e-9);
}

TEST(WalkingMpc, ExportedHierarchyReplaysToTheSameSolution) {
  const RobotSettings robot;
  WalkingMpc mpc(robot, ControllerSettings{});
  Plant plant = walk(mpc, 20);
  mpc.step(plant.state(), {0.5, 0.0});
  const lexls::LexlsProblem exported = mpc.export_problem();
  ASSERT_TRUE(exported.solution.has_value());
  ASSERT_TRUE(exported.solution_guess.has_value());
  EXPECT_EQ(exported.working_set.size(), static_cast<std::size_t>(exported.hierarchy.num_rows()));
  std::stringstream file;
  lexls::write_lexls(file, exported);
  const lexls::LexlsProblem back = lexls::parse_lexls(file, "exported");
  ASSERT_EQ(back.hierarchy.num_rows(), mpc.hierarchy().num_rows());
  ASSERT_EQ(back.hierarchy.level_offsets(), mpc.hierarchy().level_offsets());
  EXPECT_EQ(back.hierarchy.A, mpc.hierarchy().A);
  EXPECT_EQ(back.hierarchy.lower, mpc.hierarchy().lower);
  EXPECT_EQ(back.hierarchy.upper, mpc.hierarchy().upper);
  lexls::Solver solver;
  const lexls::Result& cold = solver.solve(back.hierarchy);
  EXPECT_EQ(cold.info.status, lexls::Status::kSolved);
  EXPECT_NEAR((cold.x - *exported.solution).norm(), 0.0, 1e-6 * std::max(1.0, exported.solution->norm()));
}

TEST(WalkingMpc, LayoutsPutBlocksWhereAsked) {
  const RobotSettings robot;
  WalkingMpc mpc(robot, ControllerSettings{});
  // Hierarchy-3 shape: level i = {F_i}, then S_N, then O.
  LevelLayout layout;
  for (Index i = 0; i < 18; ++i) layout.levels.push_back({LevelEntry{"F", i, 1}});
  layout.levels.push_back({LevelEntry{"S_N"}});
  layout.levels.push_back({LevelEntry{"O"}});
  mpc.set_layout(layout);
  const Plant plant = walk(mpc, 0);
  mpc.build(plant.state(), {0.5, 0.0});
  EXPECT_EQ(mpc.hierarchy().num_levels(), 20);
  EXPECT_EQ(mpc.hierarchy().level_size(0), 2);   // double support: CoP only
  EXPECT_EQ(mpc.hierarchy().level_size(7), 6);   // sample 8: right foot, CoP + leg
  EXPECT_EQ(mpc.hierarchy().level_size(15), 8);  // sample 16: + footstep region
  EXPECT_EQ(mpc.hierarchy().level_size(19), 108);
  const Plan& plan = mpc.solve();
  EXPECT_EQ(plan.level_satisfied.size(), 20u);
  for (Index j = 0; j < 19; ++j) EXPECT_TRUE(plan.satisfied(j)) << j;
  // A shorter horizon: N′ = 5 samples (m = 0 in double support), F parts beyond it skipped.
  mpc.set_layout(LevelLayout::walking());
  mpc.build(plant.state(), {0.5, 0.0}, 5);
  EXPECT_EQ(mpc.problem().num_variables(), 10);
  EXPECT_EQ(mpc.hierarchy().level_size(0), 5 * 2 + 2);
  EXPECT_TRUE(mpc.solve().satisfied(0));

  LevelLayout bad;
  bad.levels = {{LevelEntry{"C"}}};
  try {
    mpc.set_layout(bad);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "level layout: level 1: unknown block 'C' (expected one of: F, S_N, O)");
  }
}

TEST(WalkingMpc, AWallOfHalfPlanesStopsTheRobot) {
  // A hand-made wall c_x ≤ 1.5 at every sample, in level 1 with F and S_N: the robot walks up
  // to it and keeps stepping in front of it, never crossing.
  const RobotSettings robot;
  WalkingMpc mpc(robot, ControllerSettings{});
  HalfPlaneBlock wall(mpc.num_samples());
  for (Index i = 1; i <= mpc.num_samples(); ++i) wall.add(i, {-1.0, 0.0}, -1.5, 1);
  mpc.add_block("wall", wall);
  LevelLayout layout;
  layout.levels = {{LevelEntry{"F"}, LevelEntry{"wall"}, LevelEntry{"S_N"}}, {LevelEntry{"O"}}};
  mpc.set_layout(layout);
  Plant plant(robot);
  double max_x = -1.0;
  for (Index k = 0; k < 100; ++k) {
    const Plan& plan = mpc.step(plant.state(), {0.5, 0.0});
    ASSERT_TRUE(plan.satisfied(0)) << "cycle " << k;
    plant.advance(plan.jerk.row(0).transpose(), plan.next_footstep()->foot);
    ASSERT_TRUE(plant.check().feasible(1e-9)) << k;
    max_x = std::max(max_x, plant.state().com_position().x());
  }
  EXPECT_LE(max_x, 1.5 + 1e-9);
  EXPECT_GT(max_x, 1.4);                                        // it did walk up to the wall
  EXPECT_LT(std::abs(plant.state().com_velocity().x()), 0.05);  // and stays there
  EXPECT_THROW(mpc.add_block("wall", wall), InvalidInput);
}

// WalkingMpc::solve(true), a verdict-only solve (doc/walking.md): where level 1 can be satisfied
// it is bitwise the full solve; where it cannot (a wall far behind the robot), it stops there,
// with level 1's violation that of the full solve, unsatisfied, and no more iterations.
TEST(WalkingMpc, AVerdictOnlySolveStopsAtAnUnsatisfiableLevel) {
  const RobotSettings robot;
  for (const double wall_x : {100.0, -5.0}) {
    SCOPED_TRACE("wall at x = " + std::to_string(wall_x));
    WalkingMpc full(robot, ControllerSettings{}), verdict(robot, ControllerSettings{});
    HalfPlaneBlock wall(full.num_samples());
    for (Index i = 1; i <= full.num_samples(); ++i) wall.add(i, {-1.0, 0.0}, -wall_x, 1);
    LevelLayout layout;
    layout.levels = {{LevelEntry{"F"}, LevelEntry{"wall"}, LevelEntry{"S_N"}}, {LevelEntry{"O"}}};
    for (WalkingMpc* mpc : {&full, &verdict}) {
      mpc->add_block("wall", wall);
      mpc->set_layout(layout);
    }
    Plant plant(robot);
    Index full_iterations = 0, verdict_iterations = 0;
    for (Index k = 0; k < 3; ++k) {  // the first cold (no verdict-only stop), then warm
      full.build(plant.state(), {0.5, 0.0});
      verdict.build(plant.state(), {0.5, 0.0});
      const Plan& a = full.solve();
      const Plan& b = verdict.solve(true);
      ASSERT_EQ(a.satisfied(0), b.satisfied(0)) << "cycle " << k;
      if (b.info.stopped_at_level < 0) {
        EXPECT_EQ(a.jerk, b.jerk) << "cycle " << k;
        EXPECT_EQ(a.info.iterations, b.info.iterations) << "cycle " << k;
      } else {
        EXPECT_GT(k, 0);
        EXPECT_EQ(b.info.stopped_at_level, 0);
        EXPECT_FALSE(b.satisfied(0));
        EXPECT_NEAR(b.level_violation_sq[0], a.level_violation_sq[0], 1e-9 * a.level_violation_sq[0]);
        EXPECT_LE(b.info.iterations, a.info.iterations) << "cycle " << k;
      }
      full_iterations += a.info.iterations;
      verdict_iterations += b.info.iterations;
      if (wall_x > 0.0) {
        EXPECT_LT(b.info.stopped_at_level, 0) << "cycle " << k;
      }
      if (wall_x < 0.0 && k > 0) {
        EXPECT_EQ(b.info.stopped_at_level, 0) << "cycle " << k;
      }
      plant.advance(a.jerk.row(0).transpose(), a.next_footstep()->foot);
    }
    EXPECT_LE(verdict_iterations, full_iterations);
  }
}

TEST(WalkingMpc, ResetEqualsFresh) {
  const RobotSettings robot;
  WalkingMpc a(robot, ControllerSettings{});
  walk(a, 13);
  a.reset();
  WalkingMpc b(robot, ControllerSettings{});
  const Plant pa = walk(a, 11);
  const Plant pb = walk(b, 11);
  EXPECT_EQ(pa.state().com, pb.state().com);
}

// Counts the allocations of f().
template <class F>
long allocations_of(F&& f) {
  g_allocations = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations.load();
}

TEST(WalkingMpc, ControlStepDoesNotAllocateOnceSized) {
  // The control step is build() + solve(). Inside them, lexls::Hierarchy::resize and
  // lexls::Solver::solve belong to the solver module; their own allocations are measured apart
  // (on copies in the same state) and reported, and the walking code's must be zero.
  const RobotSettings robot;
  WalkingMpc mpc(robot, ControllerSettings{});
  Plant plant = walk(mpc, 33);  // warm up: every size met; phase 1 of a single support
  lexls::Solver solver;
  long walking_own = 0, in_resize = 0, in_solver = 0;
  for (int k = 0; k < 4; ++k) {  // phases 1..4: the same sizes as the previous cycle
    const long build = allocations_of([&] { mpc.build(plant.state(), {0.5, 0.0}); });
    lexls::Hierarchy copy = mpc.hierarchy();
    const std::vector<Index> sizes{copy.level_size(0), copy.level_size(1)};
    const long resize = allocations_of([&] { copy.resize(copy.num_variables(), sizes); });
    const Vector x = mpc.warm_start_x();
    const std::vector<lexls::RowState> ws = mpc.warm_start_working_set();
    (void)solver.solve(mpc.hierarchy(), lexls::WarmStart{x, ws});  // sized like the controller's
    const long alone = allocations_of([&] { (void)solver.solve(mpc.hierarchy(), lexls::WarmStart{x, ws}); });
    const Plan* plan = nullptr;
    const long solve = allocations_of([&] { plan = &mpc.solve(); });
    plant.advance(plan->jerk.row(0).transpose(), plan->next_footstep()->foot);
    walking_own += (build - resize) + (solve - alone);
    in_resize += resize;
    in_solver += alone;
  }
  EXPECT_EQ(walking_own, 0) << "allocations in the walking code of 4 control steps";
  RecordProperty("allocations_in_hierarchy_resize", static_cast<int>(in_resize));
  RecordProperty("allocations_in_solver", static_cast<int>(in_solver));
  std::printf(
      "[ note     ] over 4 control steps: %ld allocations in lexls::Hierarchy::resize, %ld in "
      "lexls::Solver::solve, %ld in the walking code\n",
      in_resize, in_solver, walking_own);
}

// HalfPlaneBlock::add runs for every person and sample of each control cycle: once its storage has
// grown it must not allocate (error messages are built only on failure).
TEST(HalfPlaneBlock, AddDoesNotAllocateOnceGrown) {
  HalfPlaneBlock block(18);
  const auto fill = [&block] {
    block.clear();
    for (Index i = 1; i <= 18; ++i) {
      for (std::uint32_t p = 0; p < 16; ++p) block.add(i, Vector2(1.0, 0.5), 0.1 * static_cast<double>(p), p);
    }
  };
  fill();  // grows the storage
  EXPECT_EQ(allocations_of([&] {
              for (int cycle = 0; cycle < 50; ++cycle) fill();
            }),
            0);
  EXPECT_EQ(block.planes(18).size(), 16u);
  EXPECT_THROW(block.add(0, Vector2(1.0, 0.0), 0.0, 1), InvalidInput);  // the failure path still reports
  EXPECT_THROW(block.add(1, Vector2(0.0, 0.0), 0.0, 1), InvalidInput);
  EXPECT_THROW(block.add(1, Vector2(1.0, 0.0), 0.0, 1u << 20), InvalidInput);
}

}  // namespace
}  // namespace crowdwalk::walking
