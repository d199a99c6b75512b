"""Tune the seed's SOSMC gains (lambda, eps, mu1, mu2) with scipy.optimize to
minimise the swing RMS knee error of the bench scenario, then check the tuned
gains on a second gait speed.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/tune_sosmc.py [--evals N]
"""
import argparse

import numpy
import scipy.optimize

import mrknee

GAINS = ["controller.sosmc.lambda_per_s", "controller.sosmc.eps_rad_s2",
         "controller.sosmc.mu1_nm_per_s", "controller.sosmc.mu2_nm"]


def scenario(gait_speed=None):
    sc = mrknee.Scenario()
    sc["sim.cycles"] = 2      # one settling cycle, one evaluated
    sc["sim.eval_cycles"] = 1
    if gait_speed is not None:
        sc["gait.source"] = "library"
        sc["gait.speed_mps"] = gait_speed
    return sc


def swing_rms(log_gains, base):
    sc = base
    for key, g in zip(GAINS, numpy.exp(log_gains)):
        sc[key] = float(g)
    try:
        return mrknee.simulate(sc).metrics["swing_rms_error_deg"]
    except (mrknee.SimulationError, mrknee.InputError):
        return 1e3  # outside the keys' ranges or a failed run: a wall for the optimiser


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--evals", type=int, default=60, help="simulations the optimiser may spend")
    args = ap.parse_args()
    base = scenario()
    defaults = numpy.array([base[k] for k in GAINS], dtype=float)
    # Gains are positive and span decades: search their logarithms.
    x0 = numpy.log(defaults)
    before = swing_rms(x0, scenario())
    res = scipy.optimize.minimize(swing_rms, x0, args=(scenario(),), method="Nelder-Mead",
                                  options={"maxfev": args.evals, "xatol": 1e-3, "fatol": 1e-3})
    tuned = numpy.exp(res.x)
    print("gains        default      tuned")
    for k, d, t in zip(GAINS, defaults, tuned):
        print(f"{k:32s} {d:10.4g} {t:10.4g}")
    print(f"swing RMS at the bench gait: {before:.3f} -> {res.fun:.3f} deg ({res.nfev} simulations)")
    # A second speed (library gait at 1.4 m/s): do the gains carry over?
    other_default = swing_rms(x0, scenario(1.4))
    other_tuned = swing_rms(res.x, scenario(1.4))
    print(f"swing RMS at 1.4 m/s:        {other_default:.3f} -> {other_tuned:.3f} deg")
    return res.fun <= before


if __name__ == "__main__":
    raise SystemExit(0 if main() else 1)
