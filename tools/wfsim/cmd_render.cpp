#include "commands.hpp"
#include "wfsim/errors.hpp"

namespace wfsim::cli {

void addRenderCommand(CLI::App& app, Registry& registry) {
  CLI::App* sub = app.add_subcommand("render", "(not yet available)");
  sub->allow_extras();
  registry.add(sub, [] {
    throw PlanningError("'render' is not available yet");
    return kExitOk;
  });
}

}  // namespace wfsim::cli
