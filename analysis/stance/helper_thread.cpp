#include "analysis/stance/helper_thread.h"

#include <chrono>
#include <utility>

namespace holostep::stance {
namespace {

// Waking a sleeping thread costs 10-50 us on this kind of VM, a tenth of a small take's analysis;
// both sides spin this long on the atomic counter before they sleep.
constexpr auto kSpin = std::chrono::microseconds(200);

}  // namespace

HelperThread::HelperThread() : thread_([this] { loop(); }) {}

HelperThread::~HelperThread() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

HelperThread::Ticket HelperThread::submit(std::function<void()> task) {
  Ticket t = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(task));
    t = submitted_.load(std::memory_order_relaxed) + 1;
    submitted_.store(t, std::memory_order_release);
  }
  wake_.notify_one();
  return t;
}

void HelperThread::wait(Ticket t) {
  const auto spin_until = std::chrono::steady_clock::now() + kSpin;
  while (finished_.load(std::memory_order_acquire) < t &&
         std::chrono::steady_clock::now() < spin_until) {
  }
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return finished_.load(std::memory_order_acquire) >= t; });
  if (failure_ != nullptr && failed_ticket_ == t) {
    std::exception_ptr e = std::exchange(failure_, nullptr);
    std::rethrow_exception(e);
  }
}

void HelperThread::loop() {
  for (;;) {
    std::function<void()> task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (queue_.empty() && !stop_) {
        // Spin a moment first: the next task of a take usually follows within microseconds.
        lock.unlock();
        const auto spin_until = std::chrono::steady_clock::now() + kSpin;
        while (std::chrono::steady_clock::now() < spin_until) {
          if (finished_.load(std::memory_order_relaxed) <
              submitted_.load(std::memory_order_acquire)) {
            break;
          }
        }
        lock.lock();
      }
      wake_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stop_, nothing left
      task = std::move(queue_.front());
      queue_.pop_front();
    }
    std::exception_ptr error;
    try {
      task();
    } catch (...) {
      error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const Ticket t = finished_.load(std::memory_order_relaxed) + 1;
      if (error != nullptr) {
        failure_ = error;
        failed_ticket_ = t;
      }
      finished_.store(t, std::memory_order_release);
    }
    done_.notify_all();
  }
}

Deferred::Deferred(HelperThread* helper, std::function<void()> task) : helper_(helper) {
  if (helper_ == nullptr) {
    task();
    waited_ = true;
  } else {
    ticket_ = helper_->submit(std::move(task));
  }
}

Deferred::~Deferred() {
  if (waited_) return;
  try {
    wait();
  } catch (...) {
    // A destructor must not throw; the task's failure was the caller's to see through wait().
  }
}

void Deferred::wait() {
  if (waited_) return;
  waited_ = true;
  helper_->wait(ticket_);
}

}  // namespace holostep::stance
