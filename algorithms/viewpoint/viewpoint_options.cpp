#include "algorithms/viewpoint/viewpoint_options.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tabv::algorithms {
namespace {

template <class T>
[[noreturn]] void reject(const char* name, T value, const char* expected) {
  std::ostringstream msg;
  msg << "viewpoint option " << name << " must be " << expected << ", got " << value;
  throw std::invalid_argument(msg.str());
}

void require_positive(const char* name, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) reject(name, value, "positive and finite");
}

void require_non_negative(const char* name, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) reject(name, value, "non-negative and finite");
}

void require_fraction(const char* name, double value) {
  if (!(value >= 0.0 && value <= 1.0)) reject(name, value, "in [0, 1]");
}

}  // namespace

void ViewpointOptions::validate() const {
  require_positive("aerial_radius_min_m", aerial_radius_min_m);
  require_positive("aerial_radius_max_m", aerial_radius_max_m);
  if (aerial_radius_max_m < aerial_radius_min_m)
    reject("aerial_radius_max_m", aerial_radius_max_m, ">= aerial_radius_min_m");
  if (aerial_rings < 1) reject("aerial_rings", aerial_rings, ">= 1");
  if (!(aerial_azimuth_half_range_deg >= 0.0 && aerial_azimuth_half_range_deg <= 180.0))
    reject("aerial_azimuth_half_range_deg", aerial_azimuth_half_range_deg, "in [0, 180]");
  require_positive("aerial_azimuth_step_deg", aerial_azimuth_step_deg);
  if (aerial_height_layers < 1) reject("aerial_height_layers", aerial_height_layers, ">= 1");
  require_non_negative("aerial_height_step_m", aerial_height_step_m);
  require_fraction("min_normal_xy", min_normal_xy);
  require_non_negative("terrestrial_radius_m", terrestrial_radius_m);
  require_non_negative("terrestrial_min_spacing_m", terrestrial_min_spacing_m);
  require_non_negative("terrestrial_sensor_height_m", terrestrial_sensor_height_m);
  if (!(yaw_step_deg > 0.0 && yaw_step_deg <= 360.0))
    reject("yaw_step_deg", yaw_step_deg, "in (0, 360]");
  if (down_sample < 1) reject("down_sample", down_sample, ">= 1");
  if (min_visible_cells < 0) reject("min_visible_cells", min_visible_cells, ">= 0");
  require_fraction("coverage_target", coverage_target);
  require_fraction("min_gain_fraction", min_gain_fraction);
}

}  // namespace tabv::algorithms
