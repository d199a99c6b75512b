// A control law from outside the library (issue 26): a C plugin
// (controllers/plugin_law.h) or a Python function (python/module.cpp), called at
// every sample with the Measurement. Both go through this one adapter, so a
// wanted torque takes the built-in torque laws' inverse (torqueToCurrent) and a
// current the coil's clamp, and the sampled controller records either as any law's.
#pragma once

#include <limits>
#include <memory>
#include <stdexcept>

#include "controllers/laws.h"

namespace mrknee::controllers {

struct ExternalCommand {
  enum class Kind { Current, Torque };
  Kind kind = Kind::Current;
  double value = 0.0;  // A, or N m on the shank (+ extending), as the laws' torques
  double sliding_surface = std::numeric_limits<double>::quiet_NaN();  // recorded when the law has one
};

// What an outside controller implements. One instance serves one run at a time.
class ExternalController {
 public:
  virtual ~ExternalController() = default;
  // Before the first sample of each run (an instance may serve several runs in turn).
  virtual void reset() = 0;
  // Throws ExternalControllerError when the controller fails.
  virtual ExternalCommand step(const Measurement& m) = 0;
};

// The outside controller failed at a sample (it raised, returned an error status
// or a NaN): the run ends there with its partial result (biomech/run.cpp).
class ExternalControllerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ExternalLaw : public ControlLaw {
 public:
  // Resets the controller: each law is one run's.
  ExternalLaw(std::shared_ptr<ExternalController> controller, const NominalModel& nominal, const InverseModel& inverse);
  ControlOutput compute(const Measurement& m, LawMemory& mem) const override;

 private:
  std::shared_ptr<ExternalController> controller_;
  NominalModel nominal_;
  InverseModel inverse_;
};

}  // namespace mrknee::controllers
