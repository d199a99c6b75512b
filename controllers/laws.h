// Control laws as plain functions of a measurement (Drake's habit: explicit
// inputs and outputs, no reach into the multibody system).
#pragma once

#include <limits>
#include <memory>
#include <string>

#include "actuators/damper_element.h"
#include "geometry/geometry.h"

namespace mrknee::controllers {

// What the controller knows at one sample.
struct Measurement {
  double t_s = 0, dt_s = 0;
  double thigh_rad = 0, thigh_d = 0, thigh_dd = 0;  // theta1 and derivatives (from the rig on the bench)
  double knee_rad = 0, knee_d = 0;                  // knee flexion from the potentiometer, filtered rate
  double shank_ref_rad = 0, shank_ref_d = 0, shank_ref_dd = 0;  // theta2d
  double shank_rad() const { return thigh_rad - knee_rad; }
  double shank_d() const { return thigh_d - knee_d; }
};

// The model a model-based controller believes in: separate from the plant so
// that mismatch can be studied (equal to the plant by default).
struct NominalModel {
  double thigh_length_m = 0.460;       // l1, seed Table 3
  double shank_mass_kg = 2.36;         // m2, seed Table 3
  double shank_com_m = 0.165;          // r2, seed Table 3
  double shank_inertia_kgm2 = 0.078;   // I2 about the COM, seed Table 3 (MODEL.md)
  double gravity_m_s2 = 9.81;
  geometry::LinkageParams linkage;
  actuators::DamperParams damper;
};

// MODEL.md's shank equation, M22 theta2'' + M21 theta1'' + C2 + G2 = Q2.
struct ShankDynamicsTerms {
  double m22, m21, c2, g2;
};
ShankDynamicsTerms shankTerms(const NominalModel& m, double theta1, double theta2, double theta1_d);

struct LawMemory {
  double sgn_integral_s = 0.0;  // SOSMC: integral of sgn(S) dt
};

struct ControlOutput {
  double current_cmd_a = 0.0;
  double desired_torque_nm = std::numeric_limits<double>::quiet_NaN();  // NaN: law wants no torque
  bool saturated = false;  // the wanted torque was out of the damper's reach
};

class ControlLaw {
 public:
  virtual ~ControlLaw() = default;
  virtual ControlOutput compute(const Measurement& m, LawMemory& mem) const = 0;
};

// A fixed current: passive runs and tests.
class ConstantCurrentLaw : public ControlLaw {
 public:
  explicit ConstantCurrentLaw(double current_a) : current_a_(current_a) {}
  ControlOutput compute(const Measurement&, LawMemory&) const override;

 private:
  double current_a_;
};

struct SosmcGains {
  double lambda_per_s, eps_rad_s2, mu1_nm_per_s, mu2_nm;
};

// The seed's second-order sliding mode controller, eq. 16 to 19, with the
// commanded torque turned into a current through the nominal damper's exact
// inverse and the passivity decision (MODEL.md).
class SosmcLaw : public ControlLaw {
 public:
  SosmcLaw(const SosmcGains& gains, const NominalModel& nominal) : gains_(gains), nominal_(nominal) {}
  ControlOutput compute(const Measurement& m, LawMemory& mem) const override;
  double torque(const Measurement& m, LawMemory& mem) const;  // eq. 16, and updates the integral

 private:
  SosmcGains gains_;
  NominalModel nominal_;
};

// Torque on the shank (positive = toward theta2 increasing, i.e. extending) to a
// current, through the nominal geometry and damper inverse.
ControlOutput torqueToCurrent(const NominalModel& nominal, double torque_nm, double knee_rad, double knee_d);

}  // namespace mrknee::controllers
