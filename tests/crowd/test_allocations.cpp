// The per-cycle calls of the crowd module (advance the crowd, perceive, build half-planes,
// check contacts) allocate nothing once their output vectors have the capacity: a counting
// global operator new proves it.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "crowdwalk/crowd/collision.hpp"
#include "crowdwalk/crowd/contact.hpp"
#include "crowdwalk/crowd/crowd.hpp"
#include "crowdwalk/crowd/crowd_model_settings.hpp"
#include "crowdwalk/crowd/perception.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load()) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace crowdwalk::crowd {
namespace {

TEST(Allocations, ControlCycleCallsDoNotAllocate) {
  const Crowd crowd = generate_crowd(CrowdSettings{}, 31);
  const PerceptionSettings settings{.fov_radius = 4.0, .position_error_bound = 0.15, .velocity_error_bound = 0.05,
                                    .error_model = ErrorModel::kRedrawn};  // the model that draws
  Random random(1);
  std::vector<Person> state;
  std::vector<PerceivedPerson> perceived;
  state.reserve(crowd.people.size());
  perceived.reserve(crowd.people.size());
  double checksum = 0.0;

  g_allocations = 0;
  g_counting = true;
  for (int cycle = 0; cycle < 200; ++cycle) {
    const double t = 0.1 * cycle;
    const Vector2 com(0.5 * t, 0.0);
    crowd.state_at(t, state);
    perceive(state, com, settings, random, perceived);
    for (const PerceivedPerson& p : perceived) {
      for (int i = 1; i <= 18; ++i) checksum += collision_halfplane(com, p, 0.5, 0.1 * i).offset;
    }
    for (const Person& p : state) {
      checksum += true_distance(com, p.position) + collision_velocities(com, Vector2(0.5, 0), p.position, p.velocity).robot_velocity;
    }
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(std::isfinite(checksum));
  EXPECT_GT(perceived.capacity(), 0u);
}

TEST(Allocations, CrowdModelStepsDoNotAllocate) {
  CrowdSettings settings;
  settings.size = 50;
  const Crowd crowd = generate_crowd(settings, 5);
  for (const char* name : {"constant-velocity", "orca", "social-force"}) {
    CrowdModelSettings s;
    s.model = name;
    const auto model = make_crowd_model(s, CrowdModelInput{.crowd = &crowd});
    const auto advance = [&](int from, int to) {
      for (int k = from; k < to; ++k) model->advance(0.1 * k, RobotAgent{Vector2(0.05 * k, 0.0), Vector2(0.5, 0.0), 0.25});
    };
    advance(1, 20);  // buffers grow to their size
    g_allocations = 0;
    g_counting = true;
    advance(20, 120);
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << name;
    EXPECT_EQ(model->people().size(), crowd.people.size());
  }
}

TEST(Allocations, TheCounterCounts) {
  g_allocations = 0;
  g_counting = true;
  auto* p = new std::vector<double>(10);
  g_counting = false;
  delete p;
  EXPECT_GE(g_allocations.load(), 1);
}

}  // namespace
}  // namespace crowdwalk::crowd
