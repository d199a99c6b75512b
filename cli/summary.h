#pragma once

#include <string>

#include "api/mrknee.h"

namespace mrknee::cli {
// The metrics beside the seed's figures (Zuo et al. 2021), as a printed table.
std::string summaryTable(const biomech::Scenario& s, const biomech::RunResult& r);
// A walk that did not finish: how far it got, the fall and its knee cause, and
// every knee event ("" when the run is not a walk).
std::string walkFailureSummary(const biomech::Scenario& s, const biomech::RunResult& r);
}  // namespace mrknee::cli
