#pragma once

// Typed access to YAML nodes that turns every problem into an InputError naming the file, the
// line and the field, and the number format of every YAML file the project writes. Needs
// yaml-cpp, so only the libraries that read or write YAML include it.

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "wfsim/errors.hpp"
#include "wfsim/input_file.hpp"

namespace wfsim::yamlutil {

inline std::string where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return file;
  return file + ":" + std::to_string(mark.line + 1);
}

// The name of a mapping key; a key that is a list or a mapping is an input error.
inline std::string keyText(const std::string& file, const YAML::Node& key) {
  if (!key.IsScalar()) throw InputError(where(file, key), "a key must be a plain name");
  return key.Scalar();
}

// Refuses a key that appears twice in one mapping, anywhere in the tree.
inline void checkUniqueKeys(const std::string& file, const YAML::Node& node) {
  if (node.IsSequence()) {
    for (const YAML::Node& child : node) checkUniqueKeys(file, child);
  } else if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : node) {
      if (kv.first.IsScalar() && !seen.insert(kv.first.Scalar()).second) {
        throw InputError(where(file, kv.first), "duplicate key '" + kv.first.Scalar() + "'");
      }
      checkUniqueKeys(file, kv.first);
      checkUniqueKeys(file, kv.second);
    }
  }
}

// One YAML document from text, with unique keys; `file` names it in messages.
inline YAML::Node loadText(const std::string& text, const std::string& file) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(file, std::string("YAML error: ") + e.what());
  }
  if (docs.size() > 1) throw InputError(where(file, docs[1]), "a second YAML document");
  if (docs.empty()) return YAML::Node();
  checkUniqueKeys(file, docs.front());
  return docs.front();
}

// Whole YAML files the project reads are at most this large.
inline constexpr std::uintmax_t kMaxYamlBytes = std::uintmax_t{1} << 30;

inline YAML::Node loadFile(const std::string& file) {
  return loadText(readRegularFile(file, kMaxYamlBytes), file);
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

// A string as YAML reads it back unchanged: plain when it is a simple name that YAML cannot take
// for a null, a boolean or a number, double-quoted with escapes otherwise.
inline std::string quoted(const std::string& s) {
  auto simple = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.' || c == '/';
  };
  bool plain =
      !s.empty() && ((s[0] >= 'a' && s[0] <= 'z') || (s[0] >= 'A' && s[0] <= 'Z') || s[0] == '_');
  for (char c : s) plain = plain && simple(c);
  if (plain) {
    std::string lower;
    for (char c : s) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    for (const char* word : {"null", "true", "false", "yes", "no", "on", "off", "y", "n"}) {
      plain = plain && lower != word;
    }
  }
  if (plain) return s;
  std::string out = "\"";
  auto escape = [&](unsigned code) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "\\u%04X", code);
    out += buf;
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    const auto next = [&](std::size_t k) {
      return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0u;
    };
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7F) {
      escape(c);
    } else if (c == 0xC2 && next(1) == 0x85) {  // NEL, a line break to YAML
      escape(0x85);
      i += 1;
    } else if (c == 0xE2 && next(1) == 0x80 && (next(2) == 0xA8 || next(2) == 0xA9)) {
      escape(next(2) == 0xA8 ? 0x2028 : 0x2029);  // line and paragraph separators
      i += 2;
    } else if (c == 0xEF && next(1) == 0xBB && next(2) == 0xBF) {  // a byte order mark
      escape(0xFEFF);
      i += 2;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

}  // namespace wfsim::yamlutil
