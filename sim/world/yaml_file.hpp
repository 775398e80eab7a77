// Reading YAML input files (scenarios, suites, tolerances): the one way bevsim loads a YAML file
// and reports a bad field, as `file:line: field: why`. Defined in sim/world/scenario.cpp.
// Only sim/world, agent/ and tools/ may include this (it includes yaml-cpp).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

namespace bevsim {

// Loads a YAML document. Throws bevsim::Error naming the file when it is missing, a folder,
// unreadable, has a syntax error (with its line), is empty, or has a mapping that holds the same
// key twice or a key that is not a plain name (yaml-cpp would keep one of two equal keys silently).
YAML::Node load_yaml_file(const std::string& path);

// The 1-based line of a node, for messages (1 when the node has no position).
int yaml_line(const YAML::Node& node);

// Whether a scalar is a decimal integer with a leading zero ("010", "-07"): yaml-cpp reads it as
// octal (8), where a reader (and YAML 1.2) would see 10, so bevsim refuses it.
inline bool octal_looking_integer(const std::string& s) {
  const std::size_t start = !s.empty() && (s[0] == '-' || s[0] == '+') ? 1 : 0;
  return s.size() > start + 1 && s[start] == '0' &&
         s.find_first_not_of("0123456789", start) == std::string::npos;
}

// Why a YAML integer scalar is refused for its syntax, or "" when it is a plain decimal: yaml-cpp
// also reads "0x10" (hex, 16) and "010" (octal, 8), where floats and the CLI take neither, so
// bevsim takes decimal integers only, everywhere.
inline std::string integer_syntax_problem(const std::string& s) {
  if (octal_looking_integer(s)) return "'" + s + "' has a leading zero, which yaml-cpp reads as octal; write it without";
  const std::size_t start = !s.empty() && (s[0] == '-' || s[0] == '+') ? 1 : 0;
  if (s.size() > start + 1 && s[start] == '0' && (s[start + 1] == 'x' || s[start + 1] == 'X' || s[start + 1] == 'o'))
    return "'" + s + "' is not a decimal integer (hex and octal prefixes are not taken); write it in decimal";
  return "";
}

// A YAML mapping being read, with the file name for messages.
class YamlReader {
 public:
  YamlReader(std::string file, YAML::Node node) : file_(std::move(file)), node_(std::move(node)) {}

  // Throws bevsim::Error "file:line: field: why", with the line of `at` (or of this mapping).
  [[noreturn]] void fail(const YAML::Node& at, const std::string& field,
                         const std::string& why) const;
  [[noreturn]] void fail(const std::string& field, const std::string& why) const;

  void require_map(const std::string& what) const;
  // Rejects keys that are not in `known`, so that a typo never passes silently.
  void only_keys(const std::set<std::string>& known, const std::string& prefix = "") const;
  bool has(const std::string& key) const;
  YAML::Node at(const std::string& key) const { return node_[key]; }

  // The scalar at `key` as T, or `fallback` when the key is absent (`has` refuses a null one). A
  // number is also checked to be finite.
  template <class T>
  T get(const std::string& key, const std::string& field, const T& fallback) const {
    if (!has(key)) return fallback;
    return scalar<T>(node_[key], field);
  }
  // `node` (a scalar) as T; fails naming `field` otherwise.
  template <class T>
  T scalar(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar())
      fail(n, field, std::string("expected ") + type_name<T>() + ", not a list or mapping");
    T value{};
    if constexpr (std::is_integral_v<T>) {
      if (const std::string why = integer_syntax_problem(n.Scalar()); !why.empty()) fail(n, field, why);
    }
    try {
      value = n.as<T>();
    } catch (const YAML::Exception&) {
      if constexpr (std::is_floating_point_v<T>) {
        // yaml-cpp refuses a number beyond the double range ("1e400") as if it were not one.
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(n.Scalar().c_str(), &end);
        if (!n.Scalar().empty() && *end == '\0' && errno == ERANGE && std::isinf(v))
          fail(n, field, "'" + n.Scalar() + "' is too large for a double");
      }
      fail(n, field, "cannot read '" + n.Scalar() + "' as " + type_name<T>());
    }
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(value)) fail(n, field, "'" + n.Scalar() + "' is not a finite number");
      // 1e-400 reads as 0 (or a denormal): a value this small was not meant.
      if (value != 0 && std::fabs(value) < std::numeric_limits<double>::min())
        fail(n, field, "'" + n.Scalar() + "' is too small for a double");
      if (value == 0 && n.Scalar().find_first_of("123456789") < n.Scalar().find_first_of("eE"))
        fail(n, field, "'" + n.Scalar() + "' is too small for a double (it would read as 0)");
    }
    return value;
  }
  // A number at `key` within [lo, hi] (`unit` for the message, e.g. " s"), or `fallback`.
  double number_in(const std::string& key, const std::string& field, double fallback, double lo,
                   double hi, const std::string& unit) const;
  // A string or a list of strings at `key` (empty when absent).
  std::vector<std::string> strings(const std::string& key, const std::string& field) const;

  const std::string& file() const { return file_; }
  const YAML::Node& node() const { return node_; }

 private:
  template <class T>
  static const char* type_name() {
    if constexpr (std::is_same_v<T, bool>) return "true or false";
    if constexpr (std::is_integral_v<T>) return "an integer";
    if constexpr (std::is_floating_point_v<T>) return "a number";
    return "a string";
  }
  std::string file_;
  YAML::Node node_;
};

}  // namespace bevsim
