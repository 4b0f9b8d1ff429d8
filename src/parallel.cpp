#include "glyphscan/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <thread>
#include <vector>

namespace glyphscan {

void parallel_for_workers(std::size_t count, int jobs, const std::function<std::function<void(std::size_t)>()>& make_worker,
                          const std::function<void(std::size_t, std::size_t)>& progress) {
  std::atomic<std::size_t> next{0}, done{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  auto worker = [&] {
    try {
      const std::function<void(std::size_t)> work = make_worker();
      for (std::size_t i; !failed && (i = next.fetch_add(1)) < count; done.fetch_add(1)) work(i);
    } catch (...) {
      if (!failed.exchange(true)) failure = std::current_exception();
      done.store(count);
    }
  };
  const int threads_wanted = static_cast<int>(std::min<std::size_t>(std::clamp(jobs, 1, kMaxJobs), std::max<std::size_t>(count, 1)));
  std::vector<std::thread> threads;
  if (threads_wanted == 1 && !progress)
    worker();  // no thread to start for a small job (a PNG of one band)
  else
    for (int j = 0; j < threads_wanted; ++j) threads.emplace_back(worker);
  if (progress)
    while (done.load() < count) {
      progress(done.load(), count);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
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
