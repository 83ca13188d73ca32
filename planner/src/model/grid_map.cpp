#include "wfsim/grid_map.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "io/input_file.hpp"
#include "wfsim/errors.hpp"

namespace wfsim {

std::string toString(Cell c) {
  char text[32];
  std::snprintf(text, sizeof text, "(%d, %d)", c.x, c.y);  // not operator+: GCC 12 -Wrestrict
  return text;
}

namespace {

void checkSize(long long width, long long height) {
  if (width < 0 || height < 0 || width > kMaxSide || height > kMaxSide ||
      width * height > kMaxCells) {
    throw InputError("", "a map of " + std::to_string(width) + "x" + std::to_string(height) +
                             " cells is larger than the " + std::to_string(kMaxCells) +
                             " cells supported");
  }
}

}  // namespace

GridMap::GridMap(int width, int height) : width_(width), height_(height) {
  checkSize(width, height);
  blocked_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
}

GridMap::GridMap(int width, int height, std::vector<std::uint8_t> blocked)
    : width_(width), height_(height), blocked_(std::move(blocked)) {
  checkSize(width, height);
  if (blocked_.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw InputError("", "the blocked mask does not match the map size");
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
    used = 0;
  }
  // The value is not echoed: the file may not be a map at all.
  if (used == 0 || used != value.size())
    throw InputError(where, "'" + key + "' is not a whole number");
  if (n <= 0 || n > kMaxSide)
    throw InputError(where, "'" + key + "' out of range (1 to " + std::to_string(kMaxSide) + ")");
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
                       "not a MovingAI header line (expected 'type', 'height', 'width' or 'map')");
    }
    if (key == "type") {
      sawType = true;
    } else if (key == "height") {
      height = parseHeaderNumber(value, at(fileName, lineNo), key);
    } else if (key == "width") {
      width = parseHeaderNumber(value, at(fileName, lineNo), key);
    } else {
      throw InputError(at(fileName, lineNo),
                       "unknown header key (expected 'type', 'height', 'width' or 'map')");
    }
  }
  if (!sawType) throw InputError(fileName, "header has no 'type' line");
  if (height < 0) throw InputError(fileName, "header has no 'height' line");
  if (width < 0) throw InputError(fileName, "header has no 'width' line");
  if (in.eof() && line != "map") throw InputError(fileName, "header has no 'map' line");

  if (static_cast<long long>(width) * height > kMaxCells) {
    throw InputError(fileName, "the map has " + std::to_string(width) + "x" +
                                   std::to_string(height) + " cells, more than the " +
                                   std::to_string(kMaxCells) + " supported");
  }
  // Grows with the rows read, so that a header alone allocates nothing.
  std::vector<std::uint8_t> blocked;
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
        case 'E':  // LoRR: emitter and service points are free
          blocked.push_back(0);
          break;
        case '@':
        case 'O':
        case 'T':
        case 'W':
          blocked.push_back(1);
          break;
        default: {
          const bool printable = ch > ' ' && ch < 127;
          throw InputError(
              at(fileName, lineNo),
              "unknown map character " +
                  (printable ? "'" + std::string(1, ch) + "'"
                             : "code " + std::to_string(static_cast<unsigned char>(ch))) +
                  " at column " + std::to_string(x));
        }
      }
    }
    ++row;
  }
  if (row < height) {
    throw InputError(fileName, "only " + std::to_string(row) + " rows, the header's height is " +
                                   std::to_string(height));
  }
  return GridMap(width, height, std::move(blocked));
}

GridMap loadMovingAiMap(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError(path.string(), "cannot open the map file");
  // kMaxCells characters, their line ends and a header.
  std::istringstream in(readRegularFile(path, kMaxCells + 2LL * kMaxSide + 4096));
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
