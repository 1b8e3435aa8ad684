#pragma once
// Small scene specs for the scenarios tests, and a matcher-free way to expect an InputError
// naming a key.

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "scenarios/input_error.hpp"

namespace tabv::test {

/// A 6 x 4 x 2.5 m single-storey room, home in the middle; `top` goes before the first table
/// (top-level keys, [params]), `extra` is appended.
inline std::string room_spec(const std::string& extra = "", const std::string& top = "") {
  return "home = [3.0, 2.0, 0.0]\n" + top +
         "[footprint]\nsize = [6.0, 4.0]\n"
         "[[floors]]\nheight = 2.5\n" +
         extra;
}

/// A 6 x 6 m two-storey building: floor 1 at 2.2 m with a stairwell void over x in [1, 4.3].
inline std::string two_floor_spec(const std::string& staircase_extra = "",
                                  const std::string& extra = "") {
  return "home = [5.0, 5.0, 0.0]\n"
         "[footprint]\nsize = [6.0, 6.0]\n"
         "[[floors]]\nheight = 2.0\n"
         "[[floors]]\nheight = 2.0\nslab = 0.2\nvoids = [{ min = [1.0, 0.5], max = [4.3, 1.5] }]\n"
         "[[staircases]]\nstart = [1.0, 1.0]\ndirection = \"+x\"\nsteps = 11\nrun = 0.3\n" +
         staircase_extra + extra;
}

/// Runs `f`, expects an InputError whose key is `key` and whose problem contains `problem`.
inline void expect_input_error(const std::function<void()>& f, const std::string& key,
                               const std::string& problem = "") {
  try {
    f();
    ADD_FAILURE() << "expected InputError for key " << key;
  } catch (const scenarios::InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
  }
}

}  // namespace tabv::test
