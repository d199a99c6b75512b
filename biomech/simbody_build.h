// Which Simbody the program was built against: the Release library that
// ./mrknee.sh builds from Debian's source (NDEBUG) or Debian's packaged one
// (without NDEBUG, its checked casts on). The two differ in speed, not in
// results (tests/test_simbody_libraries.cpp); run.json and --version say which.
#pragma once

namespace mrknee::biomech {
// For example "Simbody 3.7, NDEBUG".
const char* simbodyBuild();
}  // namespace mrknee::biomech
