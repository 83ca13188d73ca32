#include "commands.hpp"
#include "wfsim/errors.hpp"

namespace wfsim::cli {

void addDemoCommand(CLI::App& app, Registry& registry) {
  CLI::App* sub = app.add_subcommand("demo", "(not yet available)");
  sub->allow_extras();
  registry.add(sub, [] {
    throw PlanningError("'demo' is not available yet");
    return kExitOk;
  });
}

}  // namespace wfsim::cli
