#pragma once

// Turns per-sample overlaps into contact episodes: one record per pair from the first sample
// deeper than the tolerance to the last, with the deepest sample's depth and position.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "wfsim/sim/simulator.hpp"

namespace wfsim::sim {

// Robots a < b, or robot a against wall box `box`.
std::uint64_t pairKey(int a, int b, int box);

class ContactLog {
 public:
  // True when the pair was deeper than the tolerance at the previous sample.
  bool active(std::uint64_t key) const { return open_.contains(key); }
  // One sample deeper than the tolerance; `sample` carries the pair, position and depth.
  void observe(std::uint64_t key, double t, const ContactRecord& sample);
  // Ends the episodes that the sample at time t did not observe.
  void endSample();
  // Ends all episodes; returns every record by start time.
  std::vector<ContactRecord> finish();

 private:
  struct Open {
    ContactRecord record;
    long long lastSample = 0;
  };
  std::unordered_map<std::uint64_t, Open> open_;
  std::vector<ContactRecord> closed_;
  long long sample_ = 0;
};

}  // namespace wfsim::sim
