// libFuzzer target (issue 15): the scene spec reader. Its promise: any text is either a spec or
// an InputError naming the file and key; anything else (a crash, another exception, a hang)
// is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scenarios/input_error.hpp"
#include "scenarios/spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)tabv::scenarios::parse_scene_spec(text, "fuzz.toml", 1, "/nonexistent");
  } catch (const tabv::scenarios::InputError&) {
  }
  return 0;
}
