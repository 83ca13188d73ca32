#pragma once

// A flag that would do nothing is refused, not ignored: a user who gives it expects an effect.

#include <CLI/CLI.hpp>
#include <initializer_list>
#include <string>

namespace wfsim::cli {

// Throws InputError(FLAG, why) for the first of `flags` given on `sub`'s command line.
void refuseGiven(const CLI::App& sub, std::initializer_list<const char*> flags,
                 const std::string& why);

}  // namespace wfsim::cli
