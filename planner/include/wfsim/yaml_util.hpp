#pragma once

// Typed access to YAML nodes that turns every problem into an InputError naming the file, the
// line and the field, and the number format of every YAML file the project writes. Needs
// yaml-cpp, so only the libraries that read or write YAML include it.

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <string>
#include <utility>

#include "wfsim/errors.hpp"

namespace wfsim::yamlutil {

inline std::string where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return file;
  return file + ":" + std::to_string(mark.line + 1);
}

inline YAML::Node loadFile(const std::string& file) {
  try {
    return YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw InputError(file, "cannot open the file");
  } catch (const YAML::ParserException& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
}

inline const YAML::Node require(const std::string& file, const YAML::Node& parent,
                                const std::string& key, const std::string& context) {
  if (!parent.IsMap()) throw InputError(where(file, parent), context + " is not a mapping");
  YAML::Node node = parent[key];
  if (!node) throw InputError(where(file, parent), "missing key '" + key + "' in " + context);
  return node;
}

// The shortest text that reads back as the same double, in YAML's spelling of infinities.
inline std::string formatNumber(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : "0";
}

// A number; NaN never, infinities only when `finite` is false.
inline double number(const std::string& file, const YAML::Node& node, const std::string& field,
                     bool finite = true) {
  if (!node.IsScalar()) throw InputError(where(file, node), "'" + field + "' is not a number");
  try {
    const double v = node.as<double>();
    if (std::isnan(v) || (finite && std::isinf(v))) {
      throw YAML::Exception(YAML::Mark(), "not finite");
    }
    return v;
  } catch (const YAML::Exception&) {
    throw InputError(where(file, node), "'" + field + "' is not a number: '" + node.Scalar() + "'");
  }
}

template <class T = int>
T integer(const std::string& file, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) throw InputError(where(file, node), "'" + field + "' is not an integer");
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(where(file, node),
                     "'" + field + "' is not an integer: '" + node.Scalar() + "'");
  }
}

// A list of two numbers, such as a position.
inline std::pair<double, double> numberPair(const std::string& file, const YAML::Node& node,
                                            const std::string& field) {
  if (!node.IsSequence() || node.size() != 2) {
    throw InputError(where(file, node), "'" + field + "' must be a list of two numbers");
  }
  return {number(file, node[0], field), number(file, node[1], field)};
}

inline std::string text(const std::string& file, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) throw InputError(where(file, node), "'" + field + "' is not a string");
  return node.Scalar();
}

}  // namespace wfsim::yamlutil
