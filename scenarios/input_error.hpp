#pragma once
// Bad user input (CONTRACTS.md: exit status 2, one line naming file, key and problem).
// Thrown by every loader; caught once, in harness/main.cpp.

#include <stdexcept>
#include <string>

namespace tabv::scenarios {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string key, std::string problem)
      : std::runtime_error(file + ": " + key + ": " + problem),
        file_(std::move(file)),
        key_(std::move(key)),
        problem_(std::move(problem)) {}

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] const std::string& key() const { return key_; }
  [[nodiscard]] const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  std::string key_;
  std::string problem_;
};

}  // namespace tabv::scenarios
