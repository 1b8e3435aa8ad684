#pragma once
// The yaw of a viewpoint: the one maximising IG (Supp. 1, "a yaw optimization method similar
// to [FUEL]"). Given each visible target's window of yaws (visibility.hpp), candidate yaws
// reference + k * step (k = 0, +1, -1, +2, -2, ...) are scored by the weight of the windows
// holding them; the best score wins, ties to the smallest |k| (the least turn away from the
// cluster mean), then to +k.

#include <cstdint>
#include <span>

#include "algorithms/viewpoint/visibility.hpp"

namespace tabv::algorithms {

/// `rad` wrapped into (-pi, pi].
[[nodiscard]] double wrap_angle(double rad);

/// Whether `yaw_rad` lies inside `window` (inclusive, with 1e-9 rad slack for rounding).
[[nodiscard]] bool window_contains(const YawWindow& window, double yaw_rad);

/// The best candidate yaw. `weights` is indexed by YawWindow::target; `step_rad` in
/// (0, 2 pi]. Windows that are all full circles (360 deg sensors) give the reference yaw.
[[nodiscard]] YawChoice best_yaw(std::span<const YawWindow> windows,
                                 std::span<const std::int32_t> weights, double reference_yaw_rad,
                                 double step_rad);

}  // namespace tabv::algorithms
