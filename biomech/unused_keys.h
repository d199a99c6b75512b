// Values a scenario sets that can never take effect (issue 25): refused rather
// than run, since the run would not be the one asked for. Values that are
// merely overridden by another key are warnings instead (resolveDefaults).
#pragma once

#include <string>

#include "biomech/scenario.h"

namespace mrknee::biomech {

// "" or "key K: ... has no effect ...; what to set instead". Only values that
// differ from the default count: a resolved scenario.yaml records every key.
std::string valueWithoutEffect(const Scenario& s);

}  // namespace mrknee::biomech
