// Progress of a sweep on stderr: a redrawn bar on a terminal, otherwise (a
// batch job's log) a plain line every ~10 % or 10 s, so logs stay short.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>

namespace mrknee::cli {

class SweepProgress {
 public:
  explicit SweepProgress(bool quiet);
  // One more condition done of `total` (sweeps::SweepRunOptions::progress); thread-safe.
  void conditionDone(size_t total, bool ok);
  void finish();

 private:
  void print();
  std::mutex mutex_;
  size_t total_ = 0, done_ = 0, failed_ = 0, next_pct_ = 10;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace mrknee::cli
