#include "viewer_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>
#include <sstream>
#include <utility>

#include "wfsim/render/frame_state.hpp"
#include "wfsim/render/style.hpp"

namespace wfsim::cli {
namespace {

// A JSON string; '<' escaped so that no name can close the page's script element.
std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || c == '<' || c == '>' || c == '&') {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04x", u);
      out += esc;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// Nine significant digits: exact to well under a pixel.
std::string num(double v) {
  if (!std::isfinite(v)) return v > 0 ? "1e300" : "-1e300";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

template <class T, class F>
std::string jsonArray(const std::vector<T>& items, F&& format) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? "," : "") + format(items[i]);
  return out + "]";
}

void putVarint(std::string& out, std::uint64_t v) {
  while (v >= 0x80) {
    out += static_cast<char>((v & 0x7f) | 0x80);
    v >>= 7;
  }
  out += static_cast<char>(v);
}

void putSigned(std::string& out, std::int64_t v) {
  putVarint(out, v < 0 ? (static_cast<std::uint64_t>(-(v + 1)) << 1) | 1
                       : static_cast<std::uint64_t>(v) << 1);
}

constexpr int kRunKinds = 40;  // the longest run one token holds
constexpr int kGeneralMove = 250, kGeneralWait = 251, kGeneralStop = 252;

bool whole(double v) {
  return std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9e15;
}

// 1 when every coordinate and time of the motion is a whole number, else 1024.
double quantumOf(const std::vector<Trajectory>& motion) {
  for (const Trajectory& t : motion) {
    for (const Waypoint& w : t.points) {
      if (!whole(w.p.x()) || !whole(w.p.y()) || !whole(w.t)) return 1024.0;
    }
  }
  return 1.0;
}

struct Quantized {
  std::int64_t x, y, t;
};

Quantized quantized(const Waypoint& w, double q) {
  return {std::llround(w.p.x() * q), std::llround(w.p.y() * q), std::llround(w.t * q)};
}

// One robot's waypoints and pieces into the stream.
void encodeMotion(std::string& out, const Trajectory& t, const std::vector<bool>& plannedWait,
                  double q) {
  putVarint(out, t.points.size());
  if (t.points.empty()) return;
  Quantized prev = quantized(t.points.front(), q);
  putSigned(out, prev.x);
  putSigned(out, prev.y);
  putSigned(out, prev.t);
  const std::int64_t unit = std::llround(q);
  for (std::size_t k = 1; k < t.points.size(); ++k) {
    const Quantized cur = quantized(t.points[k], q);
    const std::int64_t dx = cur.x - prev.x, dy = cur.y - prev.y, dt = cur.t - prev.t;
    prev = cur;
    if (dx == 0 && dy == 0) {
      const bool planned = plannedWait[k - 1];
      if (dt > 0 && dt % unit == 0 && dt / unit <= kRunKinds) {
        out += static_cast<char>((planned ? 0 : 5) * kRunKinds + dt / unit - 1);
      } else {
        out += static_cast<char>(planned ? kGeneralWait : kGeneralStop);
        putVarint(out, static_cast<std::uint64_t>(std::max<std::int64_t>(dt, 0)));
      }
      continue;
    }
    const std::int64_t length = std::abs(dx) + std::abs(dy);
    const bool axis = dx == 0 || dy == 0;
    if (axis && length == dt && length % unit == 0 && length / unit <= kRunKinds) {
      const int kind = dx > 0 ? 1 : dx < 0 ? 2 : dy > 0 ? 3 : 4;
      out += static_cast<char>(kind * kRunKinds + length / unit - 1);
      continue;
    }
    out += static_cast<char>(kGeneralMove);
    putSigned(out, dx);
    putSigned(out, dy);
    putSigned(out, dt);
  }
}

// The blocked cells, one bit a cell in row order, in base64.
std::string blockedBits(const GridMap& map) {
  std::string bits(static_cast<std::size_t>((map.cellCount() + 7) / 8), '\0');
  for (int i = 0; i < map.cellCount(); ++i) {
    if (map.blocked(map.cellAt(i)))
      bits[static_cast<std::size_t>(i / 8)] |= static_cast<char>(1 << (i % 8));
  }
  return base64(bits);
}

}  // namespace

