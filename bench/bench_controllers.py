"""What a Python controller costs per sample (issue 26): the bench (3 cycles at
1 kHz) under the built-in pd and under pd written in Python (controller=), by
process CPU time (a run is one thread, so the load of other jobs stays out); the
difference over the samples is the cost of one call (the GIL, the Measurement's
copy, the call, the command's parsing). Also the built-in sosmc and the example
C plugin (examples/plugin/sosmc.c), when its path is given.

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_controllers.py [--plugin build/examples/plugin/libmrknee_sosmc_plugin.so] [--trials N]
"""
import argparse
import statistics
import time

import mrknee


def pd(m):
    """controllers/tracking_laws.cpp's PdLaw at the default gains (biomech/scenario.h)."""
    return {"torque_nm": 30.0 * (m.shank_ref_rad - m.shank_rad) + 1.0 * (m.shank_ref_d - m.shank_d)}


def cpu_per_run(sc, controller, trials):
    times = []
    for _ in range(trials):
        t0 = time.process_time()
        r = mrknee.simulate(sc, controller=controller)
        times.append(time.process_time() - t0)
    return statistics.median(times), r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--plugin", default="")
    ap.add_argument("--trials", type=int, default=30)
    args = ap.parse_args()
    runs = [("pd", mrknee.Scenario({"controller.type": "pd"}), None), ("python pd", mrknee.Scenario(), pd)]
    if args.plugin:
        runs += [("sosmc", mrknee.Scenario(), None),
                 ("plugin sosmc", mrknee.Scenario({"controller.type": "plugin", "controller.plugin.path": args.plugin}), None)]
    cpu = {}
    for name, sc, f in runs:
        cpu[name], r = cpu_per_run(sc, f, args.trials)
        print(f"{name:13s} {cpu[name] * 1e3:7.2f} ms CPU per run, real-time factor {r.run['simulated_s'] / cpu[name]:6.1f}")
    samples = len(r.timeseries["time_s"])
    print(f"python call: {(cpu['python pd'] - cpu['pd']) / samples * 1e6:.2f} us per sample "
          f"({cpu['pd'] / cpu['python pd']:.2f} of the built-in pd's real-time factor)")
    if args.plugin:
        print(f"plugin call: {(cpu['plugin sosmc'] - cpu['sosmc']) / samples * 1e6:.3f} us per sample "
              f"({cpu['sosmc'] / cpu['plugin sosmc']:.3f} of the built-in sosmc's real-time factor)")


if __name__ == "__main__":
    main()
