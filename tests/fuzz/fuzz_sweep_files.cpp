// libFuzzer target (issue 15): the readers of a sweep folder, a run's summary.csv and a
// manifest.json. The first byte picks the reader. summary.csv: parse_csv and parse_summary_row
// reject bad text with std::invalid_argument (read_run_folder turns it into "damaged"); a
// manifest is an InputError. Anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "harness/csv.hpp"
#include "harness/manifest.hpp"
#include "harness/summary_row.hpp"
#include "scenarios/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 2 == 0) {
    try {
      const tabv::harness::CsvTable t = tabv::harness::parse_csv(text);
      for (const auto& row : t.rows) (void)tabv::harness::parse_summary_row(t.header, row);
    } catch (const std::invalid_argument&) {
    }
  } else {
    try {
      (void)tabv::harness::parse_manifest(text, "fuzz.json");
    } catch (const tabv::scenarios::InputError&) {
    }
  }
  return 0;
}
