#include "controllers/external_law.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mrknee::controllers {

ExternalLaw::ExternalLaw(std::shared_ptr<ExternalController> controller, const NominalModel& nominal,
                         const InverseModel& inverse)
    : controller_(std::move(controller)), nominal_(nominal), inverse_(inverse) {
  controller_->reset();
}

ControlOutput ExternalLaw::compute(const Measurement& m, LawMemory&) const {
  // The controller's memory is its own (the plugin's handle, the Python object),
  // not the State's: a run never replays a sample, so it sees each one once.
  const ExternalCommand c = controller_->step(m);
  if (!std::isfinite(c.value)) {
    std::ostringstream o;
    o << "it returned " << c.value << (c.kind == ExternalCommand::Kind::Torque ? " N m" : " A") << " at the sample of t = "
      << m.t_s << " s";
    throw ExternalControllerError(o.str());
  }
  ControlOutput out;
  if (c.kind == ExternalCommand::Kind::Torque) {
    out = torqueToCurrent(nominal_, inverse_, c.value, m.knee_rad, m.knee_d, m.damper_state);
  } else {
    // The coil's range, as the damper element clamps it (actuators/damper_element.cpp),
    // here so that the recorded command is the one applied.
    out.current_cmd_a = std::clamp(c.value, 0.0, nominal_.damper.i_max_a);
    out.saturated = out.current_cmd_a != c.value;
  }
  out.sliding_surface = c.sliding_surface;
  return out;
}

}  // namespace mrknee::controllers
