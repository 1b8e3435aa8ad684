#pragma once
// Which modalities a planner, and the motion planner that follows it, may use.

#include <cstdint>

#include "vehicle/model.hpp"

namespace tabv::algorithms {

/// Which viewpoints and motions a planner may use (Supp. 8.2 restricts BM-MCTS with these).
/// The planner registry gives each planner its set; the explorer restricts the motion planner
/// to it.
enum class ModalitySet : std::uint8_t {
  kBimodal,          ///< AS and HS viewpoints, each moved to in its own modality (Sec. V)
  kAerialOnly,       ///< AS viewpoints, aerial motion only (`uav-only`, `fuel`)
  kTerrestrialOnly,  ///< the terrestrial viewpoints of HS, terrestrial motion (`ugv-only`)
};

/// Whether a vehicle restricted to `set` may be in modality `m` (view from, move in).
[[nodiscard]] constexpr bool allows(ModalitySet set, vehicle::Modality m) {
  return set == ModalitySet::kBimodal ||
         (set == ModalitySet::kAerialOnly) == (m == vehicle::Modality::kAerial);
}

}  // namespace tabv::algorithms
