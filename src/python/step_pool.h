// The threads of a VectorEnv (docs/python.md#vectorenv): persistent, so a step costs two wake-ups
// rather than a thread start per environment. Run(fn) calls fn(k) for every k in [0, count),
// environment k on thread k % threads (thread 0 is the caller), and returns when all have; the
// first exception is rethrown after every call has ended.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace hrisim {

class StepPool {
 public:
  StepPool(std::size_t count, std::size_t threads);
  ~StepPool();
  StepPool(const StepPool&) = delete;
  StepPool& operator=(const StepPool&) = delete;

  void Run(const std::function<void(std::size_t)>& fn);
  std::size_t threads() const { return threads_.size() + 1; }

 private:
  void Share(std::size_t thread, const std::function<void(std::size_t)>& fn, std::exception_ptr* error) const;
  void Work(std::size_t thread);

  std::size_t count_;
  std::vector<std::thread> threads_;
  std::mutex mu_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* fn_ = nullptr;
  unsigned long generation_ = 0;
  std::size_t running_ = 0;
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;  // per thread
};

}  // namespace hrisim
