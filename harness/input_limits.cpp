#include "harness/input_limits.hpp"

#include <cmath>

#include "harness/csv.hpp"
#include "scenarios/input_error.hpp"

namespace tabv::harness {

void require_positive_at_most(double v, double max, const std::string& file,
                              const std::string& key) {
  if (!std::isfinite(v) || !(v > 0.0) || v > max) {
    throw scenarios::InputError(file, key,
                                "must be a finite number in (0, " + csv_number(max) + "], got " +
                                    (std::isnan(v) ? std::string("nan") : csv_number(v)));
  }
}

void require_seed(long long seed, const std::string& file, const std::string& key) {
  if (seed < 0 || seed > kMaxSeed) {
    throw scenarios::InputError(file, key,
                                "must be an integer in [0, 2^53], got " + std::to_string(seed));
  }
}

void require_output_folder(const std::filesystem::path& folder, const std::string& key) {
  std::error_code ec;
  const auto status = std::filesystem::status(folder, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_directory(status)) {
    throw scenarios::InputError("command line", key,
                                folder.string() + " exists and is not a folder");
  }
}

}  // namespace tabv::harness
