"""Knee tracking error against walking speed, one line per controller: a sweep
of whole-cycle walking (mode walk) over the gait library's speeds, read into
pandas and plotted with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/walking_speed_sweep.py [--out DIR]

Short on purpose (3 speeds x 3 controllers, 2 strides each, the second
evaluated: a few seconds on 2 cores); examples/sweeps/walking_speed.yaml is the
full study (5 x 5 conditions, 12 strides).
"""
import argparse
import os
import tempfile

import matplotlib

matplotlib.use("Agg")  # no display: files only
import matplotlib.pyplot as plt  # noqa: E402

import mrknee  # noqa: E402

SWEEP = {
    "set": {"mode": "walk", "gait.source": "library", "sim.cycles": 2, "sim.eval_cycles": 1},
    "grid": {
        # Inside the library's data, Camargo et al. 2021: 0.86 to 1.79 m/s.
        "gait.speed_mps": [0.9, 1.3, 1.7],
        "controller.type": ["fsm", "sosmc", "pd-ct"],
    },
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", help="directory for the sweep and the figure (default: a new temporary one)")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    out = args.out or tempfile.mkdtemp(prefix="mrknee_walking_speed_")

    table = mrknee.sweep(SWEEP, jobs=args.jobs, out=os.path.join(out, "sweep"), plots=False, force=True,
                         progress=lambda done, total, ok: print(f"{done}/{total} conditions", flush=True),
                         table="pandas")
    # A fall (status "fell") keeps only the figures of the strides it completed and
    # its knee cause in "error"; a stride with a trip keeps its metrics, with status
    # "trips": drawn, and listed here.
    if (table["status"] != "ok").any():
        print(table.loc[table["status"] != "ok", ["gait.speed_mps", "controller.type", "status", "error"]]
              .to_string(index=False))
    ok = table[table["status"].isin(["ok", "trips", "stroke-limit"])]
    rms = ok.pivot(index="gait.speed_mps", columns="controller.type", values="rms_error_deg")
    swing = ok.pivot(index="gait.speed_mps", columns="controller.type", values="swing_rms_error_deg")
    print("RMS knee error over the evaluated stride (deg):")
    print(rms.round(2).to_string())

    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharex=True)
    for ax, values, title in ((axes[0], rms, "whole stride"), (axes[1], swing, "swing phase")):
        for controller in values.columns:
            ax.plot(values.index, values[controller], marker="o", label=controller)
        ax.set_title(f"RMS knee error, {title}")
        ax.set_xlabel("walking speed (m/s)")
        ax.set_ylabel("RMS error (deg)")
        ax.grid(True, alpha=0.3)
    axes[0].legend(title="controller")
    fig.tight_layout()
    figure = os.path.join(out, "knee_error_vs_speed.png")
    fig.savefig(figure, dpi=100)
    print("figure:", figure)


if __name__ == "__main__":
    main()
