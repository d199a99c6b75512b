#include "biomech/simbody_build.h"

namespace mrknee::biomech {

// This file is compiled with NDEBUG exactly when the library was built with it
// (mrknee_simbody, CMakeLists.txt), so the macro says which library it is;
// MRKNEE_SIMBODY_VERSION is the version CMake found (biomech/CMakeLists.txt).
const char* simbodyBuild() {
  return "Simbody " MRKNEE_SIMBODY_VERSION
#ifdef NDEBUG
         ", NDEBUG";
#else
         ", checked (without NDEBUG)";
#endif
}

}  // namespace mrknee::biomech
