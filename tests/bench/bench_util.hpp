#pragma once

// Reading the results CSV back in the bench tests.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace wfsim::testing {

using CsvRow = std::map<std::string, std::string>;

// Splits one line with RFC 4180 quoting.
inline std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

struct Csv {
  std::string record;  // the sweep record bench writes first ("# wfsim bench ..."), if any
  std::vector<std::string> header;
  std::vector<CsvRow> rows;
  int malformed = 0;  // lines whose field count differs from the header's
};

inline Csv readCsv(const std::filesystem::path& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return csv;
  if (!line.empty() && line[0] == '#') {
    csv.record = line;
    if (!std::getline(in, line)) return csv;
  }
  csv.header = splitCsv(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> f = splitCsv(line);
    if (f.size() != csv.header.size()) {
      ++csv.malformed;
      continue;
    }
    CsvRow row;
    for (std::size_t i = 0; i < f.size(); ++i) row[csv.header[i]] = f[i];
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

inline std::string runKey(const CsvRow& r) {
  return r.at("map") + "," + r.at("layout") + "," + r.at("agents") + "," + r.at("seed") + "," +
         r.at("algorithm");
}

// The row without the columns that depend on the machine's speed.
inline std::string deterministicPart(const CsvRow& r) {
  std::string text;
  for (const auto& [column, value] : r) {
    if (column == "runtime" || column == "wall_time") continue;
    text += column + "=" + value + ";";
  }
  return text;
}

inline std::size_t countLines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

inline std::string joined(const std::vector<std::string>& items, const std::string& sep = ",") {
  std::string text;
  for (const std::string& s : items) text += (text.empty() ? "" : sep) + s;
  return text;
}

}  // namespace wfsim::testing
