#!/usr/bin/python3
"""Errors over time of `strapbench compare`, from its compare.json (this script only reads it).

usage: /usr/bin/python3 validate/plot_compare.py DIR/compare.json [--out FILE]

Writes FILE (default: plot_compare.png beside compare.json): position N/E/D [m], velocity N/E/D [m/s] and
roll/pitch/heading differences with the rotation angle [deg], estimate minus truth, against time.
Exit codes: 0 done, 2 bad input (message names it), 3 matplotlib missing (message says how to install it).
"""
import argparse
import json
import math
import os
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("json")
    ap.add_argument("--out")
    a = ap.parse_args()
    try:
        with open(a.json, encoding="utf-8") as f:
            d = json.load(f)
        s = d["series"]
        t = s["t"]
    except (OSError, ValueError, KeyError) as e:
        print(f"plot_compare.py: error: {a.json}: {e}", file=sys.stderr)
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_compare.py: matplotlib missing: apt-get install python3-matplotlib", file=sys.stderr)
        return 3
    out = a.out or os.path.join(os.path.dirname(os.path.abspath(a.json)), "plot_compare.png")
    fig, ax = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    for name, label in (("north_m", "north"), ("east_m", "east"), ("down_m", "down")):
        ax[0].plot(t, s[name], label=label)
    ax[0].set_ylabel("position error [m]")
    for name, label in (("vN_mps", "v_N"), ("vE_mps", "v_E"), ("vD_mps", "v_D")):
        ax[1].plot(t, s[name], label=label)
    ax[1].set_ylabel("velocity error [m/s]")
    for name, label in (("roll_deg", "roll"), ("pitch_deg", "pitch"), ("heading_deg", "heading")):
        ax[2].plot(t, s[name], label=label)
    ax[2].plot(t, [math.degrees(x) for x in s["att_rad"]], "k--", label="rotation angle")
    ax[2].set_ylabel("attitude error [deg]")
    ax[2].set_xlabel("time [s]")
    for x in ax:
        x.grid(True, alpha=0.3)
        x.legend(loc="best", fontsize=8)
    fig.suptitle(f"{os.path.basename(d.get('nav', '?'))} against {os.path.basename(d.get('truth', '?'))}")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"plot_compare.py: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
