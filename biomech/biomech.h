// biomech/: assembling the Simbody system from a validated scenario, running
// it, recording it, and its metrics.
#pragma once

#include "base/errors.h"
#include "biomech/knee_model.h"
#include "biomech/run.h"
#include "biomech/scenario.h"
#include "biomech/scenario_keys.h"
