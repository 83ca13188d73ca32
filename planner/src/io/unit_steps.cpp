#include "io/unit_steps.hpp"

#include <charconv>
#include <cmath>

#include "io/schedule_lines.hpp"
#include "io/yaml_util.hpp"

namespace wfsim {

namespace {

bool whole(double v) {
  return std::isfinite(v) && v == std::round(v) && std::fabs(v) < 1e9;
}

}  // namespace

std::optional<std::string> unitStepText(const Trajectory& tr, double step) {
  if (tr.points.empty() || !(step > 0.0) || tr.points.front().t != 0.0) return std::nullopt;
  const Vec2 p0 = tr.points.front().p;
  if (!whole(p0.x()) || !whole(p0.y())) return std::nullopt;
  std::string out = "steps of " + yamlutil::formatNumber(step) + " from " +
                    std::to_string(static_cast<long long>(p0.x())) + "," +
                    std::to_string(static_cast<long long>(p0.y())) + ":";
  for (std::size_t k = 1; k < tr.points.size(); ++k) {
    const Waypoint& a = tr.points[k - 1];
    const Waypoint& b = tr.points[k];
    const double n = (b.t - a.t) / step;
    const Vec2 d = b.p - a.p;
    if (!whole(n) || n < 1.0 || !whole(d.x()) || !whole(d.y())) return std::nullopt;
    // Exactly representable: the times are the steps' own.
    if (static_cast<double>(std::llround(b.t / step)) * step != b.t) return std::nullopt;
    const long long count = std::llround(n);
    const long long dx = std::llround(d.x()), dy = std::llround(d.y());
    char move;
    if (dx == 0 && dy == 0) {
      move = 'W';
    } else if (dy == 0 && (dx == count || dx == -count)) {
      move = dx > 0 ? 'R' : 'L';
    } else if (dx == 0 && (dy == count || dy == -count)) {
      move = dy > 0 ? 'D' : 'U';
    } else {
      return std::nullopt;
    }
    out += ' ';
    out += move;
    out += std::to_string(count);
  }
  return out;
}

std::optional<Trajectory> parseUnitSteps(std::string_view text) {
  constexpr std::string_view head = "steps of ";
  if (text.substr(0, head.size()) != head) return std::nullopt;
  std::size_t i = head.size();
  auto readNumber = [&](double& v, char until) {
    const std::size_t end = text.find(until, i);
    if (end == std::string_view::npos) return false;
    const std::optional<double> n = writtenNumber(text.substr(i, end - i));
    if (!n) return false;
    v = *n;
    i = end + 1;
    return true;
  };
  double step = 0.0, x = 0.0, y = 0.0;
  if (!readNumber(step, ' ') || !(step > 0.0)) return std::nullopt;
  if (text.substr(i, 5) != "from ") return std::nullopt;
  i += 5;
  if (!readNumber(x, ',') || !readNumber(y, ':') || !whole(x) || !whole(y)) return std::nullopt;
  Trajectory tr;
  tr.points.push_back({0.0, Vec2(x, y)});
  long long steps = 0;
  while (i < text.size()) {
    if (text[i] != ' ') return std::nullopt;
    ++i;
    if (i >= text.size()) return std::nullopt;
    const char move = text[i++];
    long long count = 0;
    const auto [end, ec] = std::from_chars(text.data() + i, text.data() + text.size(), count);
    if (ec != std::errc() || count < 1 || count > 1'000'000'000) return std::nullopt;
    i = static_cast<std::size_t>(end - text.data());
    Vec2 d;
    switch (move) {
      case 'R':
        d = Vec2(1, 0);
        break;
      case 'L':
        d = Vec2(-1, 0);
        break;
      case 'D':
        d = Vec2(0, 1);
        break;
      case 'U':
        d = Vec2(0, -1);
        break;
      case 'W':
        d = Vec2(0, 0);
        break;
      default:
        return std::nullopt;
    }
    steps += count;
    if (steps > 1'000'000'000) return std::nullopt;
    tr.points.push_back(
        {static_cast<double>(steps) * step, tr.points.back().p + d * static_cast<double>(count)});
  }
  return tr;
}

}  // namespace wfsim
