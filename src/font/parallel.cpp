#include "glyphscan/font/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace glyphscan {

void parallel_for_workers(std::size_t count, int jobs, const std::function<std::function<void(std::size_t)>()>& make_worker,
                          const std::function<void(std::size_t, std::size_t)>& progress) {
  std::atomic<std::size_t> next{0}, done{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  std::mutex lock;
  std::condition_variable finished;
  int running = 0;  // workers not yet finished, under `lock`
  auto worker = [&] {
    try {
      const std::function<void(std::size_t)> work = make_worker();
      for (std::size_t i; !failed && (i = next.fetch_add(1)) < count; done.fetch_add(1)) work(i);
    } catch (...) {
      if (!failed.exchange(true)) failure = std::current_exception();
      done.store(count);
    }
    const std::lock_guard<std::mutex> hold(lock);
    if (--running == 0) finished.notify_all();
  };
  const int threads_wanted = static_cast<int>(std::min<std::size_t>(std::clamp(jobs, 1, kMaxJobs), std::max<std::size_t>(count, 1)));
  std::vector<std::thread> threads;
  if (threads_wanted > 1 || progress) {
    threads.reserve(static_cast<std::size_t>(threads_wanted));
    for (int j = 0; j < threads_wanted; ++j) {
      {
        const std::lock_guard<std::mutex> hold(lock);
        ++running;
      }
      try {
        threads.emplace_back(worker);
      } catch (const std::system_error&) {  // no thread to be had (a pids or address-space limit): fewer do the work
        const std::lock_guard<std::mutex> hold(lock);
        --running;
        break;
      }
    }
  }
  if (threads.empty()) {  // a small job (a PNG of one band), or not one thread could be started: this one works
    running = 1;
    worker();
  }
  // The progress is drawn every 100 ms while workers run, and the wait ends as soon as the last one is done.
  if (progress) {
    std::unique_lock<std::mutex> hold(lock);
    while (running > 0) {
      hold.unlock();
      progress(done.load(), count);
      hold.lock();
      finished.wait_for(hold, std::chrono::milliseconds(100), [&] { return running == 0; });
    }
  }
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  if (progress) progress(count, count);
}

void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& work,
                  const std::function<void(std::size_t, std::size_t)>& progress) {
  parallel_for_workers(count, jobs, [&] { return work; }, progress);
}

void parallel_for_glyphs(const Font& font, std::size_t count, int jobs, const std::function<void(Font&, std::size_t)>& work,
                         const std::function<void(std::size_t, std::size_t)>& progress) {
  parallel_for_workers(
      count, jobs,
      [&]() -> std::function<void(std::size_t)> {
        auto local = std::make_shared<Font>(font.clone());
        return [local, &work](std::size_t i) { work(*local, i); };
      },
      progress);
}

}  // namespace glyphscan
