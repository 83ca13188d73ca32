#pragma once

// Discrete plans as other MAPF tools write them: one cell per agent per unit time step. Read
// into wfsim plans (and their scenarios), and written from wfsim's unit-time plans.

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim {

struct DiscretePlan {
  std::vector<std::vector<Cell>> paths;  // by agent, its cell at t = 0, 1, 2, ...
};

// Reads the common text, one line an agent, `Agent i: (row,col)->(row,col)->...` (as BTPG's and
// other MAPF planners' published plans; a trailing `->` allowed, agents 0..n-1 each once), or
// lacam3's log (`solution=`, then one line a step, `t:(x,y),(x,y),...`, x the column). Every cell
// must lie on `map` and be free, and every step lead to a 4-neighbour or stay. Throws InputError
// naming `file`, the line and the column.
DiscretePlan parseDiscretePlan(const std::string& text, const std::string& file,
                               const GridMap& map);

// The same from a file (a regular file of at most 1 GiB).
DiscretePlan readDiscretePlanFile(const std::filesystem::path& path, const GridMap& map);

// The common text: `Agent i: (row,col)->...->` for each agent, up to its own last step.
void writeAgentLines(std::ostream& out, const DiscretePlan& plan);

// lacam3's log, which Kei18's mapf-visualizer reads: its header (agents, map_file, solver,
// solved, the sum of costs and makespan with their 4-connected lower bounds, the sum of loss,
// comp_time in ms), starts, goals, then one line per step with every agent's (x,y), an agent that
// has arrived staying at its goal.
void writeLacamLog(std::ostream& out, const DiscretePlan& plan, const GridMap& map,
                   const std::string& mapName, const std::string& solver, double compTimeMs);

// The cells of a unit-time plan: every waypoint on a cell centre at a whole time, every piece a
// wait or a straight 4-connected run at one cell per time unit. Throws InputError naming `where`,
// the agent and the waypoint when the plan is not one (any-angle or continuous-time plans), or,
// when `map` is given, a cell lies outside it.
DiscretePlan discretePlanOf(const Plan& plan, const GridMap* map, const std::string& where);

// The scenario of a discrete plan: agent<i> from its first cell to its last, radius sqrt(2)/4
// (the largest that unit-time plans without vertex and swap conflicts keep apart), speed 1.
Scenario scenarioOfDiscretePlan(const DiscretePlan& plan, const GridMap& map,
                                const std::string& mapFile);

// The wfsim plan of a discrete plan for that scenario: each agent's cells one time unit apart,
// its straight runs and waits merged; the common statistics filled (algorithm `imported`).
Plan planOfDiscretePlan(const DiscretePlan& plan, const Scenario& scenario);

}  // namespace wfsim
