#include "harness/run_options.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <type_traits>

#include "scenarios/input_error.hpp"

namespace tabv::harness {
namespace {

// The names of the enums a visit list holds (what `--set` reads and options.json writes).
template <class E>
struct EnumNames;
template <>
struct EnumNames<algorithms::IgSource> {
  static constexpr std::pair<const char*, algorithms::IgSource> kEntries[] = {
      {"visible_frontiers", algorithms::IgSource::kVisibleFrontiers},
      {"marginal_gain", algorithms::IgSource::kMarginalGain}};
};
template <>
struct EnumNames<algorithms::BackpropagationRule> {
  static constexpr std::pair<const char*, algorithms::BackpropagationRule> kEntries[] = {
      {"algorithm2", algorithms::BackpropagationRule::kAlgorithm2},
      {"discounted_leaf", algorithms::BackpropagationRule::kDiscountedLeaf},
      {"discounted_average", algorithms::BackpropagationRule::kDiscountedAverage}};
};

// Walks a visit list depth first: nested structs (those with a visit of their own) add their
// name to the key; every other field is a leaf handed to `leaf(key, field, source)`.
template <class Leaf>
struct Walker {
  std::string prefix;
  Leaf& leaf;

  template <class T>
  void operator()(const char* name, T& field, const char* source) {
    const std::string key = prefix.empty() ? std::string(name) : prefix + "." + name;
    if constexpr (requires { field.visit(std::declval<Walker&>()); }) {
      Walker sub{key, leaf};
      field.visit(sub);
    } else {
      leaf(key, field, source);
    }
  }
};

template <class Leaf>
void walk(RunOptions& options, Leaf&& leaf) {
  Walker<std::remove_reference_t<Leaf>> w{"", leaf};
  options.visit(w);
}

template <class T>
std::string text_of(const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    return v ? "true" : "false";
  } else if constexpr (std::is_enum_v<T>) {
    for (const auto& [name, e] : EnumNames<T>::kEntries)
      if (e == v) return name;
    return "?";
  } else if constexpr (std::is_floating_point_v<T>) {
    return option_number_text(v);
  } else {
    return std::to_string(v);
  }
}

template <class T>
std::string type_of() {
  if constexpr (std::is_same_v<T, bool>) {
    return "bool";
  } else if constexpr (std::is_enum_v<T>) {
    std::string s = "one of";
    for (const auto& [name, e] : EnumNames<T>::kEntries)
      s += std::string(s.size() > 6 ? ", " : " ") + name;
    return s;
  } else if constexpr (std::is_floating_point_v<T>) {
    return "number";
  } else {
    return "integer";
  }
}

template <class T>
void parse_into(T& field, std::string_view text, const std::string& key) {
  auto bad = [&](const std::string& why) {
    throw std::invalid_argument("option " + key + " = '" + std::string(text) + "': " + why);
  };
  if constexpr (std::is_same_v<T, bool>) {
    if (text == "true")
      field = true;
    else if (text == "false")
      field = false;
    else
      bad("must be true or false");
  } else if constexpr (std::is_enum_v<T>) {
    for (const auto& [name, e] : EnumNames<T>::kEntries)
      if (text == name) {
        field = e;
        return;
      }
    bad("must be " + type_of<T>());
  } else {
    T v{};
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size())
      bad(std::string("must be ") +
          (std::is_floating_point_v<T> ? "a number" : "an integer in range"));
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(v)) bad("must be finite");
    }
    field = v;
  }
}

template <class T>
nlohmann::ordered_json json_of(const T& v) {
  if constexpr (std::is_enum_v<T>)
    return text_of(v);
  else
    return v;
}

}  // namespace

std::string option_number_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);  // shortest round trip
  return std::string(buf, r.ptr);
}

void EpisodeSettings::validate() const {
  auto check = [](const char* name, double v) {
    if (!std::isfinite(v) || v <= 0.0)
      throw std::invalid_argument(std::string("episode.") + name + " = " + option_number_text(v) +
                                  " must be > 0");
  };
  check("sense_hz", sense_hz);
  check("min_scan_translation_m", min_scan_translation_m);
  check("min_scan_rotation_rad", min_scan_rotation_rad);
  check("trajectory_interval_s", trajectory_interval_s);
  check("home_tolerance_m", home_tolerance_m);
}

std::vector<OptionInfo> list_options(const RunOptions& options) {
  RunOptions copy = options;
  std::vector<OptionInfo> out;
  walk(copy, [&](const std::string& key, auto& field, const char* source) {
    using T = std::remove_cvref_t<decltype(field)>;
    out.push_back({key, type_of<T>(), text_of(field), source});
  });
  return out;
}

void set_option(RunOptions& options, std::string_view key, std::string_view value) {
  bool found = false;
  walk(options, [&](const std::string& k, auto& field, const char*) {
    if (k != key) return;
    found = true;
    parse_into(field, value, k);
  });
  if (!found)
    throw std::invalid_argument("unknown option '" + std::string(key) +
                                "' (tabvbench options lists them)");
}

bool is_option(std::string_view key) {
  RunOptions o;
  bool found = false;
  walk(o, [&](const std::string& k, auto&, const char*) { found = found || k == key; });
  return found;
}

OptionOverrides apply_options(RunOptions& options, const OptionOverrides& overrides,
                              const std::string& file) {
  for (const auto& [key, value] : overrides) {
    try {
      set_option(options, key, value);
    } catch (const std::invalid_argument& e) {
      throw scenarios::InputError(file, key, e.what());
    }
  }
  try {
    options.explorer.validate();
    options.vehicle.validate();
    options.episode.validate();
  } catch (const std::invalid_argument& e) {
    throw scenarios::InputError(file, "options", e.what());
  }
  const auto defaults = list_options();
  const auto now = list_options(options);
  OptionOverrides differing;
  for (std::size_t i = 0; i < now.size(); ++i)
    if (now[i].value != defaults[i].value) differing.emplace_back(now[i].key, now[i].value);
  return differing;
}

std::pair<std::string, std::string> parse_assignment(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw scenarios::InputError("command line", "--set", "'" + text + "' is not KEY=VALUE");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

nlohmann::ordered_json options_json(const RunOptions& options) {
  RunOptions copy = options;
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  walk(copy, [&](const std::string& key, auto& field, const char*) { j[key] = json_of(field); });
  return j;
}

}  // namespace tabv::harness
