#pragma once

// The disturbance and execution flags of `wfsim simulate`, parsed once for every command that
// takes them (simulate, bench --simulate): the same forms and the same one-line errors.

#include <array>
#include <cstdint>
#include <string>

#include "wfsim/sim/simulator.hpp"

namespace wfsim::cli {

// The fields of "A:B:C", split at the last two colons so that A may hold colons itself. Throws
// InputError(flag, ...) naming `form` when there are fewer.
std::array<std::string, 3> threeFields(const std::string& text, const std::string& flag,
                                       const std::string& form);
// The whole of `text` as a number; InputError(flag, "<what> '<text>' is not a number") else.
double parseDoubleField(const std::string& text, const std::string& flag, const std::string& what);
std::uint64_t parseSeedField(const std::string& text, const std::string& flag,
                             const std::string& what);

// --stalls "P:DMIN:DMAX:SEED", P in [0, 1], 0 <= DMIN <= DMAX finite.
sim::Stalls parseStalls(const std::string& text);
// --slowdown "P:FACTOR:SEED".
sim::Slowdown parseSlowdown(const std::string& text);
// --execution "timed" or "ordered".
sim::Execution parseExecution(const std::string& text);

}  // namespace wfsim::cli
