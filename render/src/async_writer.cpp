#include "async_writer.hpp"

#include <cstring>

namespace wfsim::render {

AsyncFrameWriter::AsyncFrameWriter(std::size_t frameBytes, Sink sink)
    : sink_(std::move(sink)), thread_([this] { run(); }) {
  std::lock_guard lock(mutex_);
  buffers_[0].resize(frameBytes);
  buffers_[1].resize(frameBytes);
}

AsyncFrameWriter::~AsyncFrameWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    queued_ = 0;
  }
  changed_.notify_all();
  thread_.join();
}

void AsyncFrameWriter::rethrow() {
  if (error_) std::rethrow_exception(error_);
}

void AsyncFrameWriter::put(const std::uint8_t* frame) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queued_ < 2 || error_; });
  rethrow();
  // The writer never touches buffer next_ while fewer than two frames are queued.
  std::vector<std::uint8_t>& buffer = buffers_[next_];
  lock.unlock();
  std::memcpy(buffer.data(), frame, buffer.size());
  lock.lock();
  next_ ^= 1;
  ++queued_;
  changed_.notify_all();
}

void AsyncFrameWriter::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queued_ == 0 || error_; });
  rethrow();
}

void AsyncFrameWriter::run() {
  int current = 0;
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return queued_ > 0 || stopping_; });
    if (stopping_) return;
    lock.unlock();
    try {
      sink_(buffers_[current].data());
    } catch (...) {
      lock.lock();
      error_ = std::current_exception();
      changed_.notify_all();
      return;
    }
    lock.lock();
    current ^= 1;
    --queued_;
    changed_.notify_all();
  }
}

}  // namespace wfsim::render
