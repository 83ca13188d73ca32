// Simulation result reader (planner/src/io/sim_result.cpp), for a fixed two-agent scenario: an
// accepted result is written and read back with the same counts, contacts and faults. The reader
// takes a file, so each input goes through one temporary file of this process.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fuzz_util.hpp"
#include "wfsim/sim_result.hpp"

namespace {

const wfsim::Scenario& scenario() {
  static const wfsim::Scenario s = [] {
    wfsim::Scenario sc;
    sc.map = wfsim::GridMap(6, 4);
    sc.agents = {{"agent0", {0, 0}, {5, 3}}, {"agent1", {5, 0}, {0, 3}}};
    return sc;
  }();
  return s;
}

std::filesystem::path scratch(const char* name) {
  return std::filesystem::temp_directory_path() /
         ("wfsim-fuzz-" + std::to_string(::getpid()) + "-" + name);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wfsim;
  const auto in = scratch("in.yaml");
  const auto out = scratch("out.yaml");
  std::ofstream(in, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  fuzz::acceptOrRefuse([&] {
    const sim::SimResult r = sim::readSimResultFile(in, scenario());
    sim::writeSimResultFile(out, r, scenario());
    sim::SimResult back;
    try {
      back = sim::readSimResultFile(out, scenario());
    } catch (const InputError& e) {
      fuzz::roundTripBroken(std::string("the written result is refused: ") + e.what(), "");
    }
    if (back.robotContacts != r.robotContacts || back.wallContacts != r.wallContacts ||
        back.contacts.size() != r.contacts.size() || back.delays.size() != r.delays.size() ||
        back.slowdown.has_value() != r.slowdown.has_value() || back.steps != r.steps ||
        back.unfinished != r.unfinished || back.scenarioDigest != r.scenarioDigest ||
        back.planDigest != r.planDigest) {
      fuzz::roundTripBroken("the result's counts", "");
    }
    for (std::size_t i = 0; i < r.contacts.size(); ++i) {
      const auto& a = r.contacts[i];
      const auto& b = back.contacts[i];
      if (a.a != b.a || a.b != b.b || a.start != b.start || a.end != b.end ||
          a.maxDepth != b.maxDepth) {
        fuzz::roundTripBroken("contact " + std::to_string(i), "");
      }
    }
  });
  std::error_code ec;
  std::filesystem::remove(in, ec);
  std::filesystem::remove(out, ec);
  return 0;
}
