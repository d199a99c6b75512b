// Whole-cycle walking: every fall, trip and buckling event traced to its knee
// cause (issue 21, item 4), as metrics.json's `failures`, the run's summary and a
// sweep's error column report them.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "biomech/scenario.h"

namespace mrknee::biomech {

struct SampleRow;
struct WalkRow;

// The knee's part in a failure. The names (kneeCauseName) are what metrics.json,
// results.csv's error column and the summary write.
enum class KneeCause {
  FlexedLanding,     // "flexed-landing": flexed past kFlexedLandingDeg at the contact onset of a stance
  FlexionUnderLoad,  // "flexion-under-load": past walk.buckling_flexion_deg under walk.buckling_load_bw
  ExtensionTimeout,  // "extension-timeout": the terminal catch waited for the knee to extend and gave up
                     // (reported by the rig through WalkRow::extension_timeout, run.h)
  ToeCatch,          // "toe-catch": a contact in swing (a trip)
  Unknown,           // "unknown": a fall with no knee cause in the stride before it
};
const char* kneeCauseName(KneeCause c);

// What happened: a stance that began flexed, a buckling, a trip, a terminal
// catch that gave up, a fall ("landing", "buckling", "trip", "catch", "fall").
enum class FailureKind { Landing, Buckling, Trip, Catch, Fall };
const char* failureKindName(FailureKind k);

// A knee flexed more than this at the prosthetic heel strike (contact onset) is
// a flexed landing: issue 21's threshold (item 4), below walk.buckling_flexion_deg's
// default 25 deg, so a landing that starts flexed is seen before it buckles. A
// named constant, not a scenario key, because a key means editing the scenario
// files (biomech/scenario*); walk.flexed_landing_deg would be its name.
constexpr double kFlexedLandingDeg = 20.0;

struct FailureEvent {
  FailureKind kind = FailureKind::Fall;
  KneeCause cause = KneeCause::Unknown;
  double time_s = 0;
  int stride = 0;            // the reference's stride (strides start at its heel strikes, k T)
  double gait_percent = 0;   // of that stride: (time - k T) / T (below 0 or above 100 for an early or late contact)
  double knee_deg = 0;       // knee flexion at the event
  // A fall only: the event it is traced to (NaN for an unknown cause).
  double cause_time_s = NAN, cause_knee_deg = NAN;
};

// Every landing that began flexed, buckling onset, trip and terminal-catch
// timeout of the run, warm-up strides included, in time order; then, when the
// run fell at fall_time_s, the fall, traced to the last knee event within one
// stride (gait.cycle_s) before it. The buckling and trip rules are those of the
// stride metrics (walk_metrics.cpp), so an evaluated stride's buckling_events and
// trips count its entries here. A buckling in a stance that began flexed is
// caused by the flexed landing; otherwise by flexion under load.
std::vector<FailureEvent> walkFailures(const Scenario& sc, const std::vector<SampleRow>& rows,
                                       const std::vector<WalkRow>& w, std::optional<double> fall_time_s);

// "fall at 4.83 s (stride 3, 52 %): flexed-landing, knee 34.2 deg at 4.12 s" (a
// fall), or "trip at ...: toe-catch, knee 41.0 deg" for the other kinds.
std::string describeFailure(const FailureEvent& e);

}  // namespace mrknee::biomech
