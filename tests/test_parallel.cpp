// The one parallel runner (base/parallel.h) that sweeps and compare use.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "base/parallel.h"

using mrknee::parallelFor;

TEST(ParallelFor, RunsEveryIndexOnceOnEveryThreadCount) {
  for (int jobs : {0, 1, 2, 3, 8}) {
    std::vector<std::atomic<int>> calls(257);
    parallelFor(calls.size(), jobs, [&](size_t i) { ++calls[i]; });
    for (size_t i = 0; i < calls.size(); ++i) ASSERT_EQ(calls[i].load(), 1) << "i " << i << ", jobs " << jobs;
  }
  parallelFor(0, 4, [](size_t) { FAIL() << "no index to run"; });
}

// compare's own pool caught nothing: an exception in a worker thread called
// std::terminate and killed the program. Here it comes back to the caller.
TEST(ParallelFor, AWorkersExceptionReachesTheCallerAndStopsTheRest) {
  std::atomic<int> calls{0};
  try {
    // Each call takes 0.2 ms, so that the other threads cannot race through
    // the rest while the exception is thrown.
    parallelFor(2000, 3, [&](size_t i) {
      ++calls;
      if (i == 5) throw std::runtime_error("condition 5 failed");
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "condition 5 failed");
  }
  // Indices are handed out in order and none after the failure: at most the
  // calls already running on the other threads finish (all 2000 without the
  // stop; the margin is for a loaded machine descheduling the throwing thread).
  EXPECT_LT(calls.load(), 2000);
}

TEST(ParallelFor, AFailingFirstTaskStopsTheWorkAndIsRethrown) {
  std::atomic<int> calls{0};
  // Each call takes a millisecond: all 1000 would take a second, a stop at once about none.
  EXPECT_THROW(parallelFor(
                   1000, 2,
                   [&](size_t) {
                     ++calls;
                     std::this_thread::sleep_for(std::chrono::milliseconds(1));
                   },
                   [] { throw std::logic_error("sweep.yaml not written"); }),
               std::logic_error);
  EXPECT_LT(calls.load(), 1000);
  // And a first task that succeeds runs before the calling thread's share.
  bool first_ran = false;
  parallelFor(
      4, 1, [&](size_t) { EXPECT_TRUE(first_ran); }, [&] { first_ran = true; });
}
