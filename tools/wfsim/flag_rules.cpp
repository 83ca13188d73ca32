#include "flag_rules.hpp"

#include "wfsim/errors.hpp"

namespace wfsim::cli {

void refuseGiven(const CLI::App& sub, std::initializer_list<const char*> flags,
                 const std::string& why) {
  for (const char* flag : flags) {
    if (sub.count(flag) > 0) throw InputError(flag, why);
  }
}

}  // namespace wfsim::cli
