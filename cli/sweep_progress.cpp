#include "cli/sweep_progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace mrknee::cli {

SweepProgress::SweepProgress(bool quiet)
    : quiet_(quiet), tty_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void SweepProgress::conditionDone(size_t total, bool ok) {
  std::lock_guard<std::mutex> lock(mutex_);
  total_ = total;
  ++done_;
  if (!ok) ++failed_;
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    print();
  } else if (done_ * 100 >= next_pct_ * total_ || now - last_ >= std::chrono::seconds(10)) {
    while (next_pct_ * total_ <= done_ * 100) next_pct_ += 10;
    last_ = now;
    print();
  }
}

void SweepProgress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (quiet_ || done_ == 0) return;
  if (tty_) std::fputs("\n", stderr);
  else if (done_ < total_) print();  // an interrupted (limited) run: say where it stopped
}

void SweepProgress::print() {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = s > 0 ? done_ / s : 0;
  const double eta = rate > 0 ? (total_ - done_) / rate : 0;
  const std::string counts = fmt::format("{}/{} conditions, {} failed, {:.2f}/s, ETA {:.0f} s", done_, total_, failed_, rate, eta);
  if (tty_) {
    const int width = 30, filled = static_cast<int>(width * done_ / total_);
    fmt::print(stderr, "\r[{}{}] {}   ", std::string(filled, '#'), std::string(width - filled, '.'), counts);
  } else {
    fmt::print(stderr, "mrknee sweep: {}\n", counts);
  }
  std::fflush(stderr);
}

}  // namespace mrknee::cli
