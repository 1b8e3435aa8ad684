#pragma once
// The energy/time meter (issue 5, Sec. IV-B/VII-A): integrates P_M x dt over every physics
// step in the modality the vehicle was REALLY in (contracts: energy_used, time_used,
// ground_time, air_time, mode_switches, collisions in summary.csv), counts falls, and holds
// the failure status the episode reads (inside geometry, fell through the floor).
// Plain data in, plain data out: no Bullet.

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "vehicle/contact_report.hpp"
#include "vehicle/model.hpp"

namespace tabv::vehicle {

/// Whether the simulated vehicle is still in a valid state. Sticky once not kOk.
enum class VehicleStatus : std::uint8_t {
  kOk,
  kInsideGeometry,    ///< the body centre ended inside solid building geometry
  kFellThroughFloor,  ///< the body dropped below the scene's bounding box
};

[[nodiscard]] const char* to_string(VehicleStatus s);  // "ok", "inside_geometry", ...

/// How contacts become counted collisions (chosen values).
struct MeterOptions {
  /// A wall/ceiling contact counts when the body approached it faster than this (m/s),
  /// so resting against a wall or brushing it does not.
  double collision_min_speed_mps = 0.05;
  /// A new collision needs this long without any wall/ceiling contact first (s), so one
  /// impact (with its bounces and scraping) counts once.
  double collision_debounce_s = 0.5;
  /// Throws std::invalid_argument naming a negative or non-finite field.
  void validate() const;
};

/// Everything the meter has counted: the summary.csv columns it feeds.
struct MeterReading {
  double energy_used = 0.0;    ///< sum of P_M x dt (energy units, or J with Watts)
  double ground_time_s = 0.0;  ///< time on the wheels
  double air_time_s = 0.0;     ///< time airborne, including take-offs, landings and falls
  int take_offs = 0;
  int landings = 0;
  int falls = 0;       ///< ground contact lost while rolling (rolled off an edge)
  int collisions = 0;  ///< debounced wall/ceiling impacts
  VehicleStatus status = VehicleStatus::kOk;
  std::string status_message;  ///< what failed, where and when (empty while kOk)

  [[nodiscard]] double time_used_s() const { return ground_time_s + air_time_s; }
  /// Take-offs plus landings (paper-gaps "Metrics").
  [[nodiscard]] int mode_switches() const { return take_offs + landings; }
  [[nodiscard]] bool ok() const { return status == VehicleStatus::kOk; }
};

class Meter {
 public:
  /// Throws std::invalid_argument on bad params (VehicleParams::validate) or options.
  explicit Meter(const VehicleParams& params, MeterOptions options = {});

  /// One physics step of `dt_s` spent in `real` modality: energy += P_M x dt.
  void record_step(Modality real, double dt_s);
  void record_take_off() { ++reading_.take_offs; }
  void record_landing() { ++reading_.landings; }
  void record_fall() { ++reading_.falls; }
  /// Counts a collision when a wall/ceiling contact (is_collision_contact) appears after
  /// collision_debounce_s without one, approached faster than collision_min_speed_mps.
  /// `velocity_before` is the body's velocity before the step (m/s); `time_s` the sim time.
  void observe_contacts(const ContactReport& contacts, const Eigen::Vector3d& velocity_before,
                        double time_s);
  /// Records a failure (the first one sticks) with a message naming what, where, when.
  void fail(VehicleStatus status, const std::string& message);

  [[nodiscard]] const MeterReading& reading() const { return reading_; }
  [[nodiscard]] double power(Modality m) const {
    return m == Modality::kTerrestrial ? power_terrestrial_ : power_aerial_;
  }

 private:
  double power_terrestrial_;
  double power_aerial_;
  VehicleParams params_;  ///< the wheels' size classifies contacts (is_collision_contact)
  MeterOptions options_;
  MeterReading reading_;
  double last_wall_contact_s_ = -1e300;
};

}  // namespace tabv::vehicle
