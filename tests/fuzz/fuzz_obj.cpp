// libFuzzer target (issue 15): the Wavefront OBJ reader. Any text is a mesh or an InputError
// naming the line; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "scenarios/input_error.hpp"
#include "scenarios/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)tabv::scenarios::parse_obj(text, "fuzz.obj");
  } catch (const tabv::scenarios::InputError&) {
  }
  return 0;
}
