#pragma once

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace emtrust::cli {

// Runs jobs 0..count-1 on up to `threads` threads of their own and hands each result to
// `consume` on the calling thread in the order of the jobs, each as soon as it and those before
// it are done, so that what is consumed is what a serial run consumes, in the same order. A job
// that throws keeps jobs after it from starting; its exception is rethrown on the calling thread
// when its turn comes, after the results before it were consumed.
template <class Result>
void RunInOrder(std::size_t count, std::size_t threads,
                const std::function<Result(std::size_t)>& job,
                const std::function<void(std::size_t, Result&&)>& consume) {
  struct Slot {
    std::optional<Result> result;
    std::exception_ptr error;
    bool done = false;
  };
  std::vector<Slot> slots(count);
  std::mutex mutex;
  std::condition_variable finished;
  std::size_t next = 0;
  bool failed = false;
  auto work = [&] {
    while (true) {
      std::size_t index = 0;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (failed || next == count) return;
        index = next++;
      }
      std::optional<Result> result;
      std::exception_ptr error;
      try {
        result.emplace(job(index));
      } catch (...) {
        error = std::current_exception();
      }
      {
        std::lock_guard<std::mutex> lock(mutex);
        slots[index].result = std::move(result);
        slots[index].error = error;
        slots[index].done = true;
        failed = failed || error != nullptr;
      }
      finished.notify_all();
    }
  };
  std::vector<std::thread> pool;
  const std::size_t started = std::max<std::size_t>(1, std::min(threads, count));
  for (std::size_t t = 0; t < started; ++t) pool.emplace_back(work);
  std::exception_ptr error;
  for (std::size_t index = 0; index < count && !error; ++index) {
    std::unique_lock<std::mutex> lock(mutex);
    finished.wait(lock, [&] { return slots[index].done; });
    if (slots[index].error) {
      error = slots[index].error;
      break;
    }
    Result result = std::move(*slots[index].result);
    slots[index].result.reset();
    lock.unlock();
    try {
      consume(index, std::move(result));
    } catch (...) {
      error = std::current_exception();
      std::lock_guard<std::mutex> stop(mutex);
      failed = true;
    }
  }
  for (std::thread& thread : pool) thread.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace emtrust::cli
