// Trajectory-tracking laws of the field (seed Table 1): the seed's SOSMC, a
// first-order SMC, PD, and PD with computed torque. Each wants a shank torque.
#pragma once

#include "controllers/laws.h"

namespace mrknee::controllers {

// A torque law with its gains.
template <class Gains>
class GainedTorqueLaw : public TorqueLaw {
 public:
  GainedTorqueLaw(const Gains& g, const NominalModel& nominal, const InverseModel& inverse = {})
      : TorqueLaw(nominal, inverse), g_(g) {}
  using TorqueLaw::torque;

 protected:
  Gains g_;
};

// The seed's second-order sliding mode controller, eq. 16 to 19.
struct SosmcGains {
  double lambda_per_s, eps_rad_s2, mu1_nm_per_s, mu2_nm;
};
class SosmcLaw : public GainedTorqueLaw<SosmcGains> {
 public:
  using GainedTorqueLaw::GainedTorqueLaw;
  using TorqueLaw::torque;
  double torque(const Measurement& m, LawMemory& mem, ControlOutput& out) const override;
};

// First-order sliding mode with a boundary layer (Fu et al. 2017 style): the
// equivalent torque plus k sat(S / phi). The switching term is what chatters.
struct SmcGains {
  double lambda_per_s, k_nm, boundary_rad_s;
};
class SmcLaw : public GainedTorqueLaw<SmcGains> {
 public:
  using GainedTorqueLaw::GainedTorqueLaw;
  using TorqueLaw::torque;
  double torque(const Measurement& m, LawMemory& mem, ControlOutput& out) const override;
};

// PD on the shank angle error (Nandi; Park): tau = kp e + kd e'.
struct PdGains {
  double kp_nm_per_rad, kd_nms_per_rad;
};
class PdLaw : public GainedTorqueLaw<PdGains> {
 public:
  using GainedTorqueLaw::GainedTorqueLaw;
  using TorqueLaw::torque;
  double torque(const Measurement& m, LawMemory& mem, ControlOutput& out) const override;
};

// PD plus computed torque from the nominal model (Cong; Kim):
// tau = M22 (theta2d'' + kp e + kd e') + M21 theta1'' + C2 + G2.
struct PdCtGains {
  double kp_per_s2, kd_per_s;
};
class PdCtLaw : public GainedTorqueLaw<PdCtGains> {
 public:
  using GainedTorqueLaw::GainedTorqueLaw;
  using TorqueLaw::torque;
  double torque(const Measurement& m, LawMemory& mem, ControlOutput& out) const override;
};

// The rig's control knee (issue 21's rig gate, with controller.actuator
// ideal-torque): what a walking rig must carry if it is to be trusted. In stance
// (pylon load on) a stiff impedance holds the knee near full extension, as the
// rig's straight-leg thigh assumes (prosthetic_thigh.h); in swing it is the
// computed-torque PD above. Stance switches on at load_on_bw body weights of
// pylon load and off below load_off_bw: the load sensor's heel-strike and
// toe-off thresholds (load_sensor.h, LegSim's 0.05 BW switch). From the rig's
// thigh release on, the loaded knee tracks the reference's pre-swing flexion.
struct ImpedanceCtGains {
  double kp_per_s2, kd_per_s;                // swing, as PdCtGains
  double stance_stiffness_nm_per_rad, stance_damping_nms_per_rad;
  double load_on_bw, load_off_bw;
  // Gait percent (the clock's) from which a loaded knee is let flex for swing, as
  // the rig's thigh releases it (walk.thigh_release_start_pct); 100: never.
  double release_pct = 100;
  // How fast the stance spring's rest angle returns from the landing angle to full
  // extension (rad/s): 50 deg/s takes a knee landed at the catch's 20 deg bound
  // straight in 0.4 s, an 11 deg landing in 0.22 s (about the loading response of
  // a 1.1 s stride).
  double stance_relax_rad_s = 50.0 * M_PI / 180;
};
class ImpedanceCtLaw : public GainedTorqueLaw<ImpedanceCtGains> {
 public:
  using GainedTorqueLaw::GainedTorqueLaw;
  using TorqueLaw::torque;
  double torque(const Measurement& m, LawMemory& mem, ControlOutput& out) const override;
};

}  // namespace mrknee::controllers
