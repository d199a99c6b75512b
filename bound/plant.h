// The bound's plant: the bench's shank as a discrete map from one controller
// sample to the next, x_{k+1} = F(x_k, c_k), written so that its exact Jacobian
// comes from automatic differentiation (Eigen's AutoDiffScalar) of the same code.
//
// The model is the Simbody bench's (biomech/knee_model.cpp), term by term:
// - the thigh prescribed (the gait reference, or locked), the hip fixed;
// - the shank on a pin at the knee, MODEL.md's equation
//     M22 th2'' + M21 th1'' + C2 + G2 = Q2,
//   M22 = I2 + m2 r2^2, M21 = m2 l1 r2 cos(th1 - th2), C2 = -m2 l1 r2 sin(th1 - th2) th1'^2,
//   G2 = m2 g r2 sin(th2), the control laws' own code (controllers/shank_dynamics.h);
// - Q2, the torques on the knee pin's q = th2 - th1 (= -flexion): the damper's
//   F dl/dphi (geometry::damperLengthAndArm, the damper law of
//   actuators/law_templates.h at x = l - l_ref, v = dl/dphi phi'), the knee stops
//   (Simbody's Force::MobilityLinearStop law), the scenario's disturbance, and
//   for controller.actuator ideal-torque the held torque itself;
// - the coil current in closed form over each hold, i(t) = c + (i_k - c) e^{-(t - t_k)/tau}
//   (the lag's exact solution, as actuators/damper_element.h's ClosedForm).
// The mechanical state is integrated by classical RK4 in `substeps` equal steps
// per sample. State x = (th2 rad, th2' rad/s, i A); the control c is the held
// command: a current in [0, Imax], or a torque (N m) for ideal-torque.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "biomech/scenario.h"
#include "gaits/gaits.h"

namespace mrknee::bound {

using State3 = Eigen::Vector3d;

class Plant {
 public:
  // `resolved`: a validated scenario with its defaults resolved (bench mode).
  Plant(const biomech::Scenario& resolved, int substeps);

  int samples() const { return n_; }           // N: samples over sim.cycles (t_k = k dt, k < N)
  double dt() const { return dt_; }
  bool idealTorque() const { return ideal_torque_; }
  State3 initialState() const { return x0_; }  // as KneeModel::initialState: the shank on its reference

  // One sample: the state at t_{k+1} from the state at t_k under command c.
  State3 step(const State3& x, double c, int k) const;
  // The same with its Jacobian: A = dF/dx (3x3), b = dF/dc.
  State3 step(const State3& x, double c, int k, Eigen::Matrix3d& A, Eigen::Vector3d& b) const;

  double kneeRad(const State3& x, int k) const { return thigh_[stage(k, 0)].value - x[0]; }
  double kneeRefRad(int k) const { return knee_ref_[k]; }
  double gaitPercent(int k) const { return gait_pct_[k]; }

 private:
  template <class T>
  void advance(T& th2, T& w2, T& i, const T& c, int k) const;
  template <class T>
  T accel(int stage_index, const T& th2, const T& w2, const T& current, const T& c) const;
  int stage(int k, int j) const { return k * (2 * m_) + j; }  // thigh and disturbance table: t_k + j h / 2

  biomech::Scenario s_;
  int m_, n_;
  double dt_, h_;
  bool ideal_torque_, damper_on_;
  struct Table {
    double value, d1, d2;
  };
  std::vector<Table> thigh_;       // at every RK4 stage time
  std::vector<double> disturb_;    // the disturbance torque there
  std::vector<double> knee_ref_, gait_pct_;  // at the samples
  State3 x0_;
  geometry::Stations stations_;
  actuators::DamperParams damper_;  // the plant's (damper.force_scale applied)
};

}  // namespace mrknee::bound
