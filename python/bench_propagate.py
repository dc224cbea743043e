#!/usr/bin/env python3
"""propagate of 10^4 vehicles from Python against the C++ engine on the same work, in the same run.

    PYTHONPATH=build/release/python /usr/bin/python3 python/bench_propagate.py --exe build/release/cli/strapbench

One IMU stream (a `flight` reference) shared by every vehicle. Interleaved rounds, each timing
  python   strapbench.propagate(...) around the call: argument checks, the transpose into the engine's
           blocks, the engine, the final states into a numpy array (wall time, perf_counter), with the
           module's default block (about 4 MiB of increments);
  cli      `strapbench propagate --timing` on the same IMU (written as its file) and initial state, once
           with its default --block 256 and once with the module's block: its time in the engine alone and
           with filling the blocks (it reports both; reading the file excluded);
and prints the medians and the ratios python / cli, taken within each round.
"""
import argparse
import os
import re
import statistics
import subprocess
import tempfile
import time

import numpy as np

import strapbench


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--exe", required=True, help="the strapbench CLI of the same build")
    p.add_argument("--n", type=int, default=10000, help="vehicles")
    p.add_argument("--rate", type=float, default=100.0)
    p.add_argument("--duration", type=float, default=30.0, help="[s]: epochs = rate x duration / N")
    p.add_argument("--kernel", default="seed")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--block", type=int, default=None, help="the module's block (default: its own)")
    p.add_argument("--rounds", type=int, default=7)
    a = p.parse_args()

    imu, truth = strapbench.reference("flight", rate=a.rate, duration=a.duration)
    init = truth[0]
    tmp = tempfile.mkdtemp(prefix="bench_propagate_")
    imu_path = os.path.join(tmp, "imu.txt")
    np.savetxt(imu_path, imu, fmt="%.17g")
    def cli(block):
        cmd = [a.exe, "propagate", "--init", ",".join(repr(float(x)) for x in init), "--n", str(a.n), "--imu",
               imu_path, "--kernel", a.kernel, "--threads", str(a.threads), "--block", str(block), "--timing"]
        out = subprocess.run(cmd, capture_output=True, text=True, check=True)
        m = re.search(r"in the engine \(([0-9.e+-]+) s\), ([0-9.e+-]+) s with filling", out.stderr)
        return float(m.group(1)), float(m.group(2)), np.loadtxt(out.stdout.splitlines(), ndmin=2)

    rows = []
    for r in range(a.rounds):
        t = time.perf_counter()
        finals, inner = strapbench.propagate(imu, init, a.kernel, n=a.n, threads=a.threads, block=a.block,
                                             timing=True)
        py = time.perf_counter() - t
        engine256, filled256, cli_finals = cli(256)
        engine_b, filled_b, _ = cli(inner["block"])
        rows.append((py, inner["engine_s"], engine256, filled256, engine_b, filled_b))
        if r == 0:
            assert cli_finals.tobytes() == finals.tobytes(), "python and CLI final states differ"
    med = [statistics.median(c) for c in zip(*rows)]
    steps = a.n * inner["epochs"]

    def line(what, s):
        print(f"  {what:44s} {s:.4f} s  {steps / s / 1e6:6.1f} M vehicle-steps/s")

    print(f"{a.kernel}, {a.n} vehicles x {inner['epochs']} epochs, {a.threads} thread(s), module block "
          f"{inner['block']}, {a.rounds} interleaved rounds (medians):")
    line("python strapbench.propagate (wall)", med[0])
    line("  its engine alone", med[1])
    line("cli engine alone, --block 256 (the default)", med[2])
    line("cli with filling the blocks, --block 256", med[3])
    line(f"cli engine alone, --block {inner['block']}", med[4])
    line(f"cli with filling the blocks, --block {inner['block']}", med[5])
    for what, j in (("cli engine alone, --block 256", 2), (f"cli with filling, --block {inner['block']}", 5)):
        ratio = [r[0] / r[j] for r in rows]
        print(f"  python / {what:36s} median {statistics.median(ratio):.3f} "
              f"(range {min(ratio):.3f}-{max(ratio):.3f}; target <= 1.10)")


if __name__ == "__main__":
    main()
