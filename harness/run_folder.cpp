#include "harness/run_folder.hpp"

#include <exception>
#include <fstream>

#include "harness/csv.hpp"

namespace tabv::harness {
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

RunFolder read_run_folder(const fs::path& run_dir, const std::string& run_id) {
  RunFolder f;
  const fs::path marker = run_dir / kRunMarker;
  if (!fs::is_regular_file(marker)) return f;
  f.finished = true;
  f.status = slurp(marker);
  while (!f.status.empty() && (f.status.back() == '\n' || f.status.back() == '\r'))
    f.status.pop_back();
  const fs::path summary = run_dir / "summary.csv";
  if (!fs::is_regular_file(summary)) {
    f.damage = "missing";
    return f;
  }
  try {
    const CsvTable table = parse_csv(slurp(summary));
    if (table.rows.size() != 1) {
      f.damage = "holds " + std::to_string(table.rows.size()) + " rows, not one";
      return f;
    }
    SummaryRow row = parse_summary_row(table.header, table.rows[0]);
    if (row.run_id != run_id) {
      f.damage = "its run_id '" + row.run_id + "' is not the folder's";
      return f;
    }
    f.row = std::move(row);
  } catch (const std::exception& e) {
    f.damage = e.what();
  }
  return f;
}

bool is_safe_run_id(const std::string& id) {
  return !id.empty() && id.size() <= 255 && id != "." && id != ".." &&
         id.find_first_of(std::string("/\\\0", 3)) == std::string::npos;
}

}  // namespace tabv::harness
