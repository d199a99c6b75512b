// Adding a custom element to a Simbody system. Simbody takes ownership of a heap
// implementation through the handle it is given (Force::Custom, Motion::Custom)
// or through System::addEventHandler (Simbody's handle/implementation pattern,
// docs/ARCHITECTURE.md, "Style to follow"). Each helper makes the implementation,
// hands it over and returns a reference to it, valid as long as the system: the
// model keeps that reference, and no other line of it allocates an element.
#pragma once

#include <Simbody.h>

#include <memory>
#include <utility>

namespace mrknee::biomech {

namespace detail {
template <class Impl, class HandOver, class... Args>
Impl& adopt(HandOver hand_over, Args&&... args) {
  auto impl = std::make_unique<Impl>(std::forward<Args>(args)...);
  Impl& kept = *impl;
  hand_over(impl.release());  // Simbody deletes it with the system
  return kept;
}
}  // namespace detail

// A Force::Custom::Implementation added to the forces; args are its constructor's
// (the subsystem among them when the element keeps state in it, as most do).
template <class Impl, class... Args>
Impl& addCustomForce(SimTK::GeneralForceSubsystem& forces, Args&&... args) {
  return detail::adopt<Impl>([&forces](Impl* p) { SimTK::Force::Custom(forces, p); }, std::forward<Args>(args)...);
}

// A Motion::Custom::Implementation that prescribes the body's mobilizer.
template <class Impl, class... Args>
Impl& addCustomMotion(SimTK::MobilizedBody& body, Args&&... args) {
  return detail::adopt<Impl>([&body](Impl* p) { SimTK::Motion::Custom(body, p); }, std::forward<Args>(args)...);
}

// A scheduled or triggered event handler (PeriodicEventHandler among them) of the system.
template <class Handler, class... Args>
Handler& addEventHandler(SimTK::System& system, Args&&... args) {
  return detail::adopt<Handler>([&system](Handler* p) { system.addEventHandler(p); }, std::forward<Args>(args)...);
}

}  // namespace mrknee::biomech
