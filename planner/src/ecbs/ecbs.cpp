// ECBS (Barer, Sharon, Stern and Felner, SoCS 2014): conflict-based search whose two levels are
// focal searches with the same factor w, so the flowtime is within w of the optimum.

#include <algorithm>
#include <cmath>
#include <sstream>

#include "discrete/distance_table.hpp"
#include "discrete/unit_time.hpp"
#include "ecbs_focal.hpp"
#include "ecbs_grid.hpp"
#include "ecbs_low_level.hpp"
#include "planners.hpp"

namespace wfsim {

namespace {

using ecbs::Constraint;
using ecbs::Path;

// A constraint-tree node stores only what it changes: one agent's new constraint, path and lower
// bound; the rest is its parent's. The sums make the focal keys without walking the tree.
struct TreeNode {
  int parent = -1;
  int agent = -1;  // -1 at the root
  Constraint constraint;
  int path = -1;  // into the path pool
  int lowerBound = 0;
  int cost = 0;  // flowtime in steps
  int lowerBoundSum = 0;
  long long conflicts = 0;
  bool closed = false;
};

// High-level focal order: fewer conflicts, then lower cost, then age.
struct TreeKey {
  long long conflicts;
  int cost;
  int id;
  auto operator<=>(const TreeKey&) const = default;
};

struct Outcome {
  PlannerStatus status;  // failed until the search ends otherwise
  std::vector<const Path*> paths;
  int lowerBound = 0;
  long long highExpansions = 0;
  long long highGenerated = 0;
  long long lowSearches = 0;
  long long lowExpansions = 0;
  long long rootConflicts = 0;
};

class HighLevel {
 public:
  HighLevel(const Scenario& scenario, double w, const Deadline& deadline, double memoryLimit)
      : scenario_(scenario),
        w_(w),
        deadline_(deadline),
        memoryLimit_(memoryLimit),
        graph_(scenario.map),
        dist_(graph_, goalCells(scenario)),
        table_(graph_),
        low_(graph_) {}

  Outcome run() {
    Outcome out;
    if (!prepare(out) || !plantRoot(out)) return finish(out);
    ecbs::FocalLists<TreeKey> lists;
    lists.reset(w_);
    lists.addOpen(nodes_[0].lowerBoundSum);
    lists.push(nodes_[0].cost, TreeKey{nodes_[0].conflicts, nodes_[0].cost, 0});
    const auto live = [this](const TreeKey& k) { return !nodes_[k.id].closed; };
    std::vector<Constraint> constraints;
    std::vector<const Path*> view(start_.size());
    while (true) {
      if (deadline_.passed()) return timeLimit(out);
      if (memory_ > memoryLimit_) return memoryLimit(out);
      const auto key = lists.pop(live);
      if (!key) {
        out.status = {StatusKind::kFailed, "the constraint tree ran out of nodes"};
        return finish(out);
      }
      const int id = key->id;
      const int bestLowerBound = lists.fmin();
      nodes_[id].closed = true;
      lists.removeOpen(nodes_[id].lowerBoundSum);
      ++out.highExpansions;
      load(id);
      for (std::size_t a = 0; a < view.size(); ++a) view[a] = &pool_[curPath_[a]];
      const ecbs::GridConflict conflict = ecbs::firstConflict(view, table_, graph_);
      if (!conflict.found) {
        out.status = {StatusKind::kSolved, ""};
        out.paths = view;
        out.lowerBound = bestLowerBound;
        return finish(out);
      }
      const TreeNode parent = nodes_[id];
      for (int side = 0; side < 2; ++side) {
        const int agent = side == 0 ? conflict.a : conflict.b;
        Constraint c;
        c.edge = conflict.edge;
        c.t = conflict.t;
        c.cell = side == 0 || !conflict.edge ? conflict.cell : conflict.to;
        c.to = !conflict.edge ? -1 : side == 0 ? conflict.to : conflict.cell;
        constraints.clear();
        constraints.push_back(c);
        for (int n = id; n > 0; n = nodes_[n].parent) {
          if (nodes_[n].agent == agent) constraints.push_back(nodes_[n].constraint);
        }
        // The table holds the parent's solution; leave this agent out while it replans.
        const Path& old = pool_[curPath_[agent]];
        table_.remove(old);
        const long long oldConflicts = table_.conflicts(old);
        ecbs::LowLevelResult r = low_.search(start_[agent], goal_[agent], dist_.row(agent),
                                             constraints, table_, w_, deadline_);
        ++out.lowSearches;
        const long long newConflicts =
            r.status == ecbs::LowLevelResult::kFound ? table_.conflicts(r.path) : 0;
        table_.add(old);
        if (r.status == ecbs::LowLevelResult::kTimeLimit) return timeLimit(out);
        if (r.status != ecbs::LowLevelResult::kFound) continue;
        TreeNode child;
        child.parent = id;
        child.agent = agent;
        child.constraint = c;
        // More constraints cannot make the agent's optimum cheaper, so the parent's bound holds.
        child.lowerBound = std::max(curLb_[agent], r.lowerBound);
        child.cost = parent.cost - ecbs::arrival(old) + ecbs::arrival(r.path);
        child.lowerBoundSum = parent.lowerBoundSum - curLb_[agent] + child.lowerBound;
        child.conflicts = parent.conflicts - oldConflicts + newConflicts;
        child.path = static_cast<int>(pool_.size());
        memory_ += pathBytes(r.path) + static_cast<double>(sizeof(TreeNode)) + kNodeOverhead;
        pool_.push_back(std::move(r.path));
        const int childId = static_cast<int>(nodes_.size());
        nodes_.push_back(child);
        ++out.highGenerated;
        lists.addOpen(child.lowerBoundSum);
        lists.push(child.cost, TreeKey{child.conflicts, child.cost, childId});
      }
    }
  }

