// Whole-cycle walking, inside biomech: the prosthetic foot's contacts found in
// the recorded rows, and which of them is a stride's stance. Shared by the
// stride metrics (walk_metrics.cpp) and the failures (walk_failures.cpp), so
// that the two count the same trips and buckling.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "base/units.h"
#include "biomech/run.h"

namespace mrknee::biomech::contacts {

constexpr double kMergeGapS = 0.010;  // contacts closer than this are one (a bounce of the heel)

struct Interval {
  size_t begin, end;  // rows [begin, end)
};

// Contact intervals over the whole run: vertical reaction above the threshold.
std::vector<Interval> contactIntervals(const std::vector<SampleRow>& rows, const std::vector<WalkRow>& w, double thr);

size_t firstRowAtOrAfter(const std::vector<SampleRow>& rows, double t);
// Where stride k starts (s): k T with the clock's person; with a person of its
// own clock (WalkRow::tau_s), the first sample at which that clock reached k T.
double strideStart(const std::vector<SampleRow>& rows, const std::vector<WalkRow>& w, int k, double T);

// Stride k's stance (the long contact that starts near its heel strike, k T)
// and the next stride's (near (k + 1) T); null when there is none. A short
// contact (under a tenth of the stride) is a trip, unless the run's end cut it short.
// start_in_stance: the stride the run starts in, loaded (walk.start_pct), whose
// stance is the contact at the first row (the stride metrics leave it out).
struct StrideContacts {
  const Interval* stance = nullptr;
  const Interval* next = nullptr;
};
StrideContacts strideContacts(const std::vector<Interval>& contacts, const std::vector<SampleRow>& rows,
                              const std::vector<WalkRow>& w, int k, double T, bool start_in_stance = false);

// The contacts that are trips of stride k: after its stance (from row
// swing_begin) and before the next stance's onset t_next, other than that stance.
template <class F>
void forEachTrip(const std::vector<Interval>& contacts, const std::vector<SampleRow>& rows, size_t swing_begin,
                 double t_next, const Interval* next, F&& f) {
  for (const Interval& c : contacts) {
    const double on = rows[c.begin].time_s;
    if (c.begin > swing_begin && on < t_next - 1e-9 && &c != next) f(c);
  }
}

// How far past the walking pattern's own knee a loaded knee must flex, besides
// walk.buckling_flexion_deg, to count as buckling. Uphill the healthy stance is
// flexed: Embry et al. 2018's model lands at 24 deg at +5 deg and 44 deg at
// +10 deg and extends from there (docs/GAIT_RIG.md), so a knee that carries the
// body along that pattern is not collapsing. On level ground the library's
// stance peaks at 21.9 deg (1.1 m/s), so the 25 deg threshold rules there.
constexpr double kBucklingPastPatternDeg = 5.0;

// Buckling onsets of rows [i0, i1): the loaded knee flexing past the threshold
// and past its pattern's knee by kBucklingPastPatternDeg.
template <class F>
void forEachBuckling(const Scenario& sc, const std::vector<SampleRow>& rows, const std::vector<WalkRow>& w, size_t i0,
                     size_t i1, double body_weight_n, F&& f) {
  bool buckled = false;
  for (size_t i = i0; i < i1; ++i) {
    const bool b = w[i].pylon_load_n > sc.walk.buckling_load_bw * body_weight_n &&
                   rows[i].knee_deg > sc.walk.buckling_flexion_rad * kDegPerRad &&
                   rows[i].knee_deg > rows[i].knee_ref_deg + kBucklingPastPatternDeg;
    if (b && !buckled) f(i);
    buckled = b;
  }
}

}  // namespace mrknee::biomech::contacts
