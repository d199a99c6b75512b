#include "actuators/bingham.h"

#include <cmath>

#include "actuators/inverse.h"
#include "actuators/law_templates.h"

namespace mrknee::actuators {

BinghamParams seedBinghamParams() {
  const SigmoidParams s = seedSigmoidParams();
  BinghamParams p;
  p.fc_a_n = s.c1_n;
  p.fc_b_n_per_a = s.b1_n_per_a;
  p.c0_a_ns_per_mm = s.c0_ns_per_mm;
  p.f0_n = s.c2_n;
  p.v_smooth_mm_s = 2.0 / s.a_s_per_mm;
  return p;
}

double binghamForce(const BinghamParams& p, double current_a, double v_mm_s) {
  return binghamForceT(p, current_a, v_mm_s);
}

InverseResult binghamInverse(const BinghamParams& p, double force_n, double v_mm_s, double i_max_a) {
  const double s = std::tanh(v_mm_s / p.v_smooth_mm_s);
  const double f_zero = p.fc_a_n * s + p.c0_a_ns_per_mm * v_mm_s + p.f0_n;
  const double gain = p.fc_b_n_per_a * s + p.c0_b_ns_per_mm_a * v_mm_s;
  return affineInverse(f_zero, gain, force_n, i_max_a);
}

}  // namespace mrknee::actuators
