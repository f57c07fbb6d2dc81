// The choice of crowd model and its settings (a scenario's crowd.model, crowd.sees_robot,
// crowd.orca, crowd.social_force, crowd.replay), and the factory that makes the model.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/crowd/crowd.hpp"
#include "crowdwalk/crowd/crowd_model.hpp"
#include "crowdwalk/crowd/orca.hpp"
#include "crowdwalk/crowd/social_force.hpp"
#include "crowdwalk/crowd/ucy.hpp"

namespace crowdwalk::crowd {

/// The registered crowd models, in order: constant-velocity, orca, social-force, replay.
[[nodiscard]] const std::vector<std::string>& crowd_model_names();

/// A recorded crowd replayed (model replay).
struct ReplaySettings {
  /// The UCY file (frame person_id x y); a scenario resolves a relative path from its folder.
  std::string file{};
  /// t0 [s] of the recording at the run's t = 0.
  double start_time = 0.0;
  /// The recording point mapped to placed_anchor; used when not auto_anchor.
  Vector2 anchor{0.0, 0.0};
  /// [default true] the anchor is the centroid of the people present at t0.
  bool auto_anchor = true;
  /// Where the anchor lands in the robot's world [m] [default (6, 0)].
  Vector2 placed_anchor{6.0, 0.0};
  /// θ [rad] of the placement; used when not auto_rotation.
  double rotation = 0.0;
  /// [default true] θ turns the mean velocity of the people present at t0 toward −x.
  bool auto_rotation = true;
  /// none | orca | social-force: the rule a recorded person switches to once the robot comes
  /// within handover_distance [default none: pure replay].
  std::string handover = "none";
  double handover_distance = 2.0;
  /// A window as a seeded model (doc/crowd.md §12): seed k draws, with crowdwalk::Random(seed),
  /// the start offset j·start_time_step, j ~ U{0, …, ⌊start_time_spread/start_time_step⌋}, then
  /// the lateral offset δ ~ U[−lateral_spread, lateral_spread) of placed_anchor along y (the
  /// robot's lateral placement relative to the people); each is drawn only when its spread is
  /// > 0, so the defaults (0) are the window itself and the seed is not read.
  std::uint64_t seed = 0;
  double start_time_spread = 0.0;  ///< [s] ≥ 0
  double start_time_step = 0.4;    ///< [s] > 0 [default: the UCY sample period, so that seeded starts fall on samples]
  double lateral_spread = 0.0;     ///< [m] ≥ 0

  template <class F>
  void visit(F&& f) {
    visit_fields(*this, f);
  }
  template <class F>
  void visit(F&& f) const {
    visit_fields(*this, f);
  }
  template <class S, class F>
  static void visit_fields(S& s, F& f) {
    f("file", s.file);
    f("start_time", s.start_time);
    f("anchor", s.anchor);
    f("auto_anchor", s.auto_anchor);
    f("placed_anchor", s.placed_anchor);
    f("rotation", s.rotation);
    f("auto_rotation", s.auto_rotation);
    f("handover", s.handover);
    f("handover_distance", s.handover_distance);
    f("seed", s.seed);
    f("start_time_spread", s.start_time_spread);
    f("start_time_step", s.start_time_step);
    f("lateral_spread", s.lateral_spread);
  }
  /// The window of this seed: start_time + j·start_time_step and placed_anchor + (0, δ), drawn as
  /// above; the spreads of the result are 0 (it is one window). The settings themselves when
  /// both spreads are 0.
  [[nodiscard]] ReplaySettings seeded() const;
  /// The placement (min_initial_distance: d0).
  [[nodiscard]] UcyPlacement placement(double min_initial_distance) const;
  bool operator==(const ReplaySettings&) const = default;
};

struct CrowdModelSettings {
  /// One of crowd_model_names() [default constant-velocity: the paper's].
  std::string model = "constant-velocity";
  /// Reactive people (orca, social-force, a replay's handed-over people) avoid the robot, a disc
  /// of radius d0/2; false: they ignore it, as in the paper.
  bool sees_robot = true;
  OrcaSettings orca{};
  SocialForceSettings social_force{};
  ReplaySettings replay{};

  template <class F>
  void visit(F&& f) {
    visit_fields(*this, f);
  }
  template <class F>
  void visit(F&& f) const {
    visit_fields(*this, f);
  }
  template <class S, class F>
  static void visit_fields(S& s, F& f) {
    f("model", s.model);
    f("sees_robot", s.sees_robot);
    f("orca", s.orca);
    f("social_force", s.social_force);
    f("replay", s.replay);
  }
  /// Throws crowdwalk::InvalidInput "<context>.<field>: expected …, got …" (an unknown model or
  /// handover names the choices).
  void validate(const std::string& context = "crowd") const;
  bool operator==(const CrowdModelSettings&) const = default;
};

/// What a model is made from: the people at t = 0 (models other than replay), optional goals per
/// person (reactive models), the recording (replay; its window [start_time, start_time +
/// duration] must lie in the data), d0 (the robot's radius is d0/2; replayed people within d0 of
/// the robot at t = 0 are left out).
struct CrowdModelInput {
  const Crowd* crowd = nullptr;
  std::vector<std::optional<Vector2>> goals{};
  const UcyRecording* recording = nullptr;
  double duration = 0.0;
  double min_separation = 0.5;
};

/// The model named by settings.model (validated first). Throws crowdwalk::InvalidInput for an
/// unknown model, a missing recording, or a replay window outside the data.
[[nodiscard]] std::unique_ptr<CrowdModel> make_crowd_model(const CrowdModelSettings& settings,
                                                           const CrowdModelInput& input);

}  // namespace crowdwalk::crowd
