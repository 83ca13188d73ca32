#include "commands.hpp"
#include "wfsim/errors.hpp"

namespace wfsim::cli {

void addBenchCommand(CLI::App& app, Registry& registry) {
  CLI::App* sub = app.add_subcommand("bench", "(not yet available)");
  sub->allow_extras();
  registry.add(sub, [] {
    throw PlanningError("'bench' is not available yet");
    return kExitOk;
  });
}

}  // namespace wfsim::cli
