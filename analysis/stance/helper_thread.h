// A second thread for one take's independent halves (the right foot's registration, both feet's
// contact smoothing) while the caller's thread does the rest: a single long take then uses two
// cores. Batches of takes already keep every core busy with one take each, so they pass no helper
// and every task runs inline; either way each task writes only its own outputs, so the results are
// the same bit for bit.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace holostep::stance {

class HelperThread {
 public:
  using Ticket = std::uint64_t;

  HelperThread();
  ~HelperThread();
  HelperThread(const HelperThread&) = delete;
  HelperThread& operator=(const HelperThread&) = delete;

  // Queues a task; tasks run one after another in submission order.
  Ticket submit(std::function<void()> task);
  // Returns once task `t` has run; rethrows what it threw.
  void wait(Ticket t);

 private:
  void loop();

  std::mutex mutex_;
  std::condition_variable wake_;  // helper: a task arrived, or stop
  std::condition_variable done_;  // caller: a task finished
  std::deque<std::function<void()>> queue_;
  std::atomic<Ticket> finished_{0};
  std::atomic<Ticket> submitted_{0};
  std::exception_ptr failure_;
  Ticket failed_ticket_ = 0;
  bool stop_ = false;
  std::thread thread_;
};

// A task that runs on `helper`, or right away when there is none. Waits for the task on
// destruction, so the locals a task refers to must be declared before it.
class Deferred {
 public:
  Deferred(HelperThread* helper, std::function<void()> task);
  ~Deferred();
  Deferred(const Deferred&) = delete;
  Deferred& operator=(const Deferred&) = delete;
  void wait();

 private:
  HelperThread* helper_;
  HelperThread::Ticket ticket_ = 0;
  bool waited_ = false;
};

}  // namespace holostep::stance
