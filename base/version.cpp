#include "base/version.h"

namespace mrknee {
const char* const kVersion = MRKNEE_VERSION;
}  // namespace mrknee
