"""Two Python threads simulating at once against one run after the other: the
wall times and their ratio (below 1 when simulate releases the GIL and a second
core is free; the tests check only that the results are equal, as tests do not
time things).

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python_threads.py [--cycles N] [--trials N]
"""
import argparse
import threading
import time

import mrknee


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cycles", type=int, default=12)
    ap.add_argument("--trials", type=int, default=3)
    args = ap.parse_args()
    sc = mrknee.Scenario()
    sc["sim.cycles"] = args.cycles
    mrknee.simulate(sc)  # warm-up (the BPNN cache, the page cache)
    for _ in range(args.trials):
        t0 = time.perf_counter()
        one = [mrknee.simulate(sc).metrics for _ in range(2)]
        sequential = time.perf_counter() - t0
        out = [None, None]

        def work(i):
            out[i] = mrknee.simulate(sc).metrics

        threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        concurrent = time.perf_counter() - t0
        print(f"one after the other {sequential:.3f} s, two threads {concurrent:.3f} s, "
              f"ratio {concurrent / sequential:.2f}, results equal: {out == one}")


if __name__ == "__main__":
    main()
