// Every failure of a walk traced to its knee cause, from the recorded rows.
#include "biomech/walk_failures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "biomech/knee_model.h"
#include "biomech/run.h"
#include "biomech/walk_contacts.h"

namespace mrknee::biomech {

const char* kneeCauseName(KneeCause c) {
  switch (c) {
    case KneeCause::FlexedLanding: return "flexed-landing";
    case KneeCause::FlexionUnderLoad: return "flexion-under-load";
    case KneeCause::ExtensionTimeout: return "extension-timeout";
    case KneeCause::ToeCatch: return "toe-catch";
    case KneeCause::Unknown: break;
  }
  return "unknown";
}

const char* failureKindName(FailureKind k) {
  switch (k) {
    case FailureKind::Landing: return "landing";
    case FailureKind::Buckling: return "buckling";
    case FailureKind::Trip: return "trip";
    case FailureKind::Catch: return "catch";
    case FailureKind::Fall: break;
  }
  return "fall";
}

std::vector<FailureEvent> walkFailures(const Scenario& sc, const std::vector<SampleRow>& rows,
                                       const std::vector<WalkRow>& w, std::optional<double> fall_time_s) {
  std::vector<FailureEvent> out;
  if (rows.empty() || w.size() < rows.size()) return out;
  const double T = sc.gait.cycle_s, bw = bodyWeight(sc);
  auto event = [&](FailureKind kind, KneeCause cause, size_t i, int k) {
    FailureEvent e;
    e.kind = kind, e.cause = cause, e.time_s = rows[i].time_s, e.stride = k;
    e.gait_percent = (rows[i].time_s - contacts::strideStart(rows, w, k, T)) / T * 100.0;
    e.knee_deg = rows[i].knee_deg;
    return e;
  };
  using namespace contacts;
  const std::vector<Interval> all = contactIntervals(rows, w, sc.walk.contact_threshold_n);
  // Every stride the run reached, the last one cut short included.
  const int last = static_cast<int>(std::floor(rows.back().time_s / T));
  // Stance onsets and whether each landed flexed: the cause of a buckling in that stance.
  struct Landing {
    double on_s, off_s;
    bool flexed;
  };
  std::vector<Landing> landings;
  std::vector<StrideContacts> strides;
  const int first = 0;  // a walk starts inside stride 0 (walk.start_pct, 15 to 45 %)
  for (int k = 0; k <= last; ++k) {
    const StrideContacts sk = strideContacts(all, rows, w, k, T, k == first);
    strides.push_back(sk);
    // The run's first contact is the loaded start (walk.start_pct), not a landing.
    if (sk.stance && sk.stance->begin > 0) {
      const size_t on = sk.stance->begin;
      const bool flexed = rows[on].knee_deg > kFlexedLandingDeg;
      landings.push_back({rows[on].time_s, rows[sk.stance->end - 1].time_s, flexed});
      if (flexed) out.push_back(event(FailureKind::Landing, KneeCause::FlexedLanding, on, k));
    }
  }
  for (int k = 0; k <= last; ++k) {
    // Trips and buckling by the stride metrics' own rules (walk_metrics.cpp).
    const StrideContacts& sk = strides[k];
    const double t0 = strideStart(rows, w, k, T), t1 = strideStart(rows, w, k + 1, T);
    const size_t i0 = firstRowAtOrAfter(rows, t0), i1 = std::min(rows.size() - 1, firstRowAtOrAfter(rows, t1));
    const size_t swing_begin = sk.stance ? sk.stance->end : i0;
    const double t_next = sk.next ? rows[sk.next->begin].time_s : t1;
    // A toe-catch is a contact of a foot that had left the ground (both spheres
    // clear) since its stance: a stance foot that never left it, flickering
    // around the contact threshold under a collapsing leg, did not catch its toe.
    forEachTrip(all, rows, swing_begin, t_next, sk.next, [&](const Interval& c) {
      size_t clear = swing_begin;
      while (clear < c.begin && !(w[clear].heel_gap_m > 0 && w[clear].toe_gap_m > 0)) ++clear;
      if (clear < c.begin) out.push_back(event(FailureKind::Trip, KneeCause::ToeCatch, c.begin, k));
    });
    forEachBuckling(sc, rows, w, i0, i1, bw, [&](size_t i) {
      // Caused by the landing of the stance it is in, when that landing was flexed.
      const double t = rows[i].time_s;
      bool flexed = false;
      for (const Landing& l : landings)
        if (l.on_s <= t && t <= l.off_s) flexed = l.flexed;
      out.push_back(event(FailureKind::Buckling, flexed ? KneeCause::FlexedLanding : KneeCause::FlexionUnderLoad, i, k));
    });
  }
  // The rig's terminal catch gave up (onsets of WalkRow::extension_timeout).
  for (size_t i = 0; i < rows.size(); ++i)
    if (w[i].extension_timeout && (i == 0 || !w[i - 1].extension_timeout))
      out.push_back(event(FailureKind::Catch, KneeCause::ExtensionTimeout, i, static_cast<int>(std::floor(rows[i].time_s / T))));
  std::stable_sort(out.begin(), out.end(), [](const FailureEvent& a, const FailureEvent& b) { return a.time_s < b.time_s; });
  if (fall_time_s) {
    // The fall's row: the sample at which the run stopped (the last at or before the time).
    size_t i = std::min(rows.size() - 1, firstRowAtOrAfter(rows, *fall_time_s));
    if (i > 0 && rows[i].time_s > *fall_time_s + 1e-9) --i;
    FailureEvent f = event(FailureKind::Fall, KneeCause::Unknown, i, static_cast<int>(std::floor(rows[i].time_s / T)));
    // Traced to the last knee event of the stride before it (one cycle back); a
    // buckling caused by a flexed landing, to that landing (the knee as it landed).
    for (auto e = out.rbegin(); e != out.rend(); ++e)
      if (e->time_s <= f.time_s && e->time_s >= f.time_s - T) {
        auto from = e;
        if (e->cause == KneeCause::FlexedLanding)
          while (from->kind != FailureKind::Landing && std::next(from) != out.rend()) ++from;
        if (from->kind != FailureKind::Landing) from = e;
        f.cause = e->cause, f.cause_time_s = from->time_s, f.cause_knee_deg = from->knee_deg;
        break;
      }
    out.push_back(f);
  }
  return out;
}

std::string describeFailure(const FailureEvent& e) {
  std::string s = fmt::format("{} at {:.2f} s (stride {}, {:.0f} %): {}", failureKindName(e.kind), e.time_s, e.stride,
                              e.gait_percent, kneeCauseName(e.cause));
  if (e.kind == FailureKind::Fall && std::isfinite(e.cause_time_s))
    return s + fmt::format(", knee {:.1f} deg at {:.2f} s", e.cause_knee_deg, e.cause_time_s);
  return s + fmt::format(", knee {:.1f} deg", e.knee_deg);
}

}  // namespace mrknee::biomech