std::string base64(const std::string& bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const auto at = [&](std::size_t k) {
      return k < bytes.size() ? static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k]))
                              : 0u;
    };
    const std::uint32_t v = at(i) << 16 | at(i + 1) << 8 | at(i + 2);
    out += kDigits[v >> 18 & 63];
    out += kDigits[v >> 12 & 63];
    out += i + 1 < bytes.size() ? kDigits[v >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[v & 63] : '=';
  }
  return out;
}

std::vector<bool> plannedWaitPieces(const Trajectory& shown, const Trajectory& planned, Cell goal) {
  const Vec2 g = centerOf(goal);
  const auto atGoal = [&g](const Vec2& p) { return (p - g).cwiseAbs().maxCoeff() <= 1e-9; };
  // Where the plan has the robot stand still on purpose.
  std::vector<Vec2> spots;
  for (std::size_t k = 0; k + 1 < planned.points.size(); ++k) {
    const Waypoint &a = planned.points[k], &b = planned.points[k + 1];
    if (b.t > a.t && (a.p - b.p).cwiseAbs().maxCoeff() <= 1e-9 && !atGoal(a.p)) {
      spots.push_back(a.p);
    }
  }
  std::vector<bool> pieces(shown.points.empty() ? 0 : shown.points.size() - 1, false);
  const double arrival = shown.arrivalTime();
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Waypoint &a = shown.points[k], &b = shown.points[k + 1];
    if (!(b.t > a.t) || a.t >= arrival || (a.p - b.p).cwiseAbs().maxCoeff() > 1e-9 || atGoal(a.p))
      continue;
    pieces[k] = std::any_of(spots.begin(), spots.end(), [&a](const Vec2& s) {
      return (s - a.p).cwiseAbs().maxCoeff() <= 1e-9;
    });
  }
  return pieces;
}

