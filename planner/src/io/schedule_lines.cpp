#include "io/schedule_lines.hpp"

#include <cfloat>
#include <charconv>
#include <cmath>
#include <string_view>

namespace wfsim {

namespace {

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

// A number in the writer's spelling (-?D+(.D+)?(e[+-]?D+)?), finite and not subnormal, so that
// yaml-cpp would read the same double from it; nothing for any other text.
std::optional<double> writtenNumber(std::string_view s) {
  std::size_t i = s.size() > 0 && s[0] == '-' ? 1 : 0;
  auto digits = [&] {
    const std::size_t from = i;
    while (i < s.size() && isDigit(s[i])) ++i;
    return i > from;
  };
  if (!digits()) return std::nullopt;
  if (i < s.size() && s[i] == '.' && (++i, !digits())) return std::nullopt;
  if (i < s.size() && s[i] == 'e') {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digits()) return std::nullopt;
  }
  if (i != s.size()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  if (v != 0.0 && std::fabs(v) < DBL_MIN) return std::nullopt;
  return v;
}

// Reads "    - {x: X, y: Y, t: T}".
std::optional<Waypoint> waypointLine(std::string_view line) {
  constexpr std::string_view kParts[] = {"    - {x: ", ", y: ", ", t: ", "}"};
  double v[3] = {};
  std::size_t at = 0;
  for (int k = 0; k < 3; ++k) {
    if (line.substr(at, kParts[k].size()) != kParts[k]) return std::nullopt;
    at += kParts[k].size();
    const std::size_t end = line.find_first_of(",}", at);
    if (end == std::string_view::npos) return std::nullopt;
    const auto n = writtenNumber(line.substr(at, end - at));
    if (!n) return std::nullopt;
    v[k] = *n;
    at = end;
  }
  if (line.substr(at) != kParts[3]) return std::nullopt;
  return Waypoint{v[2], Vec2(v[0], v[1])};
}

// "  NAME:" with NAME plain or one double-quoted string, as quoteIfNeeded writes it.
bool agentKeyLine(std::string_view line) {
  if (line.size() < 4 || line.substr(0, 2) != "  " || line.back() != ':') return false;
  const std::string_view key = line.substr(2, line.size() - 3);
  if (key.front() == '"') {
    for (std::size_t i = 1; i < key.size(); ++i) {
      if (key[i] == '"') return i + 1 == key.size();
      if (key[i] == '\\') ++i;
    }
    return false;
  }
  return key.find_first_of(" \t:#{}[],&*!|>'\"%@`") == std::string_view::npos;
}

}  // namespace

std::optional<ScheduleLines> splitScheduleLines(const std::string& text) {
  ScheduleLines out;
  out.rest.reserve(text.size() / 8);
  enum class Where { kBefore, kInside, kAfter } where = Where::kBefore;
  int lineNo = 0, keyLine = -1;
  for (std::size_t from = 0; from < text.size(); ++lineNo) {
    std::size_t to = text.find('\n', from);
    if (to == std::string::npos) to = text.size();
    const std::string_view line(text.data() + from, to - from);
    const bool lastLine = to == text.size();
    from = to + 1;
    if (where == Where::kInside && !line.empty() && line[0] != ' ') where = Where::kAfter;
    if (where == Where::kInside) {
      if (agentKeyLine(line)) {
        keyLine = lineNo;
      } else if (const auto w = waypointLine(line); w && keyLine >= 0) {
        out.byKeyLine[keyLine].push_back(*w);
        if (!lastLine) out.rest += '\n';
        continue;
      } else {
        return std::nullopt;
      }
    } else if (line == "schedule:") {
      if (where != Where::kBefore) return std::nullopt;
      where = Where::kInside;
    }
    out.rest.append(line);
    if (!lastLine) out.rest += '\n';
  }
  if (out.byKeyLine.empty()) return std::nullopt;
  return out;
}

}  // namespace wfsim
