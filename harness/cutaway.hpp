#pragma once
// Where a picture of a building cuts it open (issue 2, "Pictures": upper floors cut away or
// translucent so the inside is visible). Found from the mesh alone, so it works for the
// built-in specs and for imported meshes.

#include <limits>

#include "scenarios/mesh.hpp"

namespace tabv::harness {

/// Heights (world z, metres) for scenarios::SceneDrawOptions.
struct Cutaway {
  /// Everything above is clipped away: 60% up the top storey (lowered in 3 cm steps while a
  /// horizontal face lies within 2 cm), so its walls show as sections and its rooms are seen
  /// from above. +inf: nothing to cut (no ceiling over a floor, or an
  /// open top storey).
  double cut_above_m = std::numeric_limits<double>::infinity();
  /// Everything above (and below the cut) is drawn translucent: 60% up the storey with the
  /// largest floor when the top storey's floor is less than half of it (a small entrance
  /// building over a large underground garage, a platform over a hall). +inf otherwise.
  double translucent_above_m = std::numeric_limits<double>::infinity();
};

/// Options of choose_cutaway(); defaults chosen for the built-in scenes (not from the paper).
struct CutawayOptions {
  double significant_fraction = 0.1;  ///< a floor or ceiling covers >= this share of the footprint
  double min_storey_m = 0.3;          ///< a ceiling must be this far above its floor
  double max_roof_m = 0.5;            ///< geometry higher above the top ceiling: an open storey
  double cut_fraction = 0.6;          ///< where in a storey's height the cut lies
  double main_floor_share = 0.5;      ///< top floor smaller than this x the largest: translucent
  /// The highest point of interest (a trajectory's top), world z: storeys whose floor lies
  /// above it are cut away too, so a path on a lower floor is not hidden under the floors
  /// above it. +inf: the whole building.
  double interest_top_m = std::numeric_limits<double>::infinity();
};

/// Storeys are read from the mesh's horizontal faces (winding per mesh.hpp: up-facing faces
/// are floors, down-facing ones ceilings), binned by height to 1 cm: a storey is a
/// significant floor level with the lowest significant ceiling above it. The underside of
/// the whole building is not a ceiling.
[[nodiscard]] Cutaway choose_cutaway(const scenarios::TriangleMesh& mesh,
                                     const CutawayOptions& options = {});

}  // namespace tabv::harness
