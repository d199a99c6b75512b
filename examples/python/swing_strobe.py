"""A strobe picture of the swing phase (toe-off to the end of the cycle), drawn
headless into a numpy array and saved as a PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/swing_strobe.py [--out FILE.png]
"""
import argparse
import os
import tempfile

import matplotlib.image

import mrknee


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", help="the PNG (default: swing_strobe.png in a new temporary directory)")
    ap.add_argument("--instants", type=int, default=8)
    args = ap.parse_args()

    sc = mrknee.Scenario()  # the seed's bench test
    sc["sim.cycles"] = 2
    sc["sim.eval_cycles"] = 1
    result = mrknee.simulate(sc)
    # The strobe starts at the gait's toe-off (gait.toe_off_pct) unless from_percent says otherwise.
    image = mrknee.render(result, strobe=args.instants, width=960, height=540)
    drawn = (image != 255).any(axis=2).mean()
    print(f"image {image.shape[1]} x {image.shape[0]}, {image.dtype}; {100 * drawn:.1f} % of the pixels drawn; "
          f"peak knee flexion {result.metrics['peak_knee_flexion_deg']:.1f} deg")
    out = args.out or os.path.join(tempfile.mkdtemp(prefix="mrknee_strobe_"), "swing_strobe.png")
    matplotlib.image.imsave(out, image)
    print("picture:", out)


if __name__ == "__main__":
    main()
