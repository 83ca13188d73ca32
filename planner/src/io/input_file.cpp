#include "io/input_file.hpp"

#include <fstream>
#include <iterator>

#include "wfsim/errors.hpp"

namespace wfsim {

std::string readRegularFile(const std::filesystem::path& path, std::uintmax_t maxBytes) {
  const std::string name = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError(name, "cannot open the file");
  if (!std::filesystem::is_regular_file(status)) throw InputError(name, "is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(name, "cannot open the file");
  std::string text;
  // Read in chunks up to the bound: the size on disk may change while we read.
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > maxBytes) {
      throw InputError(name, "is larger than " + std::to_string(maxBytes >> 20) + " MiB");
    }
  }
  if (in.bad()) throw InputError(name, "cannot read the file");
  return text;
}

}  // namespace wfsim
