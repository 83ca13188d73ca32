#include "wfsim/grid_map.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "wfsim/errors.hpp"

namespace wfsim {

std::string toString(Cell c) {
  char text[32];
  std::snprintf(text, sizeof text, "(%d, %d)", c.x, c.y);  // not operator+: GCC 12 -Wrestrict
  return text;
}

int GridMap::freeCellCount() const {
  return static_cast<int>(std::count(blocked_.begin(), blocked_.end(), 0));
}

namespace {

std::string at(const std::string& file, int line) {
  return file + ":" + std::to_string(line);
}

int parseHeaderNumber(const std::string& value, const std::string& where, const std::string& key) {
  std::size_t used = 0;
  int n = 0;
  try {
    n = std::stoi(value, &used);
  } catch (const std::exception&) {
    throw InputError(where, "'" + key + "' is not a number: '" + value + "'");
  }
  if (used != value.size())
    throw InputError(where, "'" + key + "' is not a number: '" + value + "'");
  if (n <= 0 || n > 100000) throw InputError(where, "'" + key + "' out of range: " + value);
  return n;
}

}  // namespace

GridMap parseMovingAiMap(std::istream& in, const std::string& fileName) {
  int width = -1, height = -1;
  bool sawType = false;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::istringstream words(line);
    std::string key, value, extra;
    words >> key;
    if (key == "map") break;
    if (!(words >> value) || (words >> extra)) {
      throw InputError(at(fileName, lineNo),
                       "expected '<key> <value>' in the header, got '" + line + "'");
    }
    if (key == "type") {
      sawType = true;
    } else if (key == "height") {
      height = parseHeaderNumber(value, at(fileName, lineNo), key);
    } else if (key == "width") {
      width = parseHeaderNumber(value, at(fileName, lineNo), key);
    } else {
      throw InputError(at(fileName, lineNo), "unknown header key '" + key + "'");
    }
  }
  if (!sawType) throw InputError(fileName, "header has no 'type' line");
  if (height < 0) throw InputError(fileName, "header has no 'height' line");
  if (width < 0) throw InputError(fileName, "header has no 'width' line");
  if (in.eof() && line != "map") throw InputError(fileName, "header has no 'map' line");

  GridMap map(width, height);
  int row = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() && row == height) continue;
    if (row >= height) {
      throw InputError(at(fileName, lineNo),
                       "more rows than the header's height " + std::to_string(height));
    }
    if (static_cast<int>(line.size()) != width) {
      throw InputError(at(fileName, lineNo),
                       "row " + std::to_string(row) + " has " + std::to_string(line.size()) +
                           " cells, the header's width is " + std::to_string(width));
    }
    for (int x = 0; x < width; ++x) {
      const char ch = line[x];
      switch (ch) {
        case '.':
        case 'G':
        case 'S':
          break;
        case '@':
        case 'O':
        case 'T':
        case 'W':
          map.setBlocked({x, row}, true);
          break;
        default:
          throw InputError(at(fileName, lineNo), std::string("unknown map character '") + ch +
                                                     "' at column " + std::to_string(x));
      }
    }
    ++row;
  }
  if (row < height) {
    throw InputError(fileName, "only " + std::to_string(row) + " rows, the header's height is " +
                                   std::to_string(height));
  }
  return map;
}

GridMap loadMovingAiMap(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "cannot open the map file");
  return parseMovingAiMap(in, path.string());
}

void writeMovingAiMap(std::ostream& out, const GridMap& map) {
  out << "type octile\nheight " << map.height() << "\nwidth " << map.width() << "\nmap\n";
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) out << (map.blocked({x, y}) ? '@' : '.');
    out << '\n';
  }
}

}  // namespace wfsim
