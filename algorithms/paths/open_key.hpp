#pragma once
// The open-list order of the grid searches (VoxelAstar, BimodalSearch) as one integer: smaller f
// first, on equal f the larger g (deeper first). For finite f, g >= +0 the IEEE bit patterns
// order as the values do, so comparing keys decides exactly as `f != o.f ? f < o.f : g > o.g`
// would, and a heap keyed on it makes the same moves without float compares in its sift loops
// (the voxel A*'s hot spot: tests/algorithms/open_key_test.cpp).

#include <bit>
#include <cstdint>

namespace tabv::algorithms {

/// f's bits above the complement of g's: a smaller key comes first. f, g finite and >= +0.
[[nodiscard]] constexpr std::uint64_t open_key(float f, float g) {
  return static_cast<std::uint64_t>(std::bit_cast<std::uint32_t>(f)) << 32 |
         static_cast<std::uint32_t>(~std::bit_cast<std::uint32_t>(g));
}

/// The g an open_key was made with.
[[nodiscard]] constexpr float open_key_g(std::uint64_t key) {
  return std::bit_cast<float>(~static_cast<std::uint32_t>(key & 0xffffffffu));
}

}  // namespace tabv::algorithms
