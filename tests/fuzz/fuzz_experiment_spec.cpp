// libFuzzer target (issue 15): the experiment spec reader (grid, limits, options). Any text is
// an experiment or an InputError; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness/experiment_spec.hpp"
#include "harness/sweep.hpp"
#include "scenarios/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const tabv::harness::ExperimentVocabulary vocabulary = tabv::harness::default_vocabulary();
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)tabv::harness::parse_experiment_spec(std::move(text), "/nonexistent/fuzz.toml",
                                               vocabulary);
  } catch (const tabv::scenarios::InputError&) {
  }
  return 0;
}
