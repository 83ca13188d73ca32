#include "wfsim/endpoint_map.hpp"

#include <charconv>
#include <sstream>

#include "io/input_file.hpp"
#include "wfsim/errors.hpp"

namespace wfsim {

namespace {

std::string at(const std::string& file, int line) {
  return file + ":" + std::to_string(line);
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  return lines;
}

bool wholeNumber(const std::string& s, int& v) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() && v >= 0;
}

// The grid rows lines[first ..] of `width` cells each; `parking` and `task` are the symbols of
// the two kinds of endpoint.
EndpointMap parseGrid(const std::string& file, const std::vector<std::string>& lines,
                      std::size_t first, int width, int height, char parking, char task) {
  EndpointMap m;
  if (static_cast<long long>(width) * height > kMaxCells || width > kMaxSide || height > kMaxSide ||
      width <= 0 || height <= 0) {
    throw InputError(file, "a map of " + std::to_string(width) + "x" + std::to_string(height) +
                               " cells is out of range");
  }
  if (lines.size() - first != static_cast<std::size_t>(height)) {
    throw InputError(file, "has " + std::to_string(lines.size() - first) + " grid rows, expected " +
                               std::to_string(height));
  }
  std::vector<std::uint8_t> blocked;
  blocked.reserve(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    const std::string& row = lines[first + y];
    const int lineNo = static_cast<int>(first + y) + 1;
    if (static_cast<int>(row.size()) != width) {
      throw InputError(at(file, lineNo), "row " + std::to_string(y) + " has " +
                                             std::to_string(row.size()) + " cells, expected " +
                                             std::to_string(width));
    }
    for (int x = 0; x < width; ++x) {
      const char c = row[x];
      if (c == '@' || c == 'T') {
        blocked.push_back(1);
        continue;
      }
      if (c != '.' && c != parking && c != task) {
        throw InputError(at(file, lineNo), "unknown map character '" + std::string(1, c) +
                                               "' at column " + std::to_string(x));
      }
      blocked.push_back(0);
      if (c == parking) m.parking.push_back({x, y});
      if (c == task) m.taskEndpoints.push_back({x, y});
    }
  }
  m.map = GridMap(width, height, std::move(blocked));
  return m;
}

}  // namespace

std::optional<EndpointMap> loadEndpointMap(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(file, "cannot open the map file");
  const std::string text = readRegularFile(path, kMaxCells + 2LL * kMaxSide + 4096);
  const std::vector<std::string> lines = linesOf(text);
  if (path.extension() == ".pd") {
    if (lines.empty()) throw InputError(file, "empty .map.pd");
    EndpointMap m = parseGrid(file, lines, 0, static_cast<int>(lines[0].size()),
                              static_cast<int>(lines.size()), 'e', 's');
    m.format = "pibt2 .map.pd";
    return m;
  }
  const std::size_t comma = lines.empty() ? std::string::npos : lines[0].find(',');
  int rows = 0, cols = 0;
  if (comma == std::string::npos || !wholeNumber(lines[0].substr(0, comma), rows) ||
      !wholeNumber(lines[0].substr(comma + 1), cols)) {
    return std::nullopt;  // a MovingAI map
  }
  for (int k = 1; k <= 3; ++k) {
    int v = 0;
    if (static_cast<int>(lines.size()) <= k || !wholeNumber(lines[k], v)) {
      throw InputError(at(file, k + 1),
                       "expected a whole number (RHCR's endpoint count, home "
                       "count and maximum time follow the size line)");
    }
  }
  EndpointMap m = parseGrid(file, lines, 4, cols, rows, 'r', 'e');
  m.format = "RHCR Kiva map";
  return m;
}

}  // namespace wfsim
