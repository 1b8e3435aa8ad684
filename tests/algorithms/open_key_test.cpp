// The grid searches' open-list key (algorithms/paths/open_key.hpp): for finite f, g >= +0 the
// integer order of the keys is the float order (f ascending, then g descending), ties and +0
// included, and g comes back exactly. Against the float comparison itself, on random pairs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "algorithms/paths/open_key.hpp"

namespace tabv::algorithms {
namespace {

bool float_first(float f1, float g1, float f2, float g2) {
  return f1 != f2 ? f1 < f2 : g1 > g2;
}

TEST(OpenKeyTest, OrdersAsTheFloatComparisonDoes) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> wide(0.0f, 500.0f);
  std::uniform_int_distribution<int> coarse(0, 4);  // many exact ties
  std::vector<float> special = {0.0f, std::numeric_limits<float>::denorm_min(),
                                std::numeric_limits<float>::min(), 0.1f, 1.0f, 1e30f};
  auto draw = [&](int mode) {
    if (mode == 0) return wide(rng);
    if (mode == 1) return 0.1f * static_cast<float>(coarse(rng));
    return special[rng() % special.size()];
  };
  int compared = 0;
  for (int q = 0; q < 200000; ++q) {
    const int mode = q % 3;
    const float f1 = draw(mode), g1 = draw(mode), f2 = draw(mode), g2 = draw(mode);
    ASSERT_EQ(open_key(f1, g1) < open_key(f2, g2), float_first(f1, g1, f2, g2))
        << f1 << " " << g1 << " vs " << f2 << " " << g2;
    ASSERT_EQ(open_key(f1, g1) == open_key(f2, g2), f1 == f2 && g1 == g2);
    ASSERT_EQ(open_key_g(open_key(f1, g1)), g1);
    ++compared;
  }
  EXPECT_EQ(compared, 200000);
}

}  // namespace
}  // namespace tabv::algorithms
