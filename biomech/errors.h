// Moved to base/errors.h (issue 24); this forward keeps code written against
// the old path (the walking rig's branch) building until it is merged.
#pragma once
#include "base/errors.h"
