// LaCAM (Okumura, AAAI 2023): a depth-first search over configurations, each high-level node
// one configuration, its successors made by PIBT under the constraints of a lazily grown
// low-level tree (which agent goes where), so that every successor is tried eventually and the
// search is complete. With lacam3's first-solution tricks (Okumura 2024): PIBT's swap, scatter
// hints, several PIBT runs per node keeping the best, rewiring of known configurations.

#include <algorithm>
#include <deque>
#include <memory>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "discrete/distance_table.hpp"
#include "discrete/unit_time.hpp"
#include "lacam/pibt.hpp"
#include "lacam/scatter.hpp"
#include "planners.hpp"

namespace wfsim {

namespace {

using lacam::Config;
using lacam::kNone;

// The declared parameters' values (defaults: lacam3's).
struct Settings {
  int pibtRuns = 10;            // PIBT runs per successor, the best one kept
  bool swap = true;             // PIBT's swap operation
  bool scatter = true;          // scatter hints
  int scatterMargin = 10;       // steps a scatter path may exceed the shortest one
  double scatterTimeLimit = 0;  // seconds scatter may take at most; 0: no cap of its own
  double restartP = 0.001;      // chance of going back to the start on a known configuration
  double memoryLimit = 0;       // bytes the tables and the search may hold
};

// The default cap, in MiB: above the 7.3 GB of 20,000 agents, below this 24 GiB machine's memory.
constexpr double kDefaultMemoryLimit = 16384;

enum class Switch { kOn, kOff };

std::vector<ParamSpec> lacamParameters() {
  return {
      integerParam(
          "pibt_runs", 10, 1, 1000,
          "PIBT runs per successor, the one closest to the goals kept (lacam3 --pibt-num)"),
      choiceParam("swap", {"on", "off"}, 0, "PIBT's swap operation (lacam3 --no-swap)"),
      choiceParam(
          "scatter", {"on", "off"}, 0,
          "Scatter hints: paths spread over the map that PIBT prefers (lacam3 --no-scatter)"),
      integerParam("scatter_margin", 10, 0, 100000,
                   "Steps a scatter path may exceed the agent's shortest one (lacam3 "
                   "--scatter-margin)"),
      realParam("scatter_time_limit", 0, 0, 1e9,
                "Seconds the scatter hints may take; 0: no cap but half the time left (lacam3)"),
      realParam("restart_probability", 0.001, 0, 1,
                "Chance of going back to the start configuration on reaching a known one (lacam3 "
                "--random-insert-prob1)"),
      realParam("memory_limit", kDefaultMemoryLimit, 0.0, kInfinity,
                "MiB its distance rows, scatter hints and search nodes may hold; beyond, the run "
                "stops (exit 6)",
                true),
  };
}

Settings settingsOf(const ParamValues& params) {
  Settings s;
  s.pibtRuns = static_cast<int>(params.integer("pibt_runs"));
  s.swap = params.choice<Switch>("swap") == Switch::kOn;
  s.scatter = params.choice<Switch>("scatter") == Switch::kOn;
  s.scatterMargin = static_cast<int>(params.integer("scatter_margin"));
  s.scatterTimeLimit = params.real("scatter_time_limit");
  s.restartP = params.real("restart_probability");
  s.memoryLimit = params.real("memory_limit") * (1 << 20);
  return s;
}

// A node of the low-level tree: agents who[k] are to go to where[k].
struct Constraint {
  std::vector<int> who;
  std::vector<int> where;
};

struct HighNode {
  Config config;
  HighNode* parent = nullptr;
  std::vector<HighNode*> neighbours;  // configurations reached from or reaching this one
  long long g = 0;                    // steps of agents not resting at their goals
  std::vector<double> priority;
  std::vector<int> order;  // agents by decreasing priority
  std::deque<Constraint> tree;
};

struct ConfigHash {
  std::size_t operator()(const Config* c) const {
    std::uint64_t h = c->size();
    for (int v : *c) h = (h ^ static_cast<std::uint64_t>(v)) * 0x100000001B3ULL + (h >> 29);
    return static_cast<std::size_t>(h);
  }
};
struct ConfigEqual {
  bool operator()(const Config* a, const Config* b) const { return *a == *b; }
};

struct Outcome {
  PlannerStatus status;  // failed until the search ends otherwise
  std::vector<std::vector<int>> paths;
  long long highNodes = 0;
  long long lowNodes = 0;
  long long iterations = 0;
  double scatterTime = 0.0;
};

class Search {
 public:
  Search(const Scenario& scenario, const Settings& settings, std::uint64_t seed,
         const Deadline& deadline)
      : scenario_(scenario),
        settings_(settings),
        seed_(seed),
        deadline_(deadline),
        graph_(scenario.map),
        n_(static_cast<int>(scenario.agents.size())),
        rng_(seed) {
    for (const Agent& a : scenario.agents) {
      starts_.push_back(scenario.map.index(a.start));
      goals_.push_back(scenario.map.index(a.goal));
    }
    dist_ = std::make_unique<discrete::DistanceTable>(graph_, goals_);
    degree_.assign(graph_.cells(), 0);
    for (int c = 0; c < graph_.cells(); ++c) {
      for (int k = 0; k < 4; ++k) degree_[c] += graph_.next(c, k) >= 0 ? 1 : 0;
    }
  }