std::string viewerData(const ViewerRun& run) {
  const Scenario& s = *run.scenario;
  const Plan& shown = *run.shown;
  const int n = static_cast<int>(s.agents.size());
  std::vector<Trajectory> motion;
  motion.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Trajectory t = shown.schedule[static_cast<std::size_t>(i)].trajectory;
    t.simplify();  // a straight run at one speed is one piece
    motion.push_back(std::move(t));
  }
  const double q = quantumOf(motion);
  std::string stream;
  for (int i = 0; i < n; ++i) {
    const Trajectory& planned = run.planned->schedule[static_cast<std::size_t>(i)].trajectory;
    encodeMotion(stream, motion[static_cast<std::size_t>(i)],
                 plannedWaitPieces(motion[static_cast<std::size_t>(i)], planned, s.agents[i].goal),
                 q);
  }
  std::size_t waypoints = 0;
  for (const Trajectory& t : motion) waypoints += t.points.size();

  std::string algorithm = "plan";
  if (const StatValue* v = shown.stats.find("algorithm")) {
    if (const auto* a = std::get_if<std::string>(v)) algorithm = *a;
  }
  std::ostringstream out;
  out << "{\"title\":" << jsonString(run.title) << ",\"algorithm\":" << jsonString(algorithm)
      << ",\"haveSim\":" << (run.result ? "true" : "false") << ",\"map\":{\"w\":" << s.map.width()
      << ",\"h\":" << s.map.height() << ",\"blocked\":\"" << blockedBits(s.map) << "\"}";
  // The robots, a column a field (the radius once when all share it).
  std::vector<int> index(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) index[static_cast<std::size_t>(i)] = i;
  out << ",\"names\":" << jsonArray(index, [&](int i) { return jsonString(s.agents[i].name); })
      << ",\"labels\":"
      << jsonArray(index,
                   [&](int i) { return jsonString(render::robotLabel(s.agents[i].name, i)); })
      << ",\"radius\":"
      << (std::all_of(s.agents.begin(), s.agents.end(),
                      [&](const Agent& a) { return a.radius == s.agents.front().radius; }) &&
                  n > 0
              ? num(s.agents.front().radius)  // one for all
              : jsonArray(index, [&](int i) { return num(s.agents[i].radius); }))
      << ",\"start\":"
      << jsonArray(index,
                   [&](int i) {
                     return std::to_string(s.agents[i].start.x) + "," +
                            std::to_string(s.agents[i].start.y);
                   })
      << ",\"goal\":"
      << jsonArray(index,
                   [&](int i) {
                     return std::to_string(s.agents[i].goal.x) + "," +
                            std::to_string(s.agents[i].goal.y);
                   })
      << ",\"depart\":"
      << jsonArray(
             index,
             [&](int i) { return num(render::departureTime(motion[static_cast<std::size_t>(i)])); })
      << ",\"arrive\":"
      << jsonArray(index,
                   [&](int i) { return num(motion[static_cast<std::size_t>(i)].arrivalTime()); })
      << ",\"motion\":{\"q\":" << q << ",\"waypoints\":" << waypoints << ",\"bytes\":\""
      << base64(stream) << "\"}";
  // A lifelong run: its parking endpoints and its tasks, a column a field.
  if (run.tasks && !run.tasks->empty()) {
    const std::vector<TaskRecord>& log = *run.tasks;
    std::vector<std::size_t> tasks(log.size());
    for (std::size_t k = 0; k < tasks.size(); ++k) tasks[k] = k;
    const auto cell = [](Cell c) { return std::to_string(c.x) + "," + std::to_string(c.y); };
    // A log entry's task (a LoRR run reads its tasks file again from the top), drawn as its first
    // errand (the pickup) and its last (the delivery).
    const auto task = [&](std::size_t k) -> const Task& {
      return log[k].task >= 0 ? taskOf(s, log[k]) : s.tasks[k];
    };
    out << ",\"parking\":" << jsonArray(s.parking, cell) << ",\"tasks\":{\"release\":"
        << jsonArray(tasks,
                     [&](std::size_t k) {
                       return num(log[k].released >= 0.0 ? log[k].released : task(k).release);
                     })
        << ",\"pickup\":" << jsonArray(tasks, [&](std::size_t k) { return cell(task(k).pickup()); })
        << ",\"delivery\":"
        << jsonArray(tasks, [&](std::size_t k) { return cell(task(k).delivery()); })
        << ",\"robot\":"
        << jsonArray(tasks, [&](std::size_t k) { return std::to_string(log[k].robot); })
        << ",\"pickedUp\":"
        << jsonArray(tasks, [&](std::size_t k) { return num(log[k].pickedUp()); })
        << ",\"delivered\":"
        << jsonArray(tasks, [&](std::size_t k) { return num(finishTime(s, log[k])); }) << "}";
  }
  out << ",\"contacts\":[";
  if (run.result) {
    for (std::size_t k = 0; k < run.result->contacts.size(); ++k) {
      const sim::ContactRecord& c = run.result->contacts[k];
      const std::string other = c.b >= 0 ? s.agents[c.b].name
                                         : "wall (" + std::to_string(c.wallCell.x) + ", " +
                                               std::to_string(c.wallCell.y) + ")";
      out << (k ? ",\n" : "\n") << "{\"a\":" << c.a << ",\"b\":" << c.b
          << ",\"start\":" << num(c.start) << ",\"end\":" << num(c.end)
          << ",\"x\":" << num(c.position.x()) << ",\"y\":" << num(c.position.y())
          << ",\"depth\":" << num(c.maxDepth)
          << ",\"label\":" << jsonString(s.agents[c.a].name + " x " + other) << "}";
    }
  }
  out << "],\"holds\":[";  // ordered execution: who waited for whom, and when
  if (run.result) {
    for (std::size_t k = 0; k < run.result->holds.size(); ++k) {
      const sim::HoldRecord& h = run.result->holds[k];
      out << (k ? "," : "") << "{\"agent\":" << h.agent << ",\"waitsFor\":" << h.waitsFor
          << ",\"start\":" << num(h.start) << ",\"end\":" << num(h.end) << "}";
    }
  }
  out << "]}";
  return out.str();
}

}  // namespace wfsim::cli
