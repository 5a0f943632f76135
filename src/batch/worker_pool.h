// The worker threads of one run: each takes the next index of [0, count) until none is left or
// the pool stops (a stop request such as SIGINT, or Abort). Nothing may escape a worker: the
// first exception stops the others and is kept for the caller, who reports it after every
// finished trial was written.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace hrisim {

class WorkerPool {
 public:
  // One worker's job for one index; false ends that worker (a trial abandoned on a stop).
  using Work = std::function<bool(std::size_t index)>;
  // Called once on each worker's own thread, for what a worker keeps (e.g. its TrialObserver).
  using MakeWork = std::function<Work()>;

  explicit WorkerPool(const std::atomic<bool>* stop = nullptr) : stop_(stop) {}
  ~WorkerPool();  // aborts and joins workers still running
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // `jobs` threads over [0, count); none when count is 0.
  void Start(int jobs, std::size_t count, MakeWork make_work);
  // True once Abort was called or the stop flag is set.
  bool Stopping() const;
  // No worker takes a further index (a failed write).
  void Abort() { abort_ = true; }
  // From a worker: wakes Wait (a trial finished).
  void Notify();
  // While workers run: waits for a Notify, a worker's end or `timeout`, and returns true;
  // false at once when every worker has ended.
  bool Wait(std::chrono::milliseconds timeout);
  void Join();
  // The first exception a worker threw (null when none did); after Join.
  std::exception_ptr failure() const { return failure_; }

 private:
  void Run(const MakeWork& make_work);

  const std::atomic<bool>* stop_;
  std::atomic<bool> abort_{false};
  std::atomic<std::size_t> next_{0};
  std::size_t count_ = 0;
  std::vector<std::thread> threads_;

  std::mutex mu_;  // guards active_ and failure_
  std::condition_variable cv_;
  int active_ = 0;
  std::exception_ptr failure_;
};

}  // namespace hrisim
