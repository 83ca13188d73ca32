#pragma once

// Raw RGBA frames piped into an ffmpeg child process that encodes H.264 (libx264, yuv420p) into
// an mp4. A file is written under a temporary name and renamed only when ffmpeg succeeds; a
// failure, or an encoder dropped before finish(), stops ffmpeg and removes the temporary. A device,
// a FIFO or standard output ("-") gets a fragmented mp4 straight through, the form that needs no
// seeking back.

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace wfsim {
class OutputFile;
}

namespace wfsim::render {

// The full path of `program` found on PATH, as execvp would.
std::optional<std::filesystem::path> findOnPath(const std::string& program);

class VideoEncoder {
 public:
  // Throws ToolError(kExitMissingTool) when ffmpeg is missing, InputError when `out` cannot
  // be written. Width and height must be even.
  VideoEncoder(const std::filesystem::path& out, int width, int height, double fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void write(const std::uint8_t* rgba);  // width * height * 4 bytes
  void finish();

 private:
  [[noreturn]] void fail(const std::string& what);
  void stop();

  std::unique_ptr<OutputFile> out_;
  std::filesystem::path log_;
  std::size_t frameBytes_;
  int fd_ = -1;  // our end of the socket feeding ffmpeg's stdin
  pid_t pid_ = -1;
};

}  // namespace wfsim::render