  Outcome run() {
    Outcome out;
    for (int i = 0; i < n_; ++i) {
      if (deadline_.passed()) return timeLimit(out);
      if (dist_->get(i, starts_[i]) < 0) {
        out.status = {StatusKind::kFailed,
                      "agent '" + scenario_.agents[i].name + "' cannot reach its goal"};
        return out;
      }
      if (dist_->bytes() > settings_.memoryLimit) return memoryLimit(out);
    }
    if (settings_.scatter) {
      const double before = deadline_.elapsed();
      // As lacam3: scatter may take half of the time left.
      double budget = std::max(0.0, deadline_.remaining() / 2.0);
      if (settings_.scatterTimeLimit > 0) budget = std::min(budget, settings_.scatterTimeLimit);
      hints_ = lacam::scatter(graph_, *dist_, starts_, goals_, settings_.scatterMargin, seed_ + 3,
                              deadline_, budget);
      out.scatterTime = deadline_.elapsed() - before;
    }
    pibt_ =
        std::make_unique<lacam::Pibt>(graph_, *dist_, goals_, degree_, seed_, settings_.pibtRuns,
                                      settings_.swap, settings_.scatter ? &hints_ : nullptr);
    for (const auto& hint : hints_) memory_ += hint.size() * kHashEntryBytes;
    HighNode* init = create(starts_, nullptr);
    std::vector<HighNode*> open{init};  // its back is the front of lacam3's deque
    Config next(n_);
    while (!open.empty()) {
      if (deadline_.passed()) return timeLimit(out);
      if (memory_ + dist_->bytes() > settings_.memoryLimit) return memoryLimit(out);
      ++out.iterations;
      HighNode* h = open.back();
      if (h->config == goals_) return solved(out, h);
      if (h->tree.empty()) {
        open.pop_back();
        continue;
      }
      const Constraint c = std::move(h->tree.front());
      h->tree.pop_front();
      memory_ -= constraintBytes(c);
      grow(*h, c);
      if (!successor(*h, c, next)) continue;
      if (auto it = explored_.find(&next); it != explored_.end()) {
        HighNode* known = it->second;
        rewire(h, known);
        open.push_back(rng_.uniform() >= settings_.restartP ? known : init);
      } else {
        open.push_back(create(next, h));
      }
    }
    out.status = {StatusKind::kFailed,
                  "no configuration sequence reaches the goals (the search space is exhausted)"};
    return finish(out);
  }

