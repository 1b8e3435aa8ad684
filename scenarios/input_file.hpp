#pragma once
// Reading a user's input file with the limits of the README's "Input limits": a regular file
// (not a directory, a device or a pipe), at most a stated size, and, for TOML, nesting no
// deeper than a stated depth. Each refusal is an InputError naming the file and key, raised
// before any byte of it is parsed, so that a hostile file costs neither a crash nor gigabytes.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace tabv::scenarios {

/// Largest spec file (scene or experiment TOML), bytes: built-in specs are under 20 KB.
inline constexpr std::size_t kMaxSpecBytes = std::size_t{4} << 20;
/// Largest mesh file (Wavefront OBJ), bytes.
inline constexpr std::size_t kMaxMeshBytes = std::size_t{256} << 20;
/// Deepest TOML nesting accepted: dotted key or table-header segments, plus inline arrays and
/// tables within a value. The built-in specs nest at most 4 deep.
inline constexpr int kMaxTomlDepth = 32;

/// The checks of read_input_file without reading: returns the file's size.
std::size_t check_input_file(const std::filesystem::path& file, const std::string& key,
                             std::size_t max_bytes);

/// The whole of `file` as text. Throws InputError(file, key, ...) when it does not exist, is
/// not a regular file (say which: a directory, a device...), is larger than `max_bytes`, or
/// cannot be read.
[[nodiscard]] std::string read_input_file(const std::filesystem::path& file,
                                          const std::string& key, std::size_t max_bytes);

/// The deepest nesting of `toml_text` (see kMaxTomlDepth), measured without parsing: a line's
/// key or header path counts its unquoted dots, a value its unquoted brackets and braces.
[[nodiscard]] int toml_nesting_depth(std::string_view toml_text);

/// Throws InputError(file, "toml", ...) when toml_nesting_depth(toml_text) > kMaxTomlDepth.
void check_toml_nesting(std::string_view toml_text, const std::string& file);

}  // namespace tabv::scenarios
