"""The PD law written in Python and run in the sampled loop (issue 26): its
metrics against the built-in pd's (controllers/tracking_laws.cpp), and a
stateful controller, a PD whose derivative is its own backward difference of the
error, as an object with __call__ and reset(), also in a sweep over sample rates
where each condition runs its own copy.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/python_pd.py
"""
import tempfile

import mrknee

KP, KD = 30.0, 1.0  # the built-in pd's default gains (biomech/scenario.h)


def pd(m):
    """tau = kp e + kd e' on the shank angle, a wanted torque for the scenario's inverse."""
    return {"torque_nm": KP * (m.shank_ref_rad - m.shank_rad) + KD * (m.shank_ref_d - m.shank_d)}


class DifferencingPd:
    """PD with e' from the error's backward difference rather than the sensor's filtered rate."""

    def reset(self):
        self.last_error = None

    def __call__(self, m):
        e = m.shank_ref_rad - m.shank_rad
        e_d = 0.0 if self.last_error is None else (e - self.last_error) / m.dt_s
        self.last_error = e
        return {"torque_nm": KP * e + KD * e_d}


def main():
    builtin = mrknee.simulate(mrknee.Scenario({"controller.type": "pd"}))
    mine = mrknee.simulate(mrknee.Scenario(), controller=pd)
    worst = max(abs(mine.metrics[k] - v) for k, v in builtin.metrics.items() if isinstance(v, float))
    print(f"python pd: swing RMS {mine.metrics['swing_rms_error_deg']:.4f} deg, built-in "
          f"{builtin.metrics['swing_rms_error_deg']:.4f} deg; largest metric difference {worst:.3g}")
    diff = mrknee.simulate(mrknee.Scenario(), controller=DifferencingPd())
    print(f"differencing pd: swing RMS {diff.metrics['swing_rms_error_deg']:.4f} deg")
    # The same object in a sweep on two jobs: a copy per condition (sweep()'s
    # controller=), so its 1 kHz condition is the run above, to the bit.
    with tempfile.TemporaryDirectory() as tmp:
        t = mrknee.sweep({"grid": {"controller.rate_hz": [250, 500, 1000]}}, jobs=2, out=tmp + "/rates", plots=False,
                         table="numpy", controller=DifferencingPd())
    for rate, rms in zip(t["controller.rate_hz"], t["swing_rms_error_deg"]):
        print(f"differencing pd at {rate:g} Hz: swing RMS {rms:.4f} deg")
    if t["swing_rms_error_deg"][2] != diff.metrics["swing_rms_error_deg"]:
        raise SystemExit("the sweep's 1 kHz condition differs from the same run alone")
    if worst > 1e-9:
        raise SystemExit("the Python pd differs from the built-in pd by more than 1e-9")


if __name__ == "__main__":
    main()
