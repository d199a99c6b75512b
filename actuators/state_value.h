// A discrete variable of a Simbody State holding a T. Simbody's
// allocateDiscreteVariable takes ownership of a heap AbstractValue; this makes
// it, so that no element of the model says new (as biomech/simbody_adopt.h does
// for the elements themselves; docs/ARCHITECTURE.md, "Style to follow"). Here in
// actuators/, the lowest folder whose elements keep State values (the damper's
// coil command), so that it and every folder above share the one helper.
#pragma once

#include <Simbody.h>

#include <memory>
#include <utility>

namespace mrknee::actuators {

// invalidates: the lowest stage a change of the variable makes stale.
template <class T>
SimTK::DiscreteVariableIndex allocateValue(const SimTK::Subsystem& subsystem, SimTK::State& s,
                                           SimTK::Stage invalidates, T initial = T()) {
  return subsystem.allocateDiscreteVariable(s, invalidates,
                                            std::make_unique<SimTK::Value<T>>(std::move(initial)).release());
}

}  // namespace mrknee::actuators
