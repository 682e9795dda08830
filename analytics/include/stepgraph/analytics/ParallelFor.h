#pragma once
// fn(0) ... fn(count - 1) on up to `threads` threads (0: one per hardware thread), each index
// exactly once, handed out one at a time (takes differ a lot in length, so static chunks
// would leave a thread idle). The calling thread works too. The first exception thrown by fn
// stops further indices from starting and is rethrown here once every thread has finished;
// callers that must not lose the other items (one bad file in a batch) catch inside fn.

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace stepgraph {

template <typename Fn>
void parallelFor(int count, int threads, Fn&& fn) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, std::max(count, 1));
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr firstError;
  std::mutex errorMutex;
  auto worker = [&] {
    for (int i = next++; i < count && !failed; i = next++) {
      try {
        fn(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(errorMutex);
        if (!firstError) firstError = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (firstError) std::rethrow_exception(firstError);
}

}  // namespace stepgraph
