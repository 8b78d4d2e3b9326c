// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// A fixed pool of std::threads that runs one parallel loop at a time: run(n, fn) calls fn(i)
// for every i in [0, n), each index exactly once, on the pool's threads and the caller's, and
// returns when all are done. Indices are handed out one at a time (an atomic counter), so a
// slow item (a ball far up the table) does not hold up a whole fixed chunk.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace pinball::python {

// Neither copied nor moved (its workers hold `this`): its mutex makes it so, checked in
// thread_pool.cpp.
class ThreadPool {
 public:
  // `threads` in total, the caller's included: threads - 1 workers are started.
  explicit ThreadPool(int threads);
  ~ThreadPool();

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  // Runs fn(0) .. fn(n - 1) and waits for all of them; rethrows the first exception one threw.
  void run(int n, const std::function<void(int)>& fn);

 private:
  void worker_loop();
  void drain();  // takes indices until none is left

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, finished_;
  std::uint64_t generation_ = 0;  // bumped for every run()
  int busy_ = 0;                  // workers still inside the current run
  bool stop_ = false;
  const std::function<void(int)>* fn_ = nullptr;
  int n_ = 0;
  std::atomic<int> next_{0};
  std::exception_ptr error_;
};

}  // namespace pinball::python
