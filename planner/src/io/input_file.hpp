#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace wfsim {

// The whole content of a regular file of at most maxBytes. Throws InputError naming only the path
// for a missing file, a device, a folder or a file that is too large, so that no reader blocks on
// /dev/zero or echoes a file it was not meant to read.
std::string readRegularFile(const std::filesystem::path& path, std::uintmax_t maxBytes);

}  // namespace wfsim
