#include "crowdwalk/crowd/crowd_model_settings.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/core/random.hpp"
#include "crowdwalk/crowd/constant_velocity_model.hpp"
#include "crowdwalk/crowd/reactive_crowd.hpp"
#include "crowdwalk/crowd/replay_crowd.hpp"

namespace crowdwalk::crowd {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) list += (i == 0 ? "" : ", ") + names[i];
  return list;
}

const std::vector<std::string>& handover_names() {
  static const std::vector<std::string> names{"none", "orca", "social-force"};
  return names;
}

std::unique_ptr<Steering> make_steering(const CrowdModelSettings& s, const std::string& name) {
  if (name == "orca") return std::make_unique<OrcaSteering>(s.orca);
  if (name == "social-force") return std::make_unique<SocialForceSteering>(s.social_force);
  return nullptr;
}

double person_radius(const CrowdModelSettings& s, const std::string& name) {
  return name == "orca" ? s.orca.radius : s.social_force.radius;
}

}  // namespace

const std::vector<std::string>& crowd_model_names() {
  static const std::vector<std::string> names{"constant-velocity", "orca", "social-force", "replay"};
  return names;
}

UcyPlacement ReplaySettings::placement(double min_initial_distance) const {
  UcyPlacement p;
  p.time = start_time;
  if (!auto_anchor) p.world_anchor = anchor;
  p.placed_anchor = placed_anchor;
  if (!auto_rotation) p.rotation = rotation;
  p.min_initial_distance = min_initial_distance;
  return p;
}

namespace {
constexpr double kMaxSeededStarts = 9007199254740992.0;  // 2^53
}  // namespace

ReplaySettings ReplaySettings::seeded() const {
  ReplaySettings out = *this;
  out.start_time_spread = 0.0;
  out.lateral_spread = 0.0;
  if (start_time_spread == 0.0 && lateral_spread == 0.0) return out;
  Random random(seed);
  if (start_time_spread > 0.0) {
    const double steps = std::floor(start_time_spread / start_time_step + 1e-9);
    const double j = std::min(steps, std::floor(random.uniform() * (steps + 1.0)));
    out.start_time = start_time + j * start_time_step;
  }
  if (lateral_spread > 0.0) out.placed_anchor.y() += random.uniform(-lateral_spread, lateral_spread);
  return out;
}

void CrowdModelSettings::validate(const std::string& context) const {
  const auto& names = crowd_model_names();
  require(std::find(names.begin(), names.end(), model) != names.end(),
          context + ".model: expected one of " + joined(names) + ", got '" + model + "'");
  orca.validate(context + ".orca");
  social_force.validate(context + ".social_force");
  const std::string r = context + ".replay";
  require(std::isfinite(replay.start_time), r + ".start_time: expected a finite number, got " +
                                                format_double(replay.start_time));
  require(replay.anchor.allFinite(), r + ".anchor: expected finite numbers");
  require(replay.placed_anchor.allFinite(), r + ".placed_anchor: expected finite numbers");
  require(std::isfinite(replay.rotation), r + ".rotation: expected a finite number, got " + format_double(replay.rotation));
  const auto& handovers = handover_names();
  require(std::find(handovers.begin(), handovers.end(), replay.handover) != handovers.end(),
          r + ".handover: expected one of " + joined(handovers) + ", got '" + replay.handover + "'");
  require(std::isfinite(replay.handover_distance) && replay.handover_distance >= 0.0,
          r + ".handover_distance: expected a finite number >= 0, got " + format_double(replay.handover_distance));
  for (const auto& [name, value] : {std::pair{".start_time_spread", replay.start_time_spread},
                                    std::pair{".lateral_spread", replay.lateral_spread}}) {
    require(std::isfinite(value) && value >= 0.0, r + name + ": expected a finite number >= 0, got " + format_double(value));
  }
  require(std::isfinite(replay.start_time_step) && replay.start_time_step > 0.0,
          r + ".start_time_step: expected a finite number > 0, got " + format_double(replay.start_time_step));
  // seeded() draws the start index from one uniform double (53 bits): more starts than 2^53 cannot
  // all be drawn, and a step so small that spread / step overflows would give an infinite start.
  require(replay.start_time_spread / replay.start_time_step <= kMaxSeededStarts,
          r + ".start_time_step: expected a step giving at most 2^53 starts in start_time_spread (spread / step <= " +
              format_double(kMaxSeededStarts) + "), got spread " + format_double(replay.start_time_spread) +
              " s and step " + format_double(replay.start_time_step) + " s");
  if (model == "replay") {
    require(!replay.file.empty(), r + ".file: expected the path of a UCY recording with model replay, got nothing");
  }
}

std::unique_ptr<CrowdModel> make_crowd_model(const CrowdModelSettings& settings, const CrowdModelInput& input) {
  settings.validate();
  if (settings.model == "replay") {
    require(input.recording != nullptr, "crowd.replay.file: expected a UCY recording, got none");
    // Every seed's window must lie in the data: [start_time, start_time + spread + duration].
    require_replay_window(*input.recording, settings.replay.start_time,
                          settings.replay.start_time_spread + input.duration);
    const ReplaySettings window = settings.replay.seeded();
    ReplayHandover handover;
    handover.steering = make_steering(settings, settings.replay.handover);
    handover.distance = settings.replay.handover_distance;
    handover.sees_robot = settings.sees_robot;
    handover.radius = person_radius(settings, settings.replay.handover);
    return std::make_unique<ReplayCrowd>(*input.recording, window.placement(input.min_separation),
                                         std::move(handover));
  }
  const Crowd empty;
  const Crowd& crowd = input.crowd != nullptr ? *input.crowd : empty;
  if (settings.model == "constant-velocity") return std::make_unique<ConstantVelocityModel>(crowd);
  return std::make_unique<ReactiveCrowd>(crowd, make_steering(settings, settings.model), settings.sees_robot,
                                         person_radius(settings, settings.model), input.goals);
}

}  // namespace crowdwalk::crowd
