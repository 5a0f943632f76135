// A thread that encodes and writes PNG files handed to it, for renders made alongside trials.
#pragma once

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

#include "render/renderer.h"

namespace hrisim {

// PNG encoding costs more than rendering a frame here, so the simulation threads hand their
// images to one encoder thread. The queue is bounded: a slow disk slows the workers instead of filling memory.
class PngEncoder {
 public:
  explicit PngEncoder(std::size_t max_queued) : max_queued_(max_queued), thread_([this] { Loop(); }) {}
  ~PngEncoder() { Finish(); }
  PngEncoder(const PngEncoder&) = delete;
  PngEncoder& operator=(const PngEncoder&) = delete;

  void Write(std::string path, Image image) {
    std::unique_lock<std::mutex> lock(mu_);
    space_.wait(lock, [&] { return queue_.size() < max_queued_; });
    queue_.emplace_back(std::move(path), std::move(image));
    ready_.notify_one();
  }

  // Writes what is queued and stops; returns the number of files that could not be written.
  std::size_t Finish() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      closing_ = true;
      ready_.notify_one();
    }
    if (thread_.joinable()) thread_.join();
    return failures_;
  }

 private:
  void Loop() {
    std::unique_lock<std::mutex> lock(mu_);
    while (true) {
      ready_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;
      auto [path, image] = std::move(queue_.front());
      queue_.pop_front();
      space_.notify_one();
      lock.unlock();
      try {
        WritePng(path, image);
      } catch (const std::exception& e) {
        if (failures_ == 0) std::fprintf(stderr, "warning: %s\n", e.what());
        ++failures_;
      } catch (...) {  // nothing may escape this thread (std::terminate)
        ++failures_;
      }
      lock.lock();
    }
  }

  const std::size_t max_queued_;
  std::mutex mu_;
  std::condition_variable ready_, space_;
  std::deque<std::pair<std::string, Image>> queue_;
  bool closing_ = false;
  std::size_t failures_ = 0;  // only the encoder thread writes it before Finish() joins
  std::thread thread_;
};

}  // namespace hrisim
