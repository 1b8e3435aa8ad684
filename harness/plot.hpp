#pragma once
// Plots through gnuplot (Debian's gnuplot-nox, pngcairo terminal): the data go to a .dat file,
// the commands to a .gp file beside the PNG, so every figure can be re-made or restyled by
// hand with `gnuplot file.gp`.

#include <filesystem>
#include <string>
#include <vector>

namespace tabv::harness {

/// One line of a line plot: x, y and an optional symmetric error bar.
struct Series {
  std::string title;
  std::vector<double> x, y, err;  ///< err empty: no error bars
};

struct LinePlot {
  std::string title, xlabel, ylabel;
  bool log_x = false, log_y = false;
  std::vector<Series> series;
};

/// A grid of values over two parameters (Fig. 8(a)-(b)); NaN cells are drawn empty.
struct Heatmap {
  std::string title, xlabel, ylabel, value_label;
  std::vector<double> xs, ys;               ///< column and row coordinates
  std::vector<std::vector<double>> values;  ///< values[row][column]
};

/// Writes `png` (and .dat/.gp beside it). Returns false, with a warning logged, if gnuplot
/// fails or is missing: a report without a picture is still a report.
bool plot_lines(const LinePlot& plot, const std::filesystem::path& png);
bool plot_heatmap(const Heatmap& map, const std::filesystem::path& png);

}  // namespace tabv::harness