 private:
  // Bytes an open-list entry and the vectors' slack add per tree node, roughly.
  static constexpr double kNodeOverhead = 64.0;

  static double pathBytes(const Path& p) {
    return static_cast<double>(p.capacity() * sizeof(p[0]) + sizeof(Path));
  }

  // The distance tables, one per agent: refused up front when they alone exceed the memory
  // limit, and built with an eye on the deadline.
  bool prepare(Outcome& out) {
    const std::size_t n = scenario_.agents.size();
    const double tableBytes = static_cast<double>(n) * scenario_.map.cellCount() * sizeof(int);
    memory_ = tableBytes;
    if (memory_ > memoryLimit_) {
      memoryLimit(out);
      return false;
    }
    int longest = 0;
    for (const Agent& a : scenario_.agents) {
      if (deadline_.passed()) {
        timeLimit(out);
        return false;
      }
      start_.push_back(scenario_.map.index(a.start));
      goal_.push_back(scenario_.map.index(a.goal));
      longest = std::max(longest, dist_.get(static_cast<int>(start_.size()) - 1, start_.back()));
    }
    // Paths rarely take more than twice the longest shortest path.
    table_.reserveRows(2 * longest + 16);
    rootPath_.assign(n, -1);
    rootLb_.assign(n, 0);
    curPath_.assign(n, -1);
    curLb_.assign(n, 0);
    tablePath_.assign(n, -1);
    stamp_.assign(n, 0);
    return true;
  }

  // Plans the agents one by one, each avoiding the conflicts it can with those planned before.
  bool plantRoot(Outcome& out) {
    TreeNode root;
    const std::vector<Constraint> none;
    for (std::size_t a = 0; a < start_.size(); ++a) {
      ecbs::LowLevelResult r = low_.search(start_[a], goal_[a], dist_.row(static_cast<int>(a)),
                                           none, table_, w_, deadline_);
      ++out.lowSearches;
      if (r.status == ecbs::LowLevelResult::kTimeLimit || deadline_.passed()) {
        timeLimit(out);
        return false;
      }
      if (r.status != ecbs::LowLevelResult::kFound) {
        out.status = {StatusKind::kFailed,
                      "agent '" + scenario_.agents[a].name + "' cannot reach its goal"};
        return false;
      }
      root.conflicts += table_.conflicts(r.path);
      memory_ += pathBytes(r.path);
      root.cost += ecbs::arrival(r.path);
      root.lowerBoundSum += r.lowerBound;
      rootLb_[a] = r.lowerBound;
      rootPath_[a] = static_cast<int>(pool_.size());
      tablePath_[a] = rootPath_[a];
      table_.add(r.path);
      pool_.push_back(std::move(r.path));
    }
    out.rootConflicts = root.conflicts;
    nodes_.push_back(root);
    return true;
  }

