#include "vehicle/meter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tabv::vehicle {

const char* to_string(VehicleStatus s) {
  switch (s) {
    case VehicleStatus::kOk:
      return "ok";
    case VehicleStatus::kInsideGeometry:
      return "inside_geometry";
    case VehicleStatus::kFellThroughFloor:
      return "fell_through_floor";
  }
  return "unknown";
}

void MeterOptions::validate() const {
  const auto check = [](const char* name, double v) {
    if (!std::isfinite(v) || v < 0.0)
      throw std::invalid_argument(std::string("MeterOptions.") + name + " = " + std::to_string(v) +
                                  " must be finite and >= 0");
  };
  check("collision_min_speed_mps", collision_min_speed_mps);
  check("collision_debounce_s", collision_debounce_s);
}

Meter::Meter(const VehicleParams& params, MeterOptions options)
    : power_terrestrial_(params.power_terrestrial),
      power_aerial_(params.power_aerial),
      params_(params),
      options_(options) {
  params.validate();
  options_.validate();
}

void Meter::record_step(Modality real, double dt_s) {
  if (!std::isfinite(dt_s) || dt_s < 0.0)
    throw std::invalid_argument("Meter::record_step: dt_s = " + std::to_string(dt_s) +
                                " must be finite and >= 0");
  // Eq. (4) applied to what happened: E = P_M x T per step in the real modality M.
  reading_.energy_used += power(real) * dt_s;
  (real == Modality::kTerrestrial ? reading_.ground_time_s : reading_.air_time_s) += dt_s;
}

void Meter::observe_contacts(const ContactReport& contacts, const Eigen::Vector3d& velocity_before,
                             double time_s) {
  double approach_mps = -1.0;  // fastest approach over this step's wall/ceiling contacts
  bool wall = false;
  for (const ContactPoint& c : contacts.points) {
    if (!is_collision_contact(c, params_)) continue;
    wall = true;
    approach_mps = std::max(approach_mps, -velocity_before.dot(c.normal));
  }
  if (!wall) return;
  const bool fresh = time_s - last_wall_contact_s_ >= options_.collision_debounce_s;
  last_wall_contact_s_ = time_s;
  if (fresh && approach_mps > options_.collision_min_speed_mps) ++reading_.collisions;
}

void Meter::fail(VehicleStatus status, const std::string& message) {
  if (status == VehicleStatus::kOk || reading_.status != VehicleStatus::kOk) return;
  reading_.status = status;
  reading_.status_message = message;
}

}  // namespace tabv::vehicle
