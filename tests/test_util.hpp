#pragma once

// Helpers shared by the suites: run the wfsim binary, make temporary folders, draw instances.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace wfsim::testing {

// True when the sanitizer build runs the tests (tools/setup sets WFSIM_SANITIZED=1 there); heavy
// sweeps shrink then.
inline bool sanitized() {
  const char* v = std::getenv("WFSIM_SANITIZED");
  return v && std::string(v) == "1";
}

struct CliResult {
  int exitCode = -1;
  std::string out;  // standard output and standard error together
};

// Runs a shell command; its standard output and error together, and its exit code.
inline CliResult runCommand(const std::string& command) {
  CliResult r;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Defined in the build folder's generated test_paths.cpp.
const char* sourceDirPath();
const char* wfsimBinaryPath();

inline std::string wfsimBinary() {
  return wfsimBinaryPath();
}

// Runs `wfsim ARGS` in folder `cwd` (the current one when empty).
inline CliResult runWfsim(const std::string& args, const std::string& cwd = "") {
  return runCommand((cwd.empty() ? "" : "cd '" + cwd + "' && ") + wfsimBinary() + " " + args);
}

inline std::filesystem::path sourceDir() {
  return sourceDirPath();
}
inline std::filesystem::path scenarioDir() {
  return sourceDir() / "scenarios";
}

// A fresh folder under the system temporary directory, removed when the object goes.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "wfsim-test-XXXXXX").string();
    path_ = ::mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace wfsim::testing
