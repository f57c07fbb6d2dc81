#include "crowdwalk/crowd/perception.hpp"

#include <cmath>
#include <string>

#include "crowdwalk/core/error.hpp"

namespace crowdwalk::crowd {

void PerceptionSettings::validate() const {
  require(!std::isnan(fov_radius) && fov_radius >= 0.0,
          "PerceptionSettings::fov_radius: expected a number >= 0 (inf allowed), got " + format_double(fov_radius));
  require(std::isfinite(position_error_bound) && position_error_bound >= 0.0,
          "PerceptionSettings::position_error_bound: expected a finite number >= 0, got " +
              format_double(position_error_bound));
  require(std::isfinite(velocity_error_bound) && velocity_error_bound >= 0.0,
          "PerceptionSettings::velocity_error_bound: expected a finite number >= 0, got " +
              format_double(velocity_error_bound));
}

void perceive(std::span<const Person> people, const Vector2& robot_com, const PerceptionSettings& settings,
              Random& random, std::vector<PerceivedPerson>& out) {
  out.clear();
  const bool position_noise = settings.position_error_bound > 0.0;
  const bool velocity_noise = settings.velocity_error_bound > 0.0;
  for (const Person& person : people) {
    // Draw before the FoV test so that the draws do not depend on the robot's position.
    const Vector2 position_error =
        position_noise ? random.uniform_in_disc(settings.position_error_bound) : Vector2::Zero().eval();
    const Vector2 velocity_error =
        velocity_noise ? random.uniform_in_disc(settings.velocity_error_bound) : Vector2::Zero().eval();
    if ((person.position - robot_com).norm() > settings.fov_radius) continue;
    out.push_back(PerceivedPerson{person.id, person.position + position_error, person.velocity + velocity_error,
                                  settings.position_error_bound, settings.velocity_error_bound});
  }
}

std::vector<PerceivedPerson> perceive(std::span<const Person> people, const Vector2& robot_com,
                                      const PerceptionSettings& settings, Random& random) {
  std::vector<PerceivedPerson> out;
  out.reserve(people.size());
  perceive(people, robot_com, settings, random, out);
  return out;
}

}  // namespace crowdwalk::crowd
