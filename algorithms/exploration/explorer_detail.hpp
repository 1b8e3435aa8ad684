#pragma once
// What explorer.cpp (the decisions) and explorer_return.cpp (the way home) share: internal to
// the explorer, not part of its interface.

#include <chrono>
#include <cmath>
#include <tuple>

#include "algorithms/viewpoint/viewpoint.hpp"

namespace tabv::algorithms::explorer_detail {

using Clock = std::chrono::steady_clock;

// A landing that outlasts its trajectory's landing hold is waited for this much longer, sim s
// (the vehicle settles on its wheels; chosen). A way home that lands must hold it back.
inline constexpr double kLandingWaitS = 3.0;

// Wall time, for the decision records only: nothing decides by it (determinism).
inline double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// A viewpoint by its cluster, strategy and position (to the millimetre): the planner's index
// into a filtered set would name another viewpoint once one before it is left out.
inline std::tuple<int, int, long, long, long> viewpoint_key(int cluster_id, Strategy strategy,
                                                            const Viewpoint& v) {
  return {cluster_id, static_cast<int>(strategy), std::lround(v.position.x() * 1000.0),
          std::lround(v.position.y() * 1000.0), std::lround(v.position.z() * 1000.0)};
}

}  // namespace tabv::algorithms::explorer_detail
