#include "vehicle/tabv.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tabv::vehicle {
namespace {

const TabvOptions& validated(const TabvOptions& o) {
  if (!std::isfinite(o.inside_check_interval_s) || o.inside_check_interval_s <= 0.0)
    throw std::invalid_argument(
        "TabvOptions.inside_check_interval_s = " + std::to_string(o.inside_check_interval_s) +
        " must be finite and > 0");
  if (!std::isfinite(o.fell_through_margin_m) || o.fell_through_margin_m < 0.0)
    throw std::invalid_argument(
        "TabvOptions.fell_through_margin_m = " + std::to_string(o.fell_through_margin_m) +
        " must be finite and >= 0");
  return o;
}

void require_finite_command(const Command& c) {
  const auto check = [](const char* name, bool finite) {
    if (!finite) throw std::invalid_argument(std::string("Command.") + name + " is not finite");
  };
  check("position", c.position.allFinite());
  check("velocity", c.velocity.allFinite());
  check("acceleration", c.acceleration.allFinite());
  check("yaw", std::isfinite(c.yaw));
  check("yaw_rate", std::isfinite(c.yaw_rate));
}

std::string where(const Eigen::Vector3d& p, double t) {
  std::ostringstream s;
  s << "body centre at (" << p.x() << ", " << p.y() << ", " << p.z() << ") m, t = " << t << " s";
  return s.str();
}

}  // namespace

TabvStart Tabv::on_ground(const Eigen::Vector3d& ground_point, double yaw,
                          const VehicleParams& params) {
  TabvStart s;
  s.pose = Eigen::Translation3d(ground_point + Eigen::Vector3d(0, 0, params.rest_height_m())) *
           Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  s.modality = Modality::kTerrestrial;
  return s;
}

TabvStart Tabv::in_air(const Eigen::Vector3d& position, double yaw) {
  TabvStart s;
  s.pose = Eigen::Translation3d(position) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  s.modality = Modality::kAerial;
  return s;
}

Tabv::Tabv(scenarios::World& world, const TabvStart& start, const TabvOptions& options)
    : options_(validated(options)),
      body_(world, options.params, start.pose, options.body),
      controller_(options.params, options.controller,
                  start.modality == Modality::kAerial ? Phase::kFlying : Phase::kRolling,
                  body_.state()),
      meter_(options.params, options.meter),
      gravity_(body_.gravity()) {
  body_.set_upright_lock(start.modality == Modality::kTerrestrial);
  inside_check_every_ =
      std::max(1L, std::lround(options_.inside_check_interval_s / body_.step_s()));
}

VehicleStatus Tabv::step(const Command& command) {
  require_finite_command(command);
  const double dt = body_.step_s();
  const RigidState before = body_.state();
  const Actuation a = controller_.actuate(command, before, body_.contacts(), gravity_, dt);
  body_.set_upright_lock(a.upright_lock);
  body_.apply_force(a.force);
  body_.apply_torque(a.torque);
  const Modality during = controller_.modality();  // the real modality of this step

  body_.step();
  time_s_ += dt;
  ++steps_;

  const RigidState after = body_.state();
  std::optional<double> probe;
  if (controller_.wants_ground_probe(body_.contacts())) {
    const TransitionOptions& t = options_.controller.transitions;
    probe = body_.ground_distance(options_.params.wheel_radius_m +
                                  std::max(t.land_slow_height_m, t.fall_drop_m) + 0.5);
  }
  controller_.observe(after, body_.contacts(), probe, dt);
  const PhaseEvents events = controller_.take_events();
  for (int i = 0; i < events.take_offs; ++i) meter_.record_take_off();
  for (int i = 0; i < events.landings; ++i) meter_.record_landing();
  for (int i = 0; i < events.falls; ++i) meter_.record_fall();
  meter_.record_step(during, dt);
  meter_.observe_contacts(body_.contacts(), before.linear_velocity, time_s_);
  check_failures();
  return meter_.reading().status;
}

VehicleStatus Tabv::run_for(const Command& command, double duration_s) {
  if (!std::isfinite(duration_s) || duration_s < 0.0)
    throw std::invalid_argument("Tabv::run_for: duration_s = " + std::to_string(duration_s) +
                                " must be finite and >= 0");
  const long n = std::lround(duration_s / body_.step_s());
  for (long i = 0; i < n; ++i) step(command);
  return meter_.reading().status;
}

void Tabv::check_failures() {
  if (!meter_.reading().ok()) return;
  const Eigen::Vector3d p = body_.state().position;
  const double floor_z = body_.world_bounds().min().z() - options_.fell_through_margin_m;
  if (p.z() < floor_z) {
    meter_.fail(VehicleStatus::kFellThroughFloor,
                "vehicle fell through the floor: " + where(p, time_s_) +
                    " is below z = " + std::to_string(floor_z) + " (scene bounding box minus " +
                    std::to_string(options_.fell_through_margin_m) + " m)");
  } else if (steps_ % inside_check_every_ == 0) {
    // Two consecutive positive checks: a single one can be a grazing ray on an edge.
    inside_strikes_ = body_.centre_inside_geometry() ? inside_strikes_ + 1 : 0;
    if (inside_strikes_ >= 2)
      meter_.fail(VehicleStatus::kInsideGeometry,
                  "vehicle inside solid geometry: " + where(p, time_s_) +
                      " (5 or more of 6 axis rays first hit a back face; check the mesh winding "
                      "if this is a free point)");
  }
  if (!meter_.reading().ok()) spdlog::error("{}", meter_.reading().status_message);
}

VehicleState Tabv::state() const {
  VehicleState s;
  s.time_s = time_s_;
  s.body = body_.state();
  s.phase = controller_.phase();
  s.modality = controller_.modality();
  return s;
}

Eigen::Isometry3d Tabv::sensor_pose() const {
  return body_.state().pose() * Eigen::Translation3d(0.0, 0.0, options_.params.sensor_mount_z_m());
}

}  // namespace tabv::vehicle
