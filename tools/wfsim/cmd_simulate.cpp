#include "commands.hpp"
#include "wfsim/errors.hpp"

namespace wfsim::cli {

void addSimulateCommand(CLI::App& app, Registry& registry) {
  CLI::App* sub = app.add_subcommand("simulate", "(not yet available)");
  sub->allow_extras();
  registry.add(sub, [] {
    throw PlanningError("'simulate' is not available yet");
    return kExitOk;
  });
}

}  // namespace wfsim::cli
