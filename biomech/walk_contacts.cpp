#include "biomech/walk_contacts.h"

#include <algorithm>
#include <cmath>

namespace mrknee::biomech::contacts {

std::vector<Interval> contactIntervals(const std::vector<SampleRow>& rows, const std::vector<WalkRow>& w, double thr) {
  std::vector<Interval> out;
  for (size_t i = 0; i < w.size(); ++i) {
    if (w[i].grf_y_n <= thr) continue;
    if (!out.empty() && rows[i].time_s - rows[out.back().end - 1].time_s <= kMergeGapS)
      out.back().end = i + 1;
    else
      out.push_back({i, i + 1});
  }
  return out;
}

size_t firstRowAtOrAfter(const std::vector<SampleRow>& rows, double t) {
  return static_cast<size_t>(
      std::lower_bound(rows.begin(), rows.end(), t - 1e-9, [](const SampleRow& r, double v) { return r.time_s < v; }) -
      rows.begin());
}

double strideStart(const std::vector<SampleRow>& rows, const std::vector<WalkRow>& w, int k, double T) {
  if (w.empty() || std::isnan(w.front().tau_s)) return k * T;
  const double target = k * T;
  const auto it = std::lower_bound(w.begin(), w.end(), target, [](const WalkRow& r, double v) { return r.tau_s < v; });
  if (it == w.end()) return rows.back().time_s + (target - w.back().tau_s);  // past the run's end
  return rows[static_cast<size_t>(it - w.begin())].time_s;
}

StrideContacts strideContacts(const std::vector<Interval>& contacts, const std::vector<SampleRow>& rows,
                              const std::vector<WalkRow>& w, int k, double T, bool start_in_stance) {
  const double t0 = strideStart(rows, w, k, T), t1 = strideStart(rows, w, k + 1, T);
  StrideContacts out;
  if (start_in_stance && !contacts.empty() && contacts.front().begin == 0) out.stance = &contacts.front();
  for (const Interval& c : contacts) {
    const double on = rows[c.begin].time_s, dur = rows[c.end - 1].time_s - on;
    if (dur < 0.1 * T && c.end < rows.size()) continue;
    if (!out.stance && on >= t0 - 0.2 * T && on < t0 + 0.3 * T) out.stance = &c;
    else if (out.stance && on >= t1 - 0.2 * T && on < t1 + 0.3 * T) {
      out.next = &c;
      break;
    }
  }
  return out;
}

}  // namespace mrknee::biomech::contacts