  // Makes curPath_/curLb_ the solution of node `id` and the table hold exactly those paths.
  void load(int id) {
    if (++generation_ == 0) {
      std::fill(stamp_.begin(), stamp_.end(), 0);
      generation_ = 1;
    }
    for (int n = id; n > 0; n = nodes_[n].parent) {
      const TreeNode& node = nodes_[n];
      if (stamp_[node.agent] == generation_) continue;  // a deeper node replanned it later
      stamp_[node.agent] = generation_;
      curPath_[node.agent] = node.path;
      curLb_[node.agent] = node.lowerBound;
    }
    for (std::size_t a = 0; a < start_.size(); ++a) {
      if (stamp_[a] != generation_) {
        curPath_[a] = rootPath_[a];
        curLb_[a] = rootLb_[a];
      }
      if (tablePath_[a] != curPath_[a]) {
        table_.remove(pool_[tablePath_[a]]);
        table_.add(pool_[curPath_[a]]);
        tablePath_[a] = curPath_[a];
      }
    }
  }

  Outcome& memoryLimit(Outcome& out) {
    std::ostringstream msg;
    msg << "memory limit of " << memoryLimit_ / (1 << 20) << " MiB reached (about "
        << static_cast<long long>(memory_ / (1 << 20)) << " MiB held after " << out.highExpansions
        << " high-level expansions)";
    out.status = {StatusKind::kMemoryLimit, msg.str()};
    return finish(out);
  }

  Outcome& timeLimit(Outcome& out) {
    out.status = {StatusKind::kTimeLimit, deadline_.reachedMessage()};
    return finish(out);
  }

  Outcome& finish(Outcome& out) {
    out.lowExpansions = low_.expansions();
    return out;
  }

  const Scenario& scenario_;
  double w_;
  const Deadline& deadline_;
  double memoryLimit_;
  double memory_ = 0.0;  // bytes held by the tables, paths and tree nodes, estimated
  static std::vector<int> goalCells(const Scenario& scenario) {
    std::vector<int> goals;
    for (const Agent& a : scenario.agents) goals.push_back(scenario.map.index(a.goal));
    return goals;
  }

  ecbs::GridGraph graph_;
  discrete::DistanceTable dist_;  // true distance to each agent's goal, built in prepare()
  ecbs::ConflictTable table_;
  ecbs::LowLevel low_;
  std::vector<int> start_, goal_;
  std::vector<Path> pool_;  // every path found; tree nodes refer to them by index
  std::vector<TreeNode> nodes_;
  std::vector<int> rootPath_, rootLb_;
  std::vector<int> curPath_, curLb_;  // the solution of the node last loaded
  std::vector<int> tablePath_;        // the path of each agent now in table_
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
};

class EcbsPlanner : public Planner {
 public:
  std::string name() const override { return "ecbs"; }
  double maxRadius() const override { return discrete::kMaxRadius; }
  std::vector<ParamSpec> parameters() const override {
    return {realParam("w", 1.1, 1.0, 100.0, "Suboptimality factor"),
            realParam("memory_limit", 2048, 0.0, kInfinity,
                      "MiB its tables and constraint tree may hold; beyond, the run stops (exit 6)",
                      true)};
  }

  PlannerResult solve(const Scenario& scenario, const ParamValues& params,
                      const Deadline& deadline) override {
    if (std::string problem = discrete::checkAgents(scenario, name()); !problem.empty()) {
      return failure(StatusKind::kNotApplicable, std::move(problem));
    }
    const double w = params.real("w");
    HighLevel search(scenario, w, deadline, params.real("memory_limit") * (1 << 20));
    const Outcome out = search.run();
    const auto setCounts = [&](Plan& plan) {
      plan.stats.set("high_level_expansions", out.highExpansions);
      plan.stats.set("high_level_generated", out.highGenerated);
      plan.stats.set("low_level_searches", out.lowSearches);
      plan.stats.set("low_level_expansions", out.lowExpansions);
      plan.stats.set("root_conflicts", out.rootConflicts);
    };
    PlannerResult r = discrete::unitTimeResult(scenario, out.status, out.paths);
    if (r.status.solved())
      r.plan.stats.set("lower_bound", out.lowerBound * discrete::stepOf(scenario));
    setCounts(r.plan);
    return r;
  }
};

}  // namespace

std::unique_ptr<Planner> makeEcbsPlanner() {
  return std::make_unique<EcbsPlanner>();
}

}  // namespace wfsim
