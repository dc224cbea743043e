#!/usr/bin/env python3
"""Runs catalogue kernels against an exact reference and plots their navigation errors over time.

    PYTHONPATH=build/release/python /usr/bin/python3 python/examples/kernel_vs_reference.py --out run/

writes run/kernel_vs_reference.png and prints each kernel's final errors.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import strapbench

A, E2 = 6378137.0, 6.69437999014e-3  # WGS84 semi-major axis [m], first eccentricity squared


def errors(nav, truth):
    """Position (north, east, down) [m], speed [m/s] and heading [deg] errors of nav against truth rows."""
    lat = np.radians(truth[:, 1])
    w = np.sqrt(1 - E2 * np.sin(lat) ** 2)
    r_m, r_n = A * (1 - E2) / w**3, A / w  # meridian and prime-vertical radii
    d_n = np.radians(nav[:, 1] - truth[:, 1]) * (r_m + truth[:, 3])
    d_e = np.radians(nav[:, 2] - truth[:, 2]) * (r_n + truth[:, 3]) * np.cos(lat)
    d_d = -(nav[:, 3] - truth[:, 3])
    d_v = np.linalg.norm(nav[:, 4:7] - truth[:, 4:7], axis=1)
    d_yaw = (nav[:, 9] - truth[:, 9] + 180.0) % 360.0 - 180.0
    return np.stack([d_n, d_e, d_d], axis=1), d_v, d_yaw


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--motion", default="flight", help="a reference motion (strapbench reference list)")
    p.add_argument("--rate", type=float, default=100.0, help="IMU rate [Hz]")
    p.add_argument("--duration", type=float, default=60.0, help="[s]")
    p.add_argument("--kernels", default="seed,quat2,seed-rotation-exact,taylor4")
    p.add_argument("--out", default=".", help="directory for kernel_vs_reference.png")
    a = p.parse_args()

    imu, truth = strapbench.reference(a.motion, rate=a.rate, duration=a.duration)
    samples = {k["name"]: k["samples"] for k in strapbench.kernels()}
    fig, (ax_p, ax_v) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    for kernel in a.kernels.split(","):
        nav = strapbench.mechanize(imu, truth, kernel)
        at = truth[:: samples[kernel]][: len(nav)]  # truth row j is the epoch after sample j
        assert np.array_equal(nav[:, 0], at[:, 0]), "epochs and truth rows out of step"
        pos, vel, yaw = errors(nav, at)
        horizontal = np.hypot(pos[:, 0], pos[:, 1])
        print(f"{kernel:22s} after {nav[-1, 0] - nav[0, 0]:.0f} s: horizontal {horizontal[-1]:.3e} m, "
              f"down {pos[-1, 2]:+.3e} m, speed {vel[-1]:.3e} m/s, heading {yaw[-1]:+.3e} deg")
        ax_p.semilogy(nav[1:, 0], np.linalg.norm(pos[1:], axis=1) + 1e-18, label=kernel)
        ax_v.semilogy(nav[1:, 0], vel[1:] + 1e-18, label=kernel)
    ax_p.set_ylabel("|position error| [m]")
    ax_v.set_ylabel("|velocity error| [m/s]")
    ax_v.set_xlabel("time [s]")
    ax_p.set_title(f"{a.motion} at {a.rate:g} Hz, ideal sensors: the kernels' own errors")
    ax_p.legend(fontsize=8)
    for ax in (ax_p, ax_v):
        ax.grid(True, which="both", alpha=0.3)
    os.makedirs(a.out, exist_ok=True)
    path = os.path.join(a.out, "kernel_vs_reference.png")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    print("wrote", path)


if __name__ == "__main__":
    main()