 private:
  HighNode* create(const Config& config, HighNode* parent) {
    auto node = std::make_unique<HighNode>();
    node->config = config;
    node->parent = parent;
    node->priority.resize(n_);
    for (int i = 0; i < n_; ++i) {
      const int d = dist_->builtRow(i)[config[i]];
      if (!parent) {
        node->priority[i] = d / 10000.0;
      } else if (d != 0) {
        node->priority[i] = parent->priority[i] + 1.0;
      } else {
        // At the goal: back to the tie-breaking fraction.
        node->priority[i] = parent->priority[i] - static_cast<long long>(parent->priority[i]);
      }
    }
    node->order.resize(n_);
    std::iota(node->order.begin(), node->order.end(), 0);
    std::stable_sort(node->order.begin(), node->order.end(),
                     [&](int a, int b) { return node->priority[a] > node->priority[b]; });
    node->tree.emplace_back();
    if (parent) {
      node->g = parent->g + edgeCost(parent->config, config);
      link(parent, node.get());
    }
    HighNode* raw = node.get();
    nodes_.push_back(std::move(node));
    explored_.emplace(&raw->config, raw);
    memory_ += static_cast<double>(sizeof(HighNode)) + kHashEntryBytes +
               static_cast<double>(n_) * (2 * sizeof(int) + sizeof(double)) +
               constraintBytes(raw->tree.front());
    return raw;
  }

  // Adds the children of constraint c: the next agent in order, at each cell it may go to.
  void grow(HighNode& h, const Constraint& c) {
    const int depth = static_cast<int>(c.who.size());
    if (depth >= n_) return;
    const int i = h.order[depth];
    const int v = h.config[i];
    int cells[5];
    int count = 0;
    for (int k = 0; k < 4; ++k) {
      if (graph_.next(v, k) >= 0) cells[count++] = graph_.next(v, k);
    }
    cells[count++] = v;
    for (int k = count - 1; k > 0; --k) std::swap(cells[k], cells[rng_.below(k + 1)]);
    for (int k = 0; k < count; ++k) {
      Constraint child = c;
      child.who.push_back(i);
      child.where.push_back(cells[k]);
      memory_ += constraintBytes(child);
      h.tree.push_back(std::move(child));
      ++lowNodes_;
    }
  }

  // The best of the PIBT runs under constraint c: the fewest steps to come plus the cost of the
  // move. False when none succeeds.
  bool successor(const HighNode& h, const Constraint& c, Config& next) {
    long long best = -1;
    candidate_.resize(n_);
    pibt_->load(h.config);
    for (int run = 0; run < pibt_->runs(); ++run) {
      std::fill(candidate_.begin(), candidate_.end(), kNone);
      for (std::size_t k = 0; k < c.who.size(); ++k) candidate_[c.who[k]] = c.where[k];
      if (!pibt_->step(run, candidate_, h.order)) continue;
      const long long f = edgeCost(h.config, candidate_) + pibt_->distanceSum(candidate_);
      if (best < 0 || f < best) {
        best = f;
        next = candidate_;
      }
    }
    pibt_->unload();
    return best >= 0;
  }

  long long edgeCost(const Config& from, const Config& to) const {
    long long cost = 0;
    for (int i = 0; i < n_; ++i) cost += (from[i] != goals_[i] || to[i] != goals_[i]) ? 1 : 0;
    return cost;
  }

  void link(HighNode* a, HighNode* b) {
    if (std::find(a->neighbours.begin(), a->neighbours.end(), b) == a->neighbours.end()) {
      a->neighbours.push_back(b);
      memory_ += sizeof(HighNode*);
    }
    if (std::find(b->neighbours.begin(), b->neighbours.end(), a) == b->neighbours.end()) {
      b->neighbours.push_back(a);
      memory_ += sizeof(HighNode*);
    }
  }

  // Estimated bytes held: a constraint with its two lists, an entry of a hash map.
  static double constraintBytes(const Constraint& c) {
    return static_cast<double>(sizeof(Constraint) + 2 * c.who.size() * sizeof(int));
  }
  static constexpr double kHashEntryBytes = 32.0;

