#pragma once
/// The one parallel-for of the project. Work items are independent and write only to their own slots,
/// so results never depend on the thread count; reductions are done by the caller in index order.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace pcsd {

/// All hardware threads (at least 1).
inline int default_thread_count() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

/// Calls body(i) for i in [0, n) on up to `threads` threads, handing out chunks of `grain` indices.
/// If bodies throw, no further chunk is started, and the exception of the lowest failing chunk is
/// rethrown after all threads stop, so the error reported is the same for every thread count: chunks are
/// handed out in order, so every chunk below a failing one has started and runs to its end.
template <class Body>
void parallel_for(std::size_t n, int threads, Body&& body, std::size_t grain = 1) {
  if (n == 0) return;
  grain = std::max<std::size_t>(grain, 1);
  const std::size_t chunks = (n + grain - 1) / grain;
  const std::size_t workers = std::min<std::size_t>(std::max(threads, 1), chunks);
  if (workers <= 1) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::size_t error_chunk = chunks;
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  auto work = [&] {
    for (std::size_t c; !failed.load(std::memory_order_relaxed) && (c = next.fetch_add(1, std::memory_order_relaxed)) < chunks;) {
      try {
        const std::size_t end = std::min(n, (c + 1) * grain);
        for (std::size_t i = c * grain; i < end; ++i) body(i);
      } catch (...) {
        failed.store(true, std::memory_order_relaxed);
        std::lock_guard<std::mutex> lock(error_mutex);
        if (c < error_chunk) {
          error_chunk = c;
          error = std::current_exception();
        }
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace pcsd
