// The state-driven person's parameters (walk.person: state; person.h). A plain
// struct, so that the scenario can hold it without Simbody's headers.
#pragma once

#include <cmath>
#include <string>

namespace mrknee::biomech {

// walk.state.sound_lift; its words (vertical, along-leg) are soundLiftWords() (scenario.h).
enum class SoundLift { Vertical, AlongLeg };

struct PersonParams {
  double sample_s = 1e-3;  // the person's event detection: 1 kHz, far finer than a reflex loop (~30 ms)
  // Entrainment of tau to the mechanical phase: tau' = 1 + gain * (phi_mech - phi(tau)),
  // clamped; gain 3 gives a phase time constant of T / 3 (0.37 s at 1.1 s strides).
  double entrainment_gain = 3.0, rate_min = 0.5, rate_max = 1.5;
  // Waits (GAIT_RIG.md's sketch): the release until the sound leg carries 0.6 W
  // and the prosthesis 0.25 W or less, or the prosthesis 0.1 W or less; the
  // catch until the knee is below 20 deg and not flexing. Each at most 0.15 T.
  // Where the clock waits, in its gait percent: the release at 52 % (the healthy
  // thigh turns forward at about 50 %; at 48 % the walk at 1.16 m/s was 0.89 m/s,
  // at 52 % 0.95), the catch at 90 %, where the reference knee is below 20 deg.
  // Uphill the pattern itself lands flexed (Embry 2018's model: 24 deg at +5 deg,
  // 44 at +10, at 1.1 m/s), and a fixed 20 deg bound timed out in every stride
  // (+5 deg: 3 trips and 12 bucklings a run, strides varying by 23 %): the bound is
  // the pattern's own landing knee plus catch_margin_rad, and at least
  // catch_knee_rad. 7.5 deg is the margin that 20 deg leaves over the level
  // pattern's 12.6 deg landing at 1.1 m/s.
  double release_wait_pct = 52, catch_wait_pct = 90;
  double wait_max_fraction = 0.15, wait_rate = 0.05;
  double catch_knee_rad = 20.0 * M_PI / 180, catch_margin_rad = 7.5 * M_PI / 180;
  // Events (GAIT_RIG.md's sketch): sound toe-off when F_p >= 0.5 W, at least
  // 50 ms after the prosthetic heel strike, faded out over 50 ms; sound heel
  // strike guarded by 0.3 T after the prosthetic heel strike.
  double sound_toe_off_bw = 0.5, sound_toe_off_delay_s = 0.05, fade_s = 0.05;
  double sound_strike_guard_fraction = 0.3;
  double prosthetic_strike_bw = 0.1;
  // Early-stance hip extension feed-forward for propulsion, N m/kg over the
  // first 20 % (Seroussi et al. 1996: amputees' increased early-stance hip
  // extensor work; GAIT_RIG.md: 0.3 to 0.5 N m/kg).
  double stance_extension_nm_per_kg = 0.4, stance_extension_end_pct = 20;
  // Speed from push-off, regulated stride to stride: a fore-aft push in the sound
  // leg's late stance (a half-sine over its second half, in body weights), set at
  // each sound heel strike by a PI law on the speed realised since the last one.
  // People regulate speed this way, stride by stride, from push-off and step
  // length (Dingwell et al. 2010, PLoS Comput Biol 6:e1000856). Gains measured
  // at 0.8, 1.2 and 1.8 m/s with the ideal knee (docs/GAIT_RIG.md): at 0.3 / 0.15
  // the speed was still 8 to 19 % short after 10 strides; at 1.0 / 0.5 strides
  // alternated long and short at 0.8 m/s.
  double push_kp_bw_per_mps = 0.6, push_ki_bw_per_mps = 0.4, push_max_bw = 0.6;
  // The hip drive's gain in stance, as a fraction of its swing gain (see thighTarget).
  // 1: the body fought the push; 0.1 to 0.3: the foot lost its clearance at 1.8 m/s
  // and bounced (10 trips); 0.5 and 0.7 walked 0.8 to 1.8 m/s without a trip.
  double stance_hip_gain = 0.5;
  // How the sound leg restores the hip's height (walk.state.sound_lift): a
  // spring along the leg whose rest length puts the hip at its height
  // (along-leg), or a vertical spring on the height error (vertical).
  // Uphill a lift along the leg from a foot ahead of and above the body also
  // brakes it, and the body stalled on its next prosthetic stance: the rig gate's
  // trips and falls at +7.5 and +10 deg, 62 clean runs of 99 against 79 lifted
  // vertically (docs/GAIT_RIG.md, "The sound leg lifts vertically"). But that
  // braking is also what makes the capture-point placement slow a fast body: lifted
  // vertically, a walk whose MR knee fails (fsm at 1.33 m/s) ran away to 2.1 m/s
  // on an 18 % stance instead of falling, in 9 of the 70 MR runs of
  // walking_speed.yaml and terrain_ramps.yaml. So along-leg stays the default.
  SoundLift sound_lift = SoundLift::AlongLeg;
};

}  // namespace mrknee::biomech
