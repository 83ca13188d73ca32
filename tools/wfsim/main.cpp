#include <unistd.h>

#include <iostream>
#include <string>

#include "commands.hpp"
#include "wfsim/errors.hpp"

namespace wfsim::cli {

bool stderrIsTerminal() {
  return ::isatty(STDERR_FILENO) != 0;
}

namespace {

// An error line with every run of more digits than any number wfsim prints (a double's 17, a
// 64-bit integer's 20) cut to its first 12: a 300-digit argument, or a huge double printed in
// fixed notation, is named, not echoed whole.
std::string withLongNumbersCut(const std::string& message) {
  constexpr std::size_t kLongest = 24, kKept = 12;
  std::string out;
  for (std::size_t i = 0; i < message.size();) {
    std::size_t j = i;
    while (j < message.size() && message[j] >= '0' && message[j] <= '9') ++j;
    if (j == i) {
      out += message[i++];
      continue;
    }
    out += j - i > kLongest
               ? message.substr(i, kKept) + "... (" + std::to_string(j - i) + " digits)"
               : message.substr(i, j - i);
    i = j;
  }
  return out;
}

}  // namespace

}  // namespace wfsim::cli

int main(int argc, char** argv) {
  using namespace wfsim;
  CLI::App app{"wfsim: multi-robot path planning in well-formed infrastructures"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "wfsim 0.1.0");
  cli::Registry registry;
  cli::addGenerateCommand(app, registry);
  cli::addCheckWfiCommand(app, registry);
  cli::addPlanCommand(app, registry);
  cli::addValidateCommand(app, registry);
  cli::addSimulateCommand(app, registry);
  cli::addRenderCommand(app, registry);
  cli::addViewCommand(app, registry);
  cli::addBenchCommand(app, registry);
  cli::addDemoCommand(app, registry);
  cli::addLifelongCommand(app, registry);
  cli::addConvertCommand(app, registry);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return kExitOk;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return kExitOk;
  } catch (const CLI::CallForVersion&) {
    std::cout << "wfsim 0.1.0\n";
    return kExitOk;
  } catch (const CLI::Success&) {
    return kExitOk;  // a flag that printed what was asked, such as plan --help-params
  } catch (const CLI::ParseError& e) {
    std::cerr << "wfsim: " << cli::withLongNumbersCut(e.what()) << " (see wfsim --help)\n";
    return kExitBadInput;
  }
  try {
    for (const auto& [sub, run] : registry.commands) {
      if (sub->parsed()) return run();
    }
  } catch (const InputError& e) {
    std::cerr << "wfsim: " << cli::withLongNumbersCut(e.what()) << "\n";
    return kExitBadInput;
  } catch (const ToolError& e) {
    std::cerr << "wfsim: " << cli::withLongNumbersCut(e.what()) << "\n";
    return e.exitCode();
  } catch (const std::exception& e) {
    std::cerr << "wfsim: internal error: " << e.what() << "\n";
    return 70;
  }
  return kExitBadInput;
}
