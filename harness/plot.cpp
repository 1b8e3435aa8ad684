#include "harness/plot.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "harness/atomic_file.hpp"
#include "harness/child_process.hpp"
#include "harness/csv.hpp"

namespace tabv::harness {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

bool run_gnuplot(const fs::path& script, const fs::path& png) {
  const auto log = fs::path(png).replace_extension(".gnuplot.log");
  ChildProcess p({"/usr/bin/gnuplot", script.string()}, log, {.wall_s = 60, .memory_mb = 0});
  const auto outcome = p.wait();
  if (!outcome.ok() || !fs::exists(png)) {
    spdlog::warn("gnuplot failed for {} ({}): {}", png.string(), outcome.describe(),
                 tail_of_file(log));
    return false;
  }
  fs::remove(log);
  return true;
}

std::string header(const std::string& title, const std::string& xl, const std::string& yl,
                   const fs::path& png) {
  std::ostringstream gp;
  gp << "set terminal pngcairo size 900,600 enhanced font 'sans,11'\n"
     << "set output " << quoted(png.string()) << "\n"
     << "set title " << quoted(title) << " noenhanced\n"
     << "set xlabel " << quoted(xl) << "\nset ylabel " << quoted(yl) << "\n"
     << "set grid\nset key outside right top noenhanced\n";
  return gp.str();
}

}  // namespace

bool plot_lines(const LinePlot& plot, const fs::path& png) {
  const auto dat = fs::path(png).replace_extension(".dat");
  const auto gpf = fs::path(png).replace_extension(".gp");
  std::ostringstream data;
  for (const auto& s : plot.series) {
    data << "# " << s.title << "\n";
    for (std::size_t i = 0; i < s.x.size(); ++i)
      data << csv_number(s.x[i]) << " " << csv_number(s.y[i]) << " "
           << (s.err.empty() ? "0" : csv_number(s.err[i])) << "\n";
    data << "\n\n";  // gnuplot data block separator (index)
  }
  write_file_atomically(dat, data.str());
  std::ostringstream gp;
  gp << header(plot.title, plot.xlabel, plot.ylabel, png);
  if (plot.log_x) gp << "set logscale x\n";
  if (plot.log_y) gp << "set logscale y\n";
  gp << "plot ";
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const bool bars = !plot.series[i].err.empty();
    gp << (i ? ", " : "") << quoted(dat.string()) << " index " << i << " using 1:2"
       << (bars ? ":3 with yerrorlines" : " with linespoints") << " lw 2 title "
       << quoted(plot.series[i].title);
  }
  gp << "\n";
  write_file_atomically(gpf, gp.str());
  return !plot.series.empty() && run_gnuplot(gpf, png);
}

bool plot_heatmap(const Heatmap& map, const fs::path& png) {
  const auto dat = fs::path(png).replace_extension(".dat");
  const auto gpf = fs::path(png).replace_extension(".gp");
  // Cells by column/row index with their values, so uneven budget grids draw as even cells
  // labelled with the real budgets, and each cell shows its number as in the paper's Fig. 8.
  std::ostringstream cells;
  for (std::size_t r = 0; r < map.ys.size(); ++r)
    for (std::size_t c = 0; c < map.xs.size(); ++c)
      cells << c << " " << r << " "
            << (std::isnan(map.values[r][c]) ? std::string("NaN") : csv_number(map.values[r][c]))
            << "\n";
  write_file_atomically(dat, cells.str());
  std::ostringstream gp;
  gp << header(map.title, map.xlabel, map.ylabel, png) << "set cblabel " << quoted(map.value_label)
     << "\nset palette defined (0 '#fff5eb', 0.5 '#fd8d3c', 1 '#7f2704')\n"
     << "set datafile missing 'NaN'\nunset key\nset grid noxtics noytics\nset xtics (";
  for (std::size_t c = 0; c < map.xs.size(); ++c)
    gp << (c ? ", " : "") << quoted(csv_number(map.xs[c])) << " " << c;
  gp << ")\nset ytics (";
  for (std::size_t r = 0; r < map.ys.size(); ++r)
    gp << (r ? ", " : "") << quoted(csv_number(map.ys[r])) << " " << r;
  gp << ")\nset xrange [-0.5:" << map.xs.size() - 0.5
     << "]\nset yrange [-0.5:" << map.ys.size() - 0.5 << "]\n"
     << "plot " << quoted(dat.string()) << " using 1:2:3 with image, \\\n"
     << "     '' using 1:2:(sprintf('%.2f', $3)) with labels font 'sans,12'\n";
  write_file_atomically(gpf, gp.str());
  return run_gnuplot(gpf, png);
}

}  // namespace tabv::harness
