#pragma once

// Hands frames to a writer thread, so rendering frame k + 1 overlaps sending frame k to ffmpeg
// (which blocks while ffmpeg converts and encodes). Two buffers: put() waits only when the
// writer is a whole frame behind.

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace wfsim::render {

class AsyncFrameWriter {
 public:
  using Sink = std::function<void(const std::uint8_t*)>;
  AsyncFrameWriter(std::size_t frameBytes, Sink sink);
  ~AsyncFrameWriter();  // stops without writing what is queued
  AsyncFrameWriter(const AsyncFrameWriter&) = delete;
  AsyncFrameWriter& operator=(const AsyncFrameWriter&) = delete;

  // Copies the frame and queues it; rethrows the sink's error, if it failed.
  void put(const std::uint8_t* frame);
  // Waits until every queued frame is written; rethrows the sink's error.
  void finish();

 private:
  void run();
  void rethrow();

  Sink sink_;
  std::vector<std::uint8_t> buffers_[2];
  std::mutex mutex_;
  std::condition_variable changed_;
  int queued_ = 0;  // frames waiting or being written (0..2)
  int next_ = 0;    // the buffer put() fills next
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: starts after everything it uses exists
};

}  // namespace wfsim::render
