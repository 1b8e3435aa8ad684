#pragma once
// A scene's ceiling for a budget (issue 12): the coverage of the best preset route from home
// back home within the energy and time budgets (harness/ceiling_route.hpp), flown or rolled at
// full speed. The sensor is swept along the route kinematically (no tracking error, no
// acceleration, the heading along the route: a generous bound) and scanned at the episode's
// sensing rate into a map like the robot's; coverage is the episode's (CONTRACTS.md). Each
// modality's tour is the best of four waypoint lattices (2.5, 3.5, 4.5, 6 m: dense covers rooms
// thoroughly, sparse covers more per metre when the budget is short); the best of the aerial
// tour (every storey), the rolled tour (home's floor) and the two in turn is the ceiling. It is
// the best route of this family, not a proof of optimality: a planner above it found a better
// route (say so where one does).

#include <cstdint>
#include <filesystem>
#include <string>

#include "harness/ceiling_route.hpp"
#include "harness/run_options.hpp"

namespace tabv::harness {

struct CeilingResult {
  vehicle::Modality modality = vehicle::Modality::kAerial;
  double coverage = 0.0;
  double length_m = 0.0;            ///< of the route flown or rolled
  double time_s = 0.0;              ///< length / v_max, plus a take-off and a landing when flown
  double energy = 0.0;              ///< P_M x time (take-off and landing metered aerial)
  double waypoint_spacing_m = 0.0;  ///< of the best tour's lattice
};

struct Ceiling {
  CeilingResult aerial, terrestrial;
  /// Rolled on home's floor with a share of the budget (0.3, 0.5 or 0.7; the best), back home,
  /// then flown with the rest (each on the lattice best for its modality alone): a bound for
  /// bimodal planners where rolling pays.
  CeilingResult bimodal;
  [[nodiscard]] const CeilingResult& best() const {
    const CeilingResult& single = aerial.coverage >= terrestrial.coverage ? aerial : terrestrial;
    return bimodal.coverage > single.coverage ? bimodal : single;
  }
};

/// The ceiling of `scene` (a built-in name or a spec path) at `scene_seed` for the budgets,
/// with the run options' sensor rate, map resolution and vehicle. `sensor` empty: the scene's.
/// Throws scenarios::InputError for an unknown scene or sensor.
[[nodiscard]] Ceiling compute_ceiling(const std::string& scene, std::uint64_t scene_seed,
                                      double energy, double time_s, const std::string& sensor = "",
                                      const RunOptions& options = {});

/// ceiling.csv's header and rows for one cell (scene, seed, budgets): the flown, rolled, bimodal
/// routes and the best ("ceiling"), columns scene,scene_seed,energy_budget,time_budget,route,
/// coverage,length_m,time_s,energy.
[[nodiscard]] std::string ceiling_csv_header();
[[nodiscard]] std::string ceiling_csv_rows(const std::string& scene, std::uint64_t scene_seed,
                                           double energy, double time_s, const Ceiling& c);

/// report_dir/ceiling.csv (atomically): the ceiling of every scene, scene seed and budget of
/// report_dir/cells.csv (one cell each, whatever the planners), for the ceiling section of
/// report.md and paper.md (harness/ceiling_markdown.hpp). 30-60 s per large-house cell on one
/// core; with jobs > 1, up to that many cells at once, each in a forked child (the caller must
/// be single-threaded; the rows are the same, in the same order). Nothing is written when
/// cells.csv lacks its scene or budget columns. Throws std::runtime_error naming the cell when a
/// child fails.
void write_ceilings(const std::filesystem::path& report_dir, int jobs = 1);

struct CeilingCommandOptions {
  std::string scene;
  std::uint64_t scene_seed = 1;
  double energy = 900, time = 900;
  std::string sensor;
};

/// `tabvbench ceiling`: prints one CSV table (header, then the aerial and terrestrial routes
/// and the best). Returns the exit status.
int run_ceiling_command(const CeilingCommandOptions& options);

}  // namespace tabv::harness
