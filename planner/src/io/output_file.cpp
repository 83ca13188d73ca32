#include "wfsim/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "wfsim/errors.hpp"

namespace wfsim {

namespace fs = std::filesystem;

namespace {

// The kernel's own limit on links followed in one lookup.
constexpr int kMaxLinks = 40;

std::string systemError() {
  return std::strerror(errno);
}

}  // namespace

bool isStandardOutput(const fs::path& asGiven) {
  return asGiven == "-";
}

OutputTarget outputTarget(const fs::path& asGiven) {
  const std::string name = asGiven.string();
  if (isStandardOutput(asGiven)) return {OutputKind::kStream, asGiven, true};
  if (name.empty()) throw InputError("-o", "names no file");
  // Follow the links ourselves: the rename must replace the target, never the link.
  fs::path at = asGiven;
  std::error_code ec;
  for (int links = 0;; ++links) {
    const fs::file_status s = fs::symlink_status(at, ec);
    if (ec && ec != std::errc::no_such_file_or_directory) {
      throw InputError(name, "cannot write the file: " + ec.message());
    }
    if (!fs::is_symlink(s)) break;
    if (links == kMaxLinks) throw InputError(name, "is a loop of symbolic links");
    const fs::path to = fs::read_symlink(at, ec);
    if (ec) throw InputError(name, "cannot read the symbolic link: " + ec.message());
    at = to.is_absolute() ? to : at.parent_path() / to;
  }
  const fs::file_status s = fs::status(at, ec);
  if (!fs::exists(s) || fs::is_regular_file(s)) return {OutputKind::kFile, at, false};
  if (fs::is_character_file(s) || fs::is_block_file(s) || fs::is_fifo(s)) {
    return {OutputKind::kStream, asGiven, false};
  }
  throw InputError(name, std::string(fs::is_directory(s) ? "is a folder" : "is not a file") +
                             ": an output is a file, a device, a FIFO or - (standard output)");
}

OutputFile::OutputFile(const fs::path& asGiven)
    : name_(asGiven.string()), target_(outputTarget(asGiven)) {
  if (target_.standardOutput) {
    std::fflush(stdout);  // whatever went to stdout before comes first
    fd_ = STDOUT_FILENO;
    return;
  }
  if (target_.kind == OutputKind::kStream) {
    // A FIFO blocks here until it has a reader, as any writer into it does.
    fd_ = ::open(target_.path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd_ < 0) throw InputError(name_, "cannot write: " + systemError());
    ownsFd_ = true;
    return;
  }
  const fs::path& path = target_.path;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::string tmp = (dir / ("." + path.filename().string() + ".XXXXXX")).string();
  fd_ = ::mkostemp(tmp.data(), O_CLOEXEC);
  if (fd_ < 0) throw InputError(name_, "cannot write the file: " + systemError());
  ownsFd_ = true;
  temporary_ = tmp;
  // The file keeps its permissions when replaced; a new one gets the usual 0644 (mkstemp's
  // temporary is 0600).
  struct stat old {};
  const mode_t mode = ::stat(path.c_str(), &old) == 0 ? old.st_mode & 07777 : 0644;
  ::fchmod(fd_, mode);
}

OutputFile::~OutputFile() {
  if (ownsFd_ && fd_ >= 0) ::close(fd_);
  std::error_code ec;
  if (!temporary_.empty()) fs::remove(temporary_, ec);
}

void OutputFile::write(std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd_, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError(name_, "cannot write: " + systemError());
    text.remove_prefix(static_cast<std::size_t>(n));
  }
}

void OutputFile::commit() {
  if (temporary_.empty()) return;
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw InputError(name_, "cannot write the file: " + systemError());
  std::error_code ec;
  fs::rename(temporary_, target_.path, ec);
  if (ec) throw InputError(name_, "cannot write the file: " + ec.message());
  temporary_.clear();
}

void writeOutputFile(const fs::path& asGiven, std::string_view text) {
  OutputFile out(asGiven);
  out.write(text);
  out.commit();
}

}  // namespace wfsim
