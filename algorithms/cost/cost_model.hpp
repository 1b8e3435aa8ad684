#pragma once
// The energy and time cost model of Sec. IV-B, eq. (3)-(4), for M in {T, A, (T+A)/2}.

#include <cstdint>

namespace tabv::algorithms {

/// The modality a cost is computed in (Sec. IV-B): terrestrial, aerial, or the average
/// modality (T+A)/2 used for the guidance path, whose speed, yaw rate and power are the
/// means of the two.
enum class CostModality : std::uint8_t { kTerrestrial, kAerial, kAverage };

[[nodiscard]] const char* to_string(CostModality m);  // "T", "A", "(T+A)/2"

/// Vehicle parameters of the cost model. Defaults: PARAMETERS.md "Vehicle and cost model"
/// (Sec. VII-A); yaw rates are not given by the paper: 1.0 rad/s per
/// ../shared/notes/paper-gaps.md (FUEL uses 60 deg/s).
struct VehicleCostParams {
  double power_terrestrial = 1.0;           ///< P_T, energy units / s (Sec. VII-A)
  double power_aerial = 7.0;                ///< P_A, energy units / s (Sec. VII-A)
  double speed_terrestrial_mps = 0.5;       ///< v_T,max, m/s (Sec. VII-A)
  double speed_aerial_mps = 1.0;            ///< v_A,max, m/s (Sec. VII-A)
  double yaw_rate_terrestrial_radps = 1.0;  ///< omega_T,max, rad/s (not given; paper-gaps)
  double yaw_rate_aerial_radps = 1.0;       ///< omega_A,max, rad/s (not given; paper-gaps)
  /// How (T+A)/2 is read (Sec. V-C: "we set M = (T+A)/2"; the paper gives no formula). false:
  /// a modality with the mean speed, yaw rate and power (v = 0.75 m/s, P = 4: 5.33 energy and
  /// 1.33 s per metre). true: the mean of the two modalities' time and energy per metre (the
  /// harmonic mean of the speeds and yaw rates, the power weighted by time: v = 0.67 m/s,
  /// P = 3: 4.5 energy and 1.5 s per metre). Set by PlannerCommonOptions::mean_cost_average.
  bool mean_cost_average = false;

  /// Throws std::invalid_argument naming the first non-positive field.
  void validate() const;

  /// Calls v(name, field) for every field (loading, validation, run records).
  template <class Visitor>
  void visit(Visitor&& v) {
    v("power_terrestrial", power_terrestrial, "P_T, energy units / s (Sec. VII-A)");
    v("power_aerial", power_aerial, "P_A, energy units / s (Sec. VII-A)");
    v("speed_terrestrial_mps", speed_terrestrial_mps, "v_T,max, m/s (Sec. VII-A)");
    v("speed_aerial_mps", speed_aerial_mps, "v_A,max, m/s (Sec. VII-A)");
    v("yaw_rate_terrestrial_radps", yaw_rate_terrestrial_radps, "omega_T,max, rad/s (not given; paper-gaps)");
    v("yaw_rate_aerial_radps", yaw_rate_aerial_radps, "omega_A,max, rad/s (not given; paper-gaps)");
  }
};

/// Time (s) and energy (energy units) of a move.
struct Cost {
  double time_s = 0.0;
  double energy = 0.0;

  Cost& operator+=(const Cost& o) {
    time_s += o.time_s;
    energy += o.energy;
    return *this;
  }
  friend Cost operator+(Cost a, const Cost& b) { return a += b; }
};

/// Minimum angle between two yaws, in [0, pi] rad: dyaw of eq. (3).
[[nodiscard]] double yaw_difference(double a_rad, double b_rad);

/// Eq. (3)-(4) over VehicleCostParams.
class CostModel {
 public:
  /// Throws std::invalid_argument on bad parameters (VehicleCostParams::validate).
  explicit CostModel(const VehicleCostParams& params = {});

  [[nodiscard]] const VehicleCostParams& params() const { return params_; }
  [[nodiscard]] double power(CostModality m) const;           ///< P_M, energy units / s
  [[nodiscard]] double speed_mps(CostModality m) const;       ///< v_M,max
  [[nodiscard]] double yaw_rate_radps(CostModality m) const;  ///< omega_M,max

  /// Eq. (3): T = max(length / v_M, dyaw / omega_M), s. `length_m` >= 0, dyaw in rad.
  [[nodiscard]] double time_s(double length_m, double dyaw_rad, CostModality m) const;
  /// Eq. (3) and (4): time and E = P_M * T.
  [[nodiscard]] Cost move(double length_m, double dyaw_rad, CostModality m) const;
  /// Eq. (4) for a known duration: E = P_M * T.
  [[nodiscard]] double energy_for(double time_s, CostModality m) const { return power(m) * time_s; }

 private:
  VehicleCostParams params_;
};

}  // namespace tabv::algorithms
