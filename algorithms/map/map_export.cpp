#include "algorithms/map/map_export.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>

namespace tabv::algorithms {
namespace {

/// Debian's liboctomap is built with its debug messages on: writeBinary prints "Writing N
/// nodes to output stream... done." to stderr, which would land in every run's log and
/// between the CLI's own lines. The file descriptor is pointed at /dev/null while it writes
/// (a process-wide redirection: another thread's stderr in those few ms is lost too).
class QuietStderr {
 public:
  QuietStderr() {
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    if (null >= 0) ::close(null);
  }
  ~QuietStderr() {
    std::fflush(stderr);
    if (saved_ < 0) return;
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace

std::unique_ptr<octomap::OcTree> to_octree(const OccupancyGrid& grid) {
  auto tree = std::make_unique<octomap::OcTree>(grid.resolution());
  const OccupancyGridOptions& o = grid.options();
  tree->setProbHit(o.prob_hit);
  tree->setProbMiss(o.prob_miss);
  tree->setClampingThresMin(o.clamping_thres_min);
  tree->setClampingThresMax(o.clamping_thres_max);
  tree->setOccupancyThres(o.occupancy_thres);
  for (std::int32_t i = 0; i < grid.cell_count(); ++i) {
    if (!grid.is_known(i)) continue;
    tree->setNodeValue(grid.index_to_key(i), grid.log_odds(i), /*lazy_eval=*/true);
  }
  tree->updateInnerOccupancy();
  tree->prune();
  return tree;
}

void write_octomap_bt(const OccupancyGrid& grid, std::ostream& out) {
  const std::unique_ptr<octomap::OcTree> tree = to_octree(grid);
  bool written = false;
  {
    const QuietStderr quiet;
    written = tree->writeBinary(out);
  }
  if (!written || !out) throw std::runtime_error("cannot write the OctoMap .bt stream");
}

}  // namespace tabv::algorithms
