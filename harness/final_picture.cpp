#include "harness/final_picture.hpp"

#include <algorithm>
#include <limits>

#include "harness/cutaway.hpp"
#include "harness/render.hpp"

namespace tabv::harness {

void write_final_picture(const EpisodeResult& result, const std::filesystem::path& png) {
  const auto& map = result.stack->map();
  const auto box = result.scene.bounds();
  // Cut above the storey the robot reached highest: a run that stayed downstairs is seen
  // under the cut-away floors above it. Rolling body centres sit 0.1 m above their floor.
  CutawayOptions cut_options;
  double top = -std::numeric_limits<double>::infinity();
  for (const auto& p : result.path) top = std::max(top, p.z());
  if (!result.path.empty()) cut_options.interest_top_m = top;
  const Cutaway cutaway = choose_cutaway(result.scene.mesh, cut_options);
  const double cut = cutaway.cut_above_m;
  Picture picture;
  scenarios::SceneDrawOptions draw;
  draw.cut_above_m = cut;
  draw.translucent_above_m = cutaway.translucent_above_m;
  picture.add_scene(result.scene.mesh, draw);

  // Occupied map cells below the cut: what the robot built, shaded blue (low) to amber (high).
  std::vector<Eigen::Vector3d> cells;
  std::vector<Rgba> colours;
  const double z0 = box.min().z(), z1 = std::max(box.max().z(), z0 + 1e-6);
  for (std::int32_t i = 0; i < map.cell_count(); ++i) {
    if (map.state(i) != algorithms::CellState::kOccupied) continue;
    const Eigen::Vector3d c = map.index_to_coord(i);
    if (c.z() > cut) continue;
    const float h = static_cast<float>((c.z() - z0) / (z1 - z0));
    cells.push_back(c);
    colours.push_back({0.25f + 0.7f * h, 0.45f + 0.2f * h, 0.85f - 0.6f * h, 1.0f});
  }
  if (!cells.empty()) picture.add_voxels(cells, map.resolution(), colours);

  std::vector<Rgba> path_colours;
  for (auto m : result.path_modes) path_colours.push_back(modality_colour(m));
  if (result.path.size() >= 2) picture.add_polyline(result.path, path_colours, 3.0f);
  picture.add_markers({result.scene.home + Eigen::Vector3d(0, 0, 0.05)},
                      {0.90f, 0.12f, 0.15f, 1.0f}, 14.0f, /*on_top=*/true);
  picture.write_png(png);
}

}  // namespace tabv::harness