  // A known configuration reached again from `from`: shorter routes to it and beyond are taken
  // (lacam3's Dijkstra over the explored graph; every edge is a conflict-free step both ways).
  void rewire(HighNode* from, HighNode* to) {
    link(from, to);
    std::deque<HighNode*> queue{from};
    while (!queue.empty()) {
      HighNode* a = queue.front();
      queue.pop_front();
      for (HighNode* b : a->neighbours) {
        const long long g = a->g + edgeCost(a->config, b->config);
        if (g < b->g) {
          b->g = g;
          b->parent = a;
          queue.push_back(b);
        }
      }
    }
  }

  Outcome& solved(Outcome& out, const HighNode* goal) {
    std::vector<const Config*> sequence;
    for (const HighNode* h = goal; h; h = h->parent) sequence.push_back(&h->config);
    std::reverse(sequence.begin(), sequence.end());
    out.paths.assign(n_, {});
    for (int i = 0; i < n_; ++i) {
      // The agent rests at its goal after its last arrival there: the rest is left out.
      std::size_t last = sequence.size() - 1;
      while (last > 0 && (*sequence[last - 1])[i] == goals_[i]) --last;
      for (std::size_t t = 0; t <= last; ++t) out.paths[i].push_back((*sequence[t])[i]);
    }
    out.status = {StatusKind::kSolved, ""};
    return finish(out);
  }

  Outcome& timeLimit(Outcome& out) {
    out.status = {StatusKind::kTimeLimit, deadline_.reachedMessage()};
    return finish(out);
  }

  Outcome& memoryLimit(Outcome& out) {
    std::ostringstream msg;
    msg << "memory limit of " << settings_.memoryLimit / (1 << 20) << " MiB reached (about "
        << static_cast<long long>((memory_ + dist_->bytes()) / (1 << 20)) << " MiB held after "
        << out.iterations << " iterations)";
    out.status = {StatusKind::kMemoryLimit, msg.str()};
    return finish(out);
  }

  Outcome& finish(Outcome& out) {
    out.highNodes = static_cast<long long>(nodes_.size());
    out.lowNodes = lowNodes_;
    return out;
  }

  const Scenario& scenario_;
  Settings settings_;
  std::uint64_t seed_;
  const Deadline& deadline_;
  discrete::GridGraph graph_;
  int n_;
  Rng rng_;
  std::vector<int> starts_, goals_;
  std::unique_ptr<discrete::DistanceTable> dist_;
  std::vector<int> degree_;
  lacam::Hints hints_;
  std::unique_ptr<lacam::Pibt> pibt_;
  std::vector<std::unique_ptr<HighNode>> nodes_;
  std::unordered_map<const Config*, HighNode*, ConfigHash, ConfigEqual> explored_;
  Config candidate_;
  long long lowNodes_ = 0;
  double memory_ = 0.0;  // bytes held by the hints and the search, estimated (the rows apart)
};

class LacamPlanner : public Planner {
 public:
  std::string name() const override { return "lacam"; }
  double maxRadius() const override { return discrete::kMaxRadius; }
  std::vector<ParamSpec> parameters() const override { return lacamParameters(); }

  PlannerResult solve(const Scenario& scenario, const ParamValues& params,
                      const Deadline& deadline) override {
    if (std::string problem = discrete::checkAgents(scenario, name()); !problem.empty()) {
      return failure(StatusKind::kNotApplicable, std::move(problem));
    }
    Search search(scenario, settingsOf(params), params.seed, deadline);
    const Outcome out = search.run();
    const auto setCounts = [&](Plan& plan) {
      plan.stats.set("high_level_nodes", out.highNodes);
      plan.stats.set("low_level_nodes", out.lowNodes);
      plan.stats.set("iterations", out.iterations);
      plan.stats.set("scatter_time", out.scatterTime);
    };
    std::vector<const std::vector<int>*> paths;
    for (const std::vector<int>& p : out.paths) paths.push_back(&p);
    PlannerResult r = discrete::unitTimeResult(scenario, out.status, paths);
    setCounts(r.plan);
    return r;
  }
};

}  // namespace

std::unique_ptr<Planner> makeLacamPlanner() {
  return std::make_unique<LacamPlanner>();
}

}  // namespace wfsim
