#include <array>
#include <charconv>
#include <iostream>

#include "commands.hpp"
#include "inputs.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/sim/simulator.hpp"

namespace wfsim::cli {

namespace {

// The fields of "A:B:C", split at the last two colons so that A may hold colons itself.
std::array<std::string, 3> threeFields(const std::string& text, const std::string& flag,
                                       const std::string& form) {
  const std::size_t second = text.rfind(':');
  const std::size_t first =
      second == std::string::npos || second == 0 ? std::string::npos : text.rfind(':', second - 1);
  if (first == std::string::npos)
    throw InputError(flag, "'" + text + "' is not of the form " + form);
  return {text.substr(0, first), text.substr(first + 1, second - first - 1),
          text.substr(second + 1)};
}

template <class T>
T parseNumber(const std::string& text, const std::string& flag, const std::string& what) {
  T v{};
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || text.empty())
    throw InputError(flag, what + " '" + text + "' is not a number");
  return v;
}

int agentIndex(const Scenario& s, const std::string& who) {
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    if (s.agents[i].name == who) return static_cast<int>(i);
  }
  int index = -1;
  auto [ptr, ec] = std::from_chars(who.data(), who.data() + who.size(), index);
  if (ec == std::errc() && ptr == who.data() + who.size() && index >= 0 &&
      index < static_cast<int>(s.agents.size()))
    return index;
  throw InputError("--delay", "no agent named '" + who + "' in the scenario");
}

}  // namespace

void addSimulateCommand(CLI::App& app, Registry& registry) {
  struct Options {
    InputOptions input;
    std::string mode = "detect";
    std::string output;
    bool failOnContact = false;
    std::vector<std::string> delays;
    std::string slowdown;
    sim::SimOptions sim;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "simulate", "Execute a plan with Box2D disc robots and count the contacts");
  addInputOptions(sub, opt->input, true);
  sub->add_option("--hz", opt->sim.hz, "Physics steps per second")
      ->check(CLI::Range(1.0, 1e5))
      ->capture_default_str();
  sub->add_option("--mode", opt->mode,
                  "detect (robots stay on their reference, overlaps are counted) or physical "
                  "(robots push each other)")
      ->check(CLI::IsMember({"detect", "physical"}))
      ->capture_default_str();
  sub->add_option("--tolerance", opt->sim.tolerance,
                  "Box2D overlap depth that counts as a contact (sampled at each step; the exact "
                  "check of validate and the planners uses 1e-6)")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  sub->add_option("-o,--output", opt->output, "Result YAML to write");
  sub->add_flag("--fail-on-contact", opt->failOnContact, "Exit with 3 when any contact occurred");
  sub->add_option("--delay", opt->delays,
                  "AGENT:T:D, the agent stops at time T for D (repeatable: --delay A --delay B)")
      ->allow_extra_args(false)
      ->take_all();
  sub->add_option("--slowdown", opt->slowdown,
                  "P:FACTOR:SEED, each robot runs FACTOR times slower with probability P");
  registry.add(sub, [opt] {
    const LoadedRun run = loadScenarioAndPlan(opt->input, true);
    const Scenario& s = run.scenario;
    const Plan& plan = run.plan;
    sim::SimOptions o = opt->sim;
    o.mode = opt->mode == "physical" ? sim::Mode::kPhysical : sim::Mode::kDetect;
    for (const std::string& d : opt->delays) {
      const auto f = threeFields(d, "--delay", "AGENT:T:D");
      o.delays.push_back({agentIndex(s, f[0]), parseNumber<double>(f[1], "--delay", "the time"),
                          parseNumber<double>(f[2], "--delay", "the duration")});
    }
    if (!opt->slowdown.empty()) {
      const auto f = threeFields(opt->slowdown, "--slowdown", "P:FACTOR:SEED");
      o.slowdown = sim::Slowdown{parseNumber<double>(f[0], "--slowdown", "the probability"),
                                 parseNumber<double>(f[1], "--slowdown", "the factor"),
                                 parseNumber<std::uint64_t>(f[2], "--slowdown", "the seed")};
    }
    const sim::SimResult r = sim::simulate(s, plan, o);
    if (!opt->output.empty()) sim::writeSimResultFile(opt->output, r, s);
    std::cout << sim::summaryLine(r) << "\n";
    const bool contact = r.robotContacts + r.wallContacts > 0;
    return opt->failOnContact && contact ? kExitConflict : kExitOk;
  });
}

}  // namespace wfsim::cli
