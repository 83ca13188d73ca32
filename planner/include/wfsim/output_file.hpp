#pragma once

// Where a command's output goes, one policy for every command that writes. A regular file, or a
// path where nothing is yet, is written to a temporary ".NAME.XXXXXX" beside it and renamed over
// it when complete, so that no half-written file is ever left; a symbolic link is followed to its
// target first (the link stays, its target gets the new content). A character or block device, a
// FIFO, or "-" (standard output) is written straight through. Anything else (a folder, a socket)
// is refused.

#include <filesystem>
#include <string>
#include <string_view>

namespace wfsim {

enum class OutputKind {
  kFile,    // written to a temporary and renamed over `path`
  kStream,  // written straight through
};

struct OutputTarget {
  OutputKind kind = OutputKind::kFile;
  // kFile: the file to replace, symbolic links resolved; kStream: the path as given.
  std::filesystem::path path;
  bool standardOutput = false;  // "-"
};

// True for "-", which names standard output.
bool isStandardOutput(const std::filesystem::path& asGiven);

// Where `asGiven` leads under the policy. Throws InputError naming `asGiven` for a folder, a
// socket or a loop of symbolic links.
OutputTarget outputTarget(const std::filesystem::path& asGiven);

// One output being written. For a file, the temporary is removed unless commit() renamed it.
class OutputFile {
 public:
  explicit OutputFile(const std::filesystem::path& asGiven);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const OutputTarget& target() const { return target_; }
  // The descriptor to write to: the temporary's or the stream's.
  int fd() const { return fd_; }
  // All of `text`; throws InputError naming the output when the write fails.
  void write(std::string_view text);
  // A file: closes the temporary and renames it over the target. A stream: nothing more to do.
  void commit();

 private:
  std::string name_;  // as given, for messages
  OutputTarget target_;
  std::filesystem::path temporary_;
  int fd_ = -1;
  bool ownsFd_ = false;
};

// The whole of `text` to `asGiven` by the policy above.
void writeOutputFile(const std::filesystem::path& asGiven, std::string_view text);

}  // namespace wfsim
