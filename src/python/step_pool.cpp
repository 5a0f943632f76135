#include "python/step_pool.h"

#include <algorithm>

namespace hrisim {

StepPool::StepPool(std::size_t count, std::size_t threads) : count_(count) {
  threads = std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(count, 1));
  errors_.resize(threads);
  for (std::size_t t = 1; t < threads; ++t) threads_.emplace_back([this, t] { Work(t); });
}

StepPool::~StepPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void StepPool::Share(std::size_t thread, const std::function<void(std::size_t)>& fn, std::exception_ptr* error) const {
  try {
    for (std::size_t k = thread; k < count_; k += threads_.size() + 1) fn(k);
  } catch (...) {
    *error = std::current_exception();
  }
}

void StepPool::Work(std::size_t thread) {
  unsigned long seen = 0;
  for (;;) {
    const std::function<void(std::size_t)>* fn;
    {
      std::unique_lock<std::mutex> lock(mu_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      fn = fn_;
    }
    Share(thread, *fn, &errors_[thread]);
    {
      std::lock_guard<std::mutex> lock(mu_);
      --running_;
    }
    done_.notify_one();
  }
}

void StepPool::Run(const std::function<void(std::size_t)>& fn) {
  std::fill(errors_.begin(), errors_.end(), nullptr);
  {
    std::lock_guard<std::mutex> lock(mu_);
    fn_ = &fn;
    running_ = threads_.size();
    ++generation_;
  }
  wake_.notify_all();
  Share(0, fn, &errors_[0]);
  {
    std::unique_lock<std::mutex> lock(mu_);
    done_.wait(lock, [&] { return running_ == 0; });
  }
  for (const std::exception_ptr& e : errors_)
    if (e) std::rethrow_exception(e);
}

}  // namespace hrisim
