// controllers/: control laws of a measurement and the sampled-controller adapter.
#pragma once

#include "controllers/fsm_law.h"
#include "controllers/laws.h"
#include "controllers/load_sensor.h"
#include "controllers/sampled_controller.h"
#include "controllers/sensor.h"
#include "controllers/tracking_laws.h"
