// The library API's damper tests and identification (api/mrknee.h), over actuators/.
#include <fmt/format.h>

#include <cmath>

#include "api/mrknee.h"
#include "base/errors.h"
#include "controllers/sensor.h"

namespace mrknee::api {

actuators::DamperModel damperModelNamed(const std::string& name) { return actuators::damperModelNamed(name); }
std::string damperModelName(actuators::DamperModel m) { return actuators::damperModelName(m); }

DamperTest damperTest(const actuators::DamperParams& d, const DamperTestRequest& o) {
  DamperTest r;
  r.motion = actuators::sinusoidalTests(o.amplitude_mm, o.frequency_hz, o.currents, o.cycles, o.samples_per_cycle);
  // Every test starts its own segment, even when two currents are equal.
  for (size_t c = 0; c < o.currents.size(); ++c) r.starts.push_back(c * o.cycles * o.samples_per_cycle);
  if (o.table4) {
    for (size_t k = 0; k < r.motion.size(); ++k) {
      const actuators::Table4Row* row = nullptr;
      for (const auto& t : actuators::seedTable4())
        if (std::abs(t.current_a - r.motion.current_a[k]) < 1e-9) row = &t;
      if (!row)
        throw InputError(fmt::format("--table4: no Table 4 row at {} A (rows: 0, 0.4, ..., 2 A)", r.motion.current_a[k]));
      r.force_n.push_back(actuators::sigmoidForceRow(*row, r.motion.x_mm[k], r.motion.v_mm_s[k]));
    }
  } else {
    r.force_n = actuators::forcesAlong(d, r.motion, r.starts);
  }
  for (size_t k = 0; k < r.force_n.size(); ++k)
    if (o.noise_n > 0) r.force_n[k] += o.noise_n * controllers::gaussianNoise(o.seed, 7, k);  // stream 7: the damper test
  return r;
}

actuators::ForceExtremes damperTestExtremes(const actuators::DamperParams& d, double current_a, double amplitude_mm,
                                            double frequency_hz) {
  return actuators::sinusoidalTestExtremes(d, current_a, amplitude_mm, frequency_hz);
}

actuators::IdentifyResult identifyDamper(const actuators::DamperMotion& m, const std::vector<double>& force_n,
                                         const actuators::IdentifyOptions& o) {
  return actuators::identifyDamper(m, force_n, o);
}

}  // namespace mrknee::api
