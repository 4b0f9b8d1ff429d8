#include "glyphscan/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <thread>
#include <vector>

namespace glyphscan {

void parallel_for_glyphs(const Font& font, std::size_t count, int jobs, const std::function<void(Font&, std::size_t)>& work,
                         const std::function<void(std::size_t, std::size_t)>& progress) {
  std::atomic<std::size_t> next{0}, done{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  auto worker = [&] {
    try {
      Font local = font.clone();
      for (std::size_t i; !failed && (i = next.fetch_add(1)) < count; done.fetch_add(1)) work(local, i);
    } catch (...) {
      if (!failed.exchange(true)) failure = std::current_exception();
      done.store(count);
    }
  };
  constexpr int kMaxJobs = 256;
  std::vector<std::thread> threads;
  for (int j = 0; j < std::clamp(jobs, 1, kMaxJobs); ++j) threads.emplace_back(worker);
  while (done.load() < count) {
    if (progress) progress(done.load(), count);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  if (progress) progress(count, count);
}

}  // namespace glyphscan
