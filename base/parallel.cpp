#include "base/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace mrknee {

void parallelFor(std::size_t n, int jobs, const std::function<void(std::size_t)>& body,
                 const std::function<void()>& first) {
  const int wanted = jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = std::min<int>(wanted, static_cast<int>(std::max<std::size_t>(n, 1)));
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto stop = [&] {
    std::lock_guard<std::mutex> lock(error_mutex);
    if (!error) error = std::current_exception();
    next = n;  // no further i is handed out
  };
  auto worker = [&] {
    try {
      for (std::size_t i; (i = next++) < n;) body(i);
    } catch (...) {
      stop();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  if (first) {
    try {
      first();
    } catch (...) {
      stop();
    }
  }
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace mrknee
