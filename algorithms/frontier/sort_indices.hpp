#pragma once
// Sorting cell indices (non-negative int32) ascending: an LSD radix sort (three 11-bit
// digits) for the thousands of indices a frontier update sorts per frame, std::sort for
// short lists.

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace tabv::algorithms {

/// Sorts non-negative indices ascending (the result std::sort would give).
inline void sort_indices(std::vector<std::int32_t>& v) {
  if (v.size() < 512) {
    std::sort(v.begin(), v.end());
    return;
  }
  constexpr int kBits = 11;
  constexpr std::uint32_t kMask = (1u << kBits) - 1;
  std::vector<std::int32_t> tmp(v.size());
  for (int shift = 0; shift < 32; shift += kBits) {
    std::array<std::uint32_t, (1u << kBits) + 1> count{};
    for (const std::int32_t x : v) ++count[((static_cast<std::uint32_t>(x) >> shift) & kMask) + 1];
    if (count[1] == v.size()) continue;  // every digit zero: already in order for this pass
    for (std::size_t i = 1; i < count.size(); ++i) count[i] += count[i - 1];
    for (const std::int32_t x : v)
      tmp[count[(static_cast<std::uint32_t>(x) >> shift) & kMask]++] = x;
    v.swap(tmp);
  }
}

}  // namespace tabv::algorithms
