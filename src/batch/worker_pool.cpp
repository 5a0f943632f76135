#include "batch/worker_pool.h"

namespace hrisim {

WorkerPool::~WorkerPool() {
  Abort();
  Join();
}

void WorkerPool::Start(int jobs, std::size_t count, MakeWork make_work) {
  count_ = count;
  if (count == 0) return;
  active_ = jobs;
  for (int w = 0; w < jobs; ++w) threads_.emplace_back([this, make_work] { Run(make_work); });
}

bool WorkerPool::Stopping() const {
  return abort_.load(std::memory_order_relaxed) || (stop_ && stop_->load(std::memory_order_relaxed));
}

void WorkerPool::Notify() {
  std::lock_guard<std::mutex> lock(mu_);
  cv_.notify_one();
}

bool WorkerPool::Wait(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mu_);
  if (active_ == 0) return false;
  cv_.wait_for(lock, timeout);
  return true;
}

void WorkerPool::Join() {
  for (std::thread& t : threads_)
    if (t.joinable()) t.join();
}

void WorkerPool::Run(const MakeWork& make_work) {
  try {
    const Work work = make_work();
    while (!Stopping()) {
      const std::size_t j = next_.fetch_add(1);
      if (j >= count_) break;
      if (!work(j)) break;
    }
  } catch (...) {
    std::lock_guard<std::mutex> lock(mu_);
    if (!failure_) failure_ = std::current_exception();
    abort_ = true;
  }
  std::lock_guard<std::mutex> lock(mu_);
  --active_;
  cv_.notify_one();
}

}  // namespace hrisim
