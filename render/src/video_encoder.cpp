#include "video_encoder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "wfsim/errors.hpp"
#include "wfsim/output_file.hpp"

extern char** environ;

namespace wfsim::render {
namespace {

// x264 at its default quality (crf 23); "superfast" spends about 7 ms of CPU on a 1280x720
// frame here, veryfast 9 ms for files half the size: the renderer needs the other core.
constexpr const char* kPreset = "superfast";
// ffmpeg writes the temporary through the descriptor it inherits, never by its name: a run
// interrupted before ffmpeg opened its output cannot then have ffmpeg create the temporary again
// after the guard removed it. (/proc reopens the same file, so +faststart's second pass works.)
constexpr const char* kOutputFd = "/proc/self/fd/3";
// A stream cannot be read back: ffmpeg writes the descriptor itself, as a fragmented mp4.
constexpr const char* kStreamOutput = "pipe:3";
constexpr const char* kStreamFlags = "frag_keyframe+empty_moov";

int waitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return status;
}

std::string lastLine(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

}  // namespace

std::optional<std::filesystem::path> findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::filesystem::path candidate =
        std::filesystem::path(dir.empty() ? "." : dir) / program;
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
  }
  return std::nullopt;
}

VideoEncoder::VideoEncoder(const std::filesystem::path& out, int width, int height, double fps)
    : frameBytes_(static_cast<std::size_t>(width) * height * 4) {
  const std::optional<std::filesystem::path> ffmpeg = findOnPath("ffmpeg");
  if (!ffmpeg) {
    throw ToolError("ffmpeg was not found on PATH; install ffmpeg to write " +
                        out.filename().string() + ", or give -o DIR/ for PNG frames",
                    kExitMissingTool);
  }
  out_ = std::make_unique<OutputFile>(out);
  const bool stream = out_->target().kind == OutputKind::kStream;
  std::string log = (std::filesystem::temp_directory_path() / "wfsim-ffmpeg-XXXXXX").string();
  const int logFd = ::mkostemp(log.data(), O_CLOEXEC);
  if (logFd < 0) {
    out_.reset();
    throw ToolError("cannot create a log file for ffmpeg");
  }
  log_ = log;
  int sockets[2];
  // A socket rather than a pipe: send(MSG_NOSIGNAL) reports a dead ffmpeg as EPIPE without a
  // process-wide SIGPIPE handler.
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) < 0) {
    ::close(logFd);
    stop();
    throw ToolError("cannot open a pipe to ffmpeg");
  }
  fd_ = sockets[0];
  const int buffer = 4 << 20;
  ::setsockopt(fd_, SOL_SOCKET, SO_SNDBUF, &buffer, sizeof buffer);

  char size[32], rate[32];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  const std::vector<std::string> args = {
      "ffmpeg",      "-hide_banner", "-loglevel",
      "error",       "-y",           "-f",
      "rawvideo",    "-pix_fmt",     "rgba",
      "-video_size", size,           "-framerate",
      rate,          "-i",           "pipe:0",
      "-an",         "-c:v",         "libx264",
      "-preset",     kPreset,        "-pix_fmt",
      "yuv420p",     "-movflags",    stream ? kStreamFlags : "+faststart",
      "-f",          "mp4",          stream ? kStreamOutput : kOutputFd};
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // First: the output may be our standard output, which the next actions replace.
  posix_spawn_file_actions_adddup2(&actions, out_->fd(), 3);
  posix_spawn_file_actions_adddup2(&actions, sockets[1], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, logFd, STDERR_FILENO);
  const int rc = ::posix_spawn(&pid_, ffmpeg->c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(sockets[1]);
  ::close(logFd);
  if (rc != 0) {
    pid_ = -1;
    stop();
    throw ToolError("cannot start ffmpeg: " + std::string(std::strerror(rc)), kExitMissingTool);
  }
}

VideoEncoder::~VideoEncoder() {
  stop();
}

void VideoEncoder::stop() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    waitFor(pid_);
    pid_ = -1;
  }
  out_.reset();  // removes the temporary unless committed
  std::error_code ec;
  if (!log_.empty()) std::filesystem::remove(log_, ec);
  log_.clear();
}

void VideoEncoder::fail(const std::string& what) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);  // it has logged why it stopped reading; make sure it goes
    waitFor(pid_);
  }
  pid_ = -1;
  const std::string detail = log_.empty() ? "" : lastLine(log_);
  stop();
  throw ToolError("ffmpeg " + what + (detail.empty() ? "" : ": " + detail));
}

void VideoEncoder::write(const std::uint8_t* rgba) {
  std::size_t done = 0;
  while (done < frameBytes_) {
    const ssize_t n = ::send(fd_, rgba + done, frameBytes_ - done, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("stopped reading frames");
    }
    done += static_cast<std::size_t>(n);
  }
}

void VideoEncoder::finish() {
  ::close(fd_);
  fd_ = -1;
  const int status = waitFor(pid_);
  pid_ = -1;
  if (status < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) fail("failed");
  try {
    out_->commit();
  } catch (const InputError&) {
    stop();
    throw;
  }
  stop();
}

}  // namespace wfsim::render
