#include "harness/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <string>

namespace tabv::harness {

std::filesystem::path temp_path_for(const std::filesystem::path& path) {
  return path.string() + ".tmp." + std::to_string(::getpid());
}

void commit_temp_file(const std::filesystem::path& temp, const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw std::runtime_error("cannot rename " + temp.string() + " to " + path.string());
  }
}

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write) {
  const auto temp = temp_path_for(path);
  try {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + temp.string());
    write(out);
    out.flush();
    if (!out) throw std::runtime_error("write failed: " + temp.string());
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(temp, ec);  // never leave a half-written temp behind
    throw;
  }
  commit_temp_file(temp, path);
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  write_file_atomically(path,
                        [&](std::ostream& out) { out.write(content.data(), content.size()); });
}

}  // namespace tabv::harness
