#pragma once
// What the episode asks of the vehicle at each physics step: one sample of the planned
// trajectory to track, and the modality it wants (issue 5, "Commands").
//
// Contract:
//   - Positions are of the body centre (world frame, metres); the sensor sits
//     VehicleParams::sensor_mount_z_m() above it along body z. While rolling the centre is
//     VehicleParams::rest_height_m() above the ground, and the z of a terrestrial command is
//     ignored.
//   - `mode` is the modality wanted. The vehicle's real modality follows it through real
//     transitions: kAerial while rolling starts a take-off (rotor spin-up, a vertical climb,
//     then tracking); kTerrestrial while flying starts a landing straight down (tracking the
//     command's x, y) that ends when the wheels have settled on whatever surface is below.
//     Both transitions take simulated time and are metered as aerial (paper-gaps).
//   - track_position = true: track position + velocity (+ acceleration feedforward) and yaw.
//     Terrestrial tracking is nonholonomic (Supp. 2): while the reference moves, the vehicle
//     heads along the reference velocity and turns at the path's curvature (from velocity and
//     acceleration); `yaw` and `yaw_rate` only steer it while the reference is at rest (turn
//     in place). `backward`: the reference rolls backward (the body faces away from its
//     velocity; a differential drive rolls both ways). track_position = false: follow `velocity`
//     (terrestrial: its component along the heading) and `yaw_rate` only.
//   - Speeds, accelerations and yaw rates above VehicleParams' limits are clipped to them.

#include <Eigen/Core>

#include "vehicle/model.hpp"

namespace tabv::vehicle {

struct Command {
  Modality mode = Modality::kTerrestrial;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< body centre, m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< m/s, world frame
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< m/s^2 (aerial feedforward)
  double yaw = 0.0;                                        ///< rad about world z
  double yaw_rate = 0.0;                                   ///< rad/s (feedforward)
  bool track_position = true;
  bool backward = false;  ///< terrestrial tracking: drive backward (see above)

  /// Hold `position` and `yaw` in `mode`.
  [[nodiscard]] static Command hold(Modality mode, const Eigen::Vector3d& position, double yaw) {
    Command c;
    c.mode = mode;
    c.position = position;
    c.yaw = yaw;
    return c;
  }
  /// Velocity command: move at `velocity` and turn at `yaw_rate`, no position tracking.
  [[nodiscard]] static Command move(Modality mode, const Eigen::Vector3d& velocity,
                                    double yaw_rate = 0.0) {
    Command c;
    c.mode = mode;
    c.velocity = velocity;
    c.yaw_rate = yaw_rate;
    c.track_position = false;
    return c;
  }
};

}  // namespace tabv::vehicle
