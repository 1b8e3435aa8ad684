#pragma once
// An axis-aligned box of OctoMap keys (inclusive bounds): the region an update touched.

// OcTreeKey.h uses uint16_t and size_t without including their headers.
#include <cstddef>
#include <cstdint>
// clang-format off
#include <octomap/OcTreeKey.h>
// clang-format on

#include <algorithm>

namespace tabv::algorithms {

/// Inclusive key bounds [min, max] per axis; `empty()` until the first `extend`.
struct KeyBox {
  octomap::OcTreeKey min{0, 0, 0};
  octomap::OcTreeKey max{0, 0, 0};
  bool is_empty = true;

  [[nodiscard]] bool empty() const { return is_empty; }

  void extend(const octomap::OcTreeKey& key) {
    if (is_empty) {
      min = key;
      max = key;
      is_empty = false;
      return;
    }
    for (unsigned i = 0; i < 3; ++i) {
      min[i] = std::min(min[i], key[i]);
      max[i] = std::max(max[i], key[i]);
    }
  }

  [[nodiscard]] bool contains(const octomap::OcTreeKey& key) const {
    return !is_empty && key[0] >= min[0] && key[0] <= max[0] && key[1] >= min[1] &&
           key[1] <= max[1] && key[2] >= min[2] && key[2] <= max[2];
  }

  /// Whether two boxes share at least one key.
  [[nodiscard]] bool overlaps(const KeyBox& other) const {
    if (is_empty || other.is_empty) return false;
    for (unsigned i = 0; i < 3; ++i)
      if (max[i] < other.min[i] || other.max[i] < min[i]) return false;
    return true;
  }
};

}  // namespace tabv::algorithms
