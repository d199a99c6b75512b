// The whole-cycle walking rig's parameters (see gait_rig.h).
#pragma once

#include <string>

#include "biomech/person_params.h"

namespace mrknee::biomech {

// walk.regulator; its words (height, path) are regulatorWords() (scenario.h).
enum class HipRegulator { Height, Path };

struct RigParams {
  // Camargo 2021's subject: 761.5 N = 77.6 kg (shared/data/grf summary), less the
  // prosthetic leg of seed Table 3 (1.02 + 2.36 kg).
  double body_mass_kg = 74.2;
  // Residual limb in the socket: about BW / 1 cm (LegSim, Driessen et al. 2023,
  // Wearable Technologies, doi 10.1017/wtc.2023.6; GAIT_RIG.md): 76 kN/m, 2.4 kN s/m.
  double socket_stiffness_n_per_m = 76e3, socket_damping_ns_per_m = 2.4e3;
  // The sound leg's spring-damper along its centre of pressure to the hip, on top
  // of the measured reaction (GAIT_RIG.md's prototype: 20 kN/m, 1.7 kN s/m).
  double sound_leg_stiffness_n_per_m = 20e3, sound_leg_damping_ns_per_m = 1.7e3;
  double sound_leg_offset_pct = 50;  // the sound leg's heel strike, half a stride after the prosthesis's
  // A weak PD toward the nominal hip path, critically damped (GAIT_RIG.md: about 1 s).
  // "height" regulates the hip's height over the terrain under it alone: speed
  // then comes from foot placement and push-off (issue 21). "path" also pulls the
  // body toward the clock's x = v t (the rig before: 26 to 39 J per stride of
  // propulsion at speed, docs/GAIT_RIG.md). With the clock-driven thigh "path"
  // stays the default: "height" alone lets the body fall behind the clock at speed
  // (0.89 m/s realised of 1.8 with the rig's ideal knee), README "Walking".
  double regulator_time_s = 1.0;
  HipRegulator regulator = HipRegulator::Path;
  // Capture-point feedback of the sound foot's placement (Hof 2005, J Biomech
  // 38:1: the extrapolated centre of mass x + x'/w0, w0 = sqrt(g/l)): the foot
  // lands c (x' - v) further ahead of a body that is faster than the nominal
  // speed; sqrt(0.95 m / 9.81 m/s^2) = 0.31 s for a 0.95 m leg. Off (0) with the
  // clock-driven thigh: at 0.31 s the default walk's first peak rose 1.29 -> 1.46 BW.
  double sound_leg_capture_s = 0.0;
  // The state-driven person (walk.person: state; keys walk.state.*).
  PersonParams person;
};

}  // namespace mrknee::biomech
