#pragma once

// Typed access to YAML nodes that turns every problem into an InputError naming the file, the
// line and the field.

#include <yaml-cpp/yaml.h>

#include <string>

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

inline double number(const std::string& file, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) throw InputError(where(file, node), "'" + field + "' is not a number");
  try {
    const double v = node.as<double>();
    if (!std::isfinite(v)) throw YAML::Exception(YAML::Mark(), "not finite");
    return v;
  } catch (const YAML::Exception&) {
    throw InputError(where(file, node), "'" + field + "' is not a number: '" + node.Scalar() + "'");
  }
}

inline int integer(const std::string& file, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) throw InputError(where(file, node), "'" + field + "' is not an integer");
  try {
    return node.as<int>();
  } catch (const YAML::Exception&) {
    throw InputError(where(file, node),
                     "'" + field + "' is not an integer: '" + node.Scalar() + "'");
  }
}

inline std::string text(const std::string& file, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) throw InputError(where(file, node), "'" + field + "' is not a string");
  return node.Scalar();
}

}  // namespace wfsim::yamlutil
