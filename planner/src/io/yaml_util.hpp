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
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "io/input_file.hpp"
#include "wfsim/errors.hpp"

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

// YAML is printable Unicode text: valid UTF-8 with no control character but tab and line ends.
// Checked before yaml-cpp sees the text, since its parser can loop forever on invalid bytes (the
// fuzz targets found inputs of 17 bytes that hang yaml-cpp 0.7).
inline void checkYamlText(const std::string& text, const std::string& file) {
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') ++line;
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
        throw InputError(file + ":" + std::to_string(line),
                         "control character " + std::to_string(c) + " in YAML text");
      }
      ++i;
      continue;
    }
    // Lead byte: the sequence length and the smallest code point it may encode.
    const int n = c >= 0xC2 && c <= 0xDF   ? 2
                  : c >= 0xE0 && c <= 0xEF ? 3
                  : c >= 0xF0 && c <= 0xF4 ? 4
                                           : 0;
    bool ok = n > 0 && i + n <= text.size();
    unsigned code = n == 2 ? c & 0x1F : n == 3 ? c & 0x0F : c & 0x07;
    for (int k = 1; ok && k < n; ++k) {
      const auto d = static_cast<unsigned char>(text[i + k]);
      ok = (d & 0xC0) == 0x80;
      code = (code << 6) | (d & 0x3F);
    }
    ok = ok && !(n == 3 && (code < 0x800 || (code >= 0xD800 && code <= 0xDFFF))) &&
         !(n == 4 && (code < 0x10000 || code > 0x10FFFF));
    if (!ok) throw InputError(file + ":" + std::to_string(line), "the text is not valid UTF-8");
    i += static_cast<std::size_t>(n);
  }
}

// The line of a second document's start, or 0: a "---" marker after content, or content after a
// "..." marker. Document markers stand at column 0, so the lines tell.
inline int secondDocumentLine(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  bool content = false, ended = false;
  auto marker = [&](const char* m) {
    return line.rfind(m, 0) == 0 &&
           (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
  };
  while (std::getline(in, line)) {
    ++lineNo;
    if (marker("---")) {
      if (content || ended) return lineNo;
      content = true;  // what follows the marker on its line belongs to the first document
      continue;
    }
    if (marker("...")) {
      ended = true;
      continue;
    }
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    if (line[0] == '%' && !content) continue;  // a directive
    if (ended) return lineNo;
    content = true;
  }
  return 0;
}

// One YAML document from text, with unique keys; `file` names it in messages. Not YAML::LoadAll:
// it loops forever on some malformed input (a stray '}', found by the fuzz targets).
inline YAML::Node loadText(const std::string& text, const std::string& file) {
  checkYamlText(text, file);
  if (const int line = secondDocumentLine(text)) {
    throw InputError(file + ":" + std::to_string(line), "a second YAML document");
  }
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(file, std::string("YAML error: ") + e.what());
  }
  checkUniqueKeys(file, doc);
  return doc;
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

// A block mapping's key at `indent`, with its ':' (the value follows on the same line or the
// next). A key whose text is longer than YAML allows a simple key (1024 characters, yaml-cpp
// refuses more) is written in the explicit form, "? KEY" and ":" on a line of its own.
inline std::string mappingKey(const std::string& indent, const std::string& name) {
  constexpr std::size_t kSimpleKeyLimit = 1000;  // with room for the quotes and the ':'
  const std::string key = quoted(name);
  if (key.size() <= kSimpleKeyLimit) return indent + key + ":";
  return indent + "? " + key + "\n" + indent + ":";
}

}  // namespace wfsim::yamlutil
