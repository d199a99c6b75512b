// The Simbody system of the seed's bench: a thigh on a pin hip whose angle is
// prescribed (Motion::Custom from the reference gait, exact derivatives), the
// shank (shell, pylon and foot lumped) on a free pin knee at C, gravity, the MR
// damper between stations B and D, and the sampled controller.
#pragma once

#include <Simbody.h>

#include <memory>

#include "actuators/bpnn.h"
#include "actuators/damper_element.h"
#include "biomech/hip_path.h"
#include "biomech/knee_torque.h"
#include "biomech/terrain.h"
#include "biomech/scenario.h"
#include "controllers/sampled_controller.h"
#include "gaits/gaits.h"

namespace mrknee::biomech {

class KneeModel {
 public:
  // observer (may be null) is told of every controller sample.
  explicit KneeModel(const Scenario& scenario, controllers::SampleObserver* observer = nullptr);
  KneeModel(const KneeModel&) = delete;
  KneeModel& operator=(const KneeModel&) = delete;

  const Scenario& scenario() const { return scenario_; }
  const gaits::GaitReference& reference() const { return *reference_; }
  SimTK::MultibodySystem& system() { return system_; }
  const SimTK::MultibodySystem& system() const { return system_; }
  const SimTK::MobilizedBody& thigh() const { return thigh_; }
  const SimTK::MobilizedBody::Pin& shank() const { return shank_; }
  // Walking only (null on the bench): the foot's contact and the terrain.
  const FootContactElement* foot() const { return foot_; }
  const TerrainProfile* terrain() const { return terrain_.get(); }
  PathPoint hipPath(double t) const;  // zero on the bench
  const actuators::MrDamperElement& damper() const { return *damper_; }
  const KneeTorqueElement& kneeTorque() const { return *knee_torque_; }
  const actuators::BpnnInverse* bpnn() const { return bpnn_.get(); }
  const controllers::SampledController& controller() const { return *controller_; }

  // t = 0, the shank on its reference angle and rate.
  SimTK::State initialState(double t0 = 0.0, const SimTK::State* carry = nullptr) const;

  // Angles of a state (rad): theta1, theta2 and the knee flexion theta1 - theta2.
  double thighAngle(const SimTK::State& s) const;
  double kneeFlexion(const SimTK::State& s) const;
  double kneeFlexionRate(const SimTK::State& s) const;
  // The hip-prescribed thigh angle and derivatives at time t.
  gaits::FourierSeries::Eval hipDriveThigh(double t) const;

 private:
  Scenario scenario_;
  std::unique_ptr<gaits::GaitReference> reference_;
  std::unique_ptr<actuators::BpnnInverse> bpnn_;  // when controller.inverse is bpnn
  std::unique_ptr<controllers::ControlLaw> law_;
  std::unique_ptr<controllers::ActuatorPort> port_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::Force::Gravity gravity_;
  void setUpWalking();
  SimTK::MobilizedBody thigh_;  // a pin on the bench, planar when walking
  SimTK::MobilizedBody::Pin shank_;
  std::unique_ptr<TerrainProfile> terrain_;
  std::unique_ptr<HipPath> path_;
  const FootContactElement* foot_ = nullptr;  // owned by forces_
  const actuators::MrDamperElement* damper_ = nullptr;       // owned by forces_
  const KneeTorqueElement* knee_torque_ = nullptr;           // owned by forces_
  const controllers::ControllerMemoryElement* memory_ = nullptr;  // owned by forces_
  const controllers::SampledController* controller_ = nullptr;    // owned by system_
};

std::unique_ptr<controllers::ControlLaw> makeControlLaw(const Scenario& s, const controllers::InverseModel& inverse);
// The seed's BP network for the scenario's nominal damper (trained, or loaded from the cache).
std::unique_ptr<actuators::BpnnInverse> makeBpnn(const Scenario& s);

}  // namespace mrknee::biomech
