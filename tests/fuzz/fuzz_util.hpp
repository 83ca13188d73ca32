#pragma once

// What every fuzz target shares: the input as text, and the one failure the contract allows.
// A reader either accepts its input, and then what the writer makes of the result reads back the
// same; or refuses it with an InputError. Any other exception escapes to libFuzzer, which reports
// it as a crash, like a sanitizer report, a timeout or too much memory.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "wfsim/errors.hpp"

namespace wfsim::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A broken round trip: print what differs and abort, which libFuzzer records with the input.
[[noreturn]] inline void roundTripBroken(const std::string& what, const std::string& written) {
  std::fprintf(stderr, "round trip broken: %s\nwritten:\n%s\n", what.c_str(), written.c_str());
  std::abort();
}

// Runs read(); an InputError is a refusal, which the contract allows.
template <class F>
void acceptOrRefuse(F&& read) {
  try {
    read();
  } catch (const InputError&) {
  }
}

// A line reader agrees with yaml-cpp alone: read(text, treeOnly) gives the same result both ways,
// compared as show(result), or refuses the text with the same message.
template <class Read, class Show>
void lineReaderAgrees(const std::string& text, Read&& read, Show&& show) {
  auto reading = [&](bool treeOnly) {
    try {
      return show(read(text, treeOnly));
    } catch (const InputError& e) {
      return std::string("refused: ") + e.what();
    }
  };
  const std::string fast = reading(false);
  if (fast != reading(true))
    roundTripBroken("the line reader and yaml-cpp differ; line reader:\n" + fast, text);
}

}  // namespace wfsim::fuzz
