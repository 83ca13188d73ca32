#include "io/schedule_lines.hpp"

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>

#include "io/yaml_util.hpp"

namespace wfsim {

namespace {

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

// An int as the writers spell one (0 or -?[1-9]D*); nothing for any other text.
std::optional<int> writtenInteger(std::string_view s) {
  const std::size_t first = s.size() > 0 && s[0] == '-' ? 1 : 0;
  if (first == s.size() || (s[first] == '0' && s.size() != 1)) return std::nullopt;
  for (std::size_t i = first; i < s.size(); ++i) {
    if (!isDigit(s[i])) return std::nullopt;
  }
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

// Reads one line from left to right: fixed parts, and the values between them.
class LineCursor {
 public:
  explicit LineCursor(std::string_view line) : line_(line) {}
  // Steps over `part` when the line goes on with it.
  bool part(std::string_view part) {
    if (line_.substr(at_, part.size()) != part) return false;
    at_ += part.size();
    return true;
  }
  // The text up to the next ',', '}' or ']'.
  std::string_view value() {
    const std::size_t end = std::min(line_.find_first_of(",}]", at_), line_.size());
    const std::string_view v = line_.substr(at_, end - at_);
    at_ = end;
    return v;
  }
  std::optional<double> number() { return writtenNumber(value()); }
  // "[X, Y]" of two written integers.
  std::optional<Cell> cell() {
    if (!part("[")) return std::nullopt;
    const auto x = writtenInteger(value());
    if (!x || !part(", ")) return std::nullopt;
    const auto y = writtenInteger(value());
    if (!y || !part("]")) return std::nullopt;
    return Cell{*x, *y};
  }
  bool atEnd() const { return at_ == line_.size(); }

 private:
  std::string_view line_;
  std::size_t at_ = 0;
};

// Reads "    - {x: X, y: Y, t: T}".
std::optional<Waypoint> waypointLine(std::string_view line) {
  LineCursor in(line);
  if (!in.part("    - {x: ")) return std::nullopt;
  const auto x = in.number();
  if (!x || !in.part(", y: ")) return std::nullopt;
  const auto y = in.number();
  if (!y || !in.part(", t: ")) return std::nullopt;
  const auto t = in.number();
  // A time beyond the model's range is refused by the tree's reader, with its message.
  if (!t || !(std::fabs(*t) <= kMaxTime) || !in.part("}") || !in.atEnd()) return std::nullopt;
  return Waypoint{*t, Vec2(*x, *y)};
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

// Reads an agent line of writeScenarioYaml; a name it would quote is left to yaml-cpp.
std::optional<AgentLine> agentLine(std::string_view line) {
  LineCursor in(line);
  AgentLine a;
  if (!in.part("  - {name: ")) return std::nullopt;
  a.name = in.value();
  if (a.name.empty() || yamlutil::quoted(a.name) != a.name) return std::nullopt;
  const auto start = in.part(", start: ") ? in.cell() : std::nullopt;
  const auto goal = start && in.part(", goal: ") ? in.cell() : std::nullopt;
  if (!goal) return std::nullopt;
  a.start = *start;
  a.goal = *goal;
  if (in.part(", radius: ") && !(a.radius = in.number())) return std::nullopt;
  if (in.part(", speed: ") && !(a.speed = in.number())) return std::nullopt;
  if (!in.part("}") || !in.atEnd()) return std::nullopt;
  return a;
}

}  // namespace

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

std::optional<std::string> cutSectionLines(
    const std::string& text, std::string_view header,
    const std::function<SectionLine(int, std::string_view)>& take) {
  std::string rest;
  rest.reserve(text.size() / 8);
  enum class Where { kBefore, kInside, kAfter } where = Where::kBefore;
  int lineNo = 0;
  for (std::size_t from = 0; from < text.size(); ++lineNo) {
    std::size_t to = text.find('\n', from);
    if (to == std::string::npos) to = text.size();
    const std::string_view line(text.data() + from, to - from);
    const bool lastLine = to == text.size();
    from = to + 1;
    if (where == Where::kInside && !line.empty() && line[0] != ' ') where = Where::kAfter;
    if (where == Where::kInside) {
      const SectionLine role = take(lineNo, line);
      if (role == SectionLine::kForeign) return std::nullopt;
      if (role == SectionLine::kCut) {
        if (!lastLine) rest += '\n';
        continue;
      }
    } else if (line == header) {
      if (where != Where::kBefore) return std::nullopt;
      where = Where::kInside;
    }
    rest.append(line);
    if (!lastLine) rest += '\n';
  }
  return rest;
}

std::optional<ScheduleLines> splitScheduleLines(const std::string& text) {
  ScheduleLines out;
  int keyLine = -1;
  std::optional<std::string> rest =
      cutSectionLines(text, "schedule:", [&](int lineNo, std::string_view line) {
        if (agentKeyLine(line)) {
          keyLine = lineNo;
          return SectionLine::kKeep;
        }
        const auto w = waypointLine(line);
        if (!w || keyLine < 0) return SectionLine::kForeign;
        out.byKeyLine[keyLine].push_back(*w);
        return SectionLine::kCut;
      });
  if (!rest || out.byKeyLine.empty()) return std::nullopt;
  out.rest = std::move(*rest);
  return out;
}

std::optional<AgentLines> splitAgentLines(const std::string& text) {
  AgentLines out;
  std::optional<std::string> rest =
      cutSectionLines(text, "agents:", [&](int lineNo, std::string_view line) {
        std::optional<AgentLine> a = agentLine(line);
        if (!a) return SectionLine::kForeign;
        if (out.agents.empty()) out.headerLine = lineNo - 1;
        out.agents.push_back(std::move(*a));
        return SectionLine::kCut;
      });
  if (!rest || out.agents.empty()) return std::nullopt;
  out.rest = std::move(*rest);
  return out;
}

}  // namespace wfsim
