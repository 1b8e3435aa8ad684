#pragma once
// Every option of a run (CONTRACTS.md "Options"): the explorer's (algorithms/exploration/
// explorer_options.hpp), the vehicle's physics (vehicle::VehicleParams) and the episode's
// sensing and logging. Keys are dotted paths through the structs' visit lists
// ("bm_mcts.gamma_ig", "replan.interval_s", "vehicle.power_aerial"); the lists drive reading
// (`run --set`, an experiment's [options] and option axes), writing (options.json), the run id
// and `tabvbench options`. Nothing here knows a key by name.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "algorithms/exploration/explorer_options.hpp"
#include "vehicle/model.hpp"

namespace tabv::harness {

/// The episode's own settings: sensing and logging (the world's side of the loop).
struct EpisodeSettings {
  double sense_hz = 10;  ///< sensing rate (issue 5 default)
  double min_scan_translation_m =
      0.1;  ///< skip a scan unless the sensor moved this much (a voxel) ...
  double min_scan_rotation_rad = 0.035;  ///< ... or turned this much (2 deg)
  double trajectory_interval_s = 1.0;    ///< trajectory.csv row spacing, sim s
  double home_tolerance_m = 0.35;        ///< "home" = within this of p_H, rolling and still
  /// The sensor while rolling: false (paper-gaps, corrected), the same sensor and FoV as in flight
  /// (a low sensor's lower half sees the nearby floor); true, the vertical FoV halved about the
  /// horizon (the withdrawn reading, for comparison: it caps a rolling robot's view at ~1.5 m).
  bool halve_rolling_fov = false;

  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("sense_hz", sense_hz, "issue 5: sensing rate, Hz");
    v("min_scan_translation_m", min_scan_translation_m,
      "chosen: a scan needs a voxel of motion ...");
    v("min_scan_rotation_rad", min_scan_rotation_rad, "chosen: ... or 2 deg of turn");
    v("trajectory_interval_s", trajectory_interval_s, "trajectory.csv row spacing, sim s");
    v("home_tolerance_m", home_tolerance_m, "chosen: home = within this of p_H, rolling and still");
    v("halve_rolling_fov", halve_rolling_fov,
      "Supp. 10, paper-gaps: false, the same FoV rolling (true: halved about the horizon)");
  }
};

struct RunOptions {
  algorithms::ExplorerOptions explorer;
  vehicle::VehicleParams vehicle;
  EpisodeSettings episode;

  /// The explorer's groups sit at the top level ("bm_mcts.gamma_ig"), beside "vehicle" and
  /// "episode".
  template <class Visitor>
  void visit(Visitor&& v) {
    explorer.visit(v);
    v("vehicle", vehicle, "the vehicle (Sec. VII-A, paper-gaps)");
    v("episode", episode, "sensing and logging");
  }
};

/// One option as `tabvbench options` lists it.
struct OptionInfo {
  std::string key;
  std::string type;    ///< "number", "integer", "bool", or "one of a, b"
  std::string value;   ///< the value, as text (the canonical form `--set` reads back)
  std::string source;  ///< where the default comes from
};

/// Every option of `options`, in visit order.
[[nodiscard]] std::vector<OptionInfo> list_options(const RunOptions& options = {});

/// Sets one option from its text. Throws std::invalid_argument with a message naming the key
/// for an unknown key or a value of the wrong type or not finite.
void set_option(RunOptions& options, std::string_view key, std::string_view value);

/// key=value pairs (as given) applied in order and validated; returns the options that differ
/// from their defaults, canonical and in visit order (what the run id and options.json use).
/// Throws scenarios::InputError(file, key, problem) for an unknown key or bad value, and
/// (file, "options", problem) when the options together are invalid.
using OptionOverrides = std::vector<std::pair<std::string, std::string>>;
[[nodiscard]] OptionOverrides apply_options(RunOptions& options, const OptionOverrides& overrides,
                                            const std::string& file);

/// Parses "key=value" (`--set`); throws InputError("command line", "--set", ...) otherwise.
[[nodiscard]] std::pair<std::string, std::string> parse_assignment(const std::string& text);

/// Every option's effective value: {"key": value, ...} in visit order (options.json).
[[nodiscard]] nlohmann::ordered_json options_json(const RunOptions& options);

/// A number as option text: its shortest round-trip form (what `--set` and options.json use).
[[nodiscard]] std::string option_number_text(double v);

/// Whether `key` names an option.
[[nodiscard]] bool is_option(std::string_view key);

}  // namespace tabv::harness
