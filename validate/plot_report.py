#!/usr/bin/python3
"""Plots of a strapbench report, from its results.json (strapbench report writes it; this script only reads).

usage: /usr/bin/python3 validate/plot_report.py DIR/results.json [--out DIR]

Writes, in DIR (default: beside results.json):
  plot_interval_attitude.png   largest attitude error vs sample interval, log-log, per motion case,
                               with the slopes h^2, h^4, h^6, h^8 drawn in
  plot_interval_velocity.png   the same for velocity
  plot_interval_algorithm.png  per-update algorithm drifts (coning on coning, dv on sculling, the whole body
                               update elsewhere) with each kernel's declared order as a dashed slope
  plot_cost.png                largest attitude error vs cost (flops per second of navigation), the Pareto
                               front drawn
  plot_time.png                attitude error vs time, the seed against the best kernel at the series rate
Exit codes: 0 done, 2 bad input (message names it), 3 matplotlib missing (message says how to install it).
"""
import argparse
import json
import math
import os
import sys

KEY_KERNELS = ["seed", "seed-coning-none", "seed-sculling-none", "seed-rotation-exact", "quat2", "quat3",
               "quat4", "quat5", "dcm4-exp1", "taylor4"]


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            d = json.load(f)
    except (OSError, ValueError) as e:
        print(f"plot_report.py: {path}: {e}", file=sys.stderr)
        sys.exit(2)
    for key in ("kernels", "cases", "runs", "pareto"):
        if key not in d:
            print(f"plot_report.py: {path}: no '{key}' (not a strapbench results.json)", file=sys.stderr)
            sys.exit(2)
    return d


def grid(plt, n, title):
    cols = min(4, n)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), squeeze=False)
    fig.suptitle(title)
    flat = [a for row in axes for a in row]
    for a in flat[n:]:
        a.set_visible(False)
    return fig, flat


def positive(xs, ys):
    pts = [(x, y) for x, y in zip(xs, ys) if y is not None and y > 0 and math.isfinite(y)]
    return [p[0] for p in pts], [p[1] for p in pts]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results")
    ap.add_argument("--out", default=None)
    args = ap.parse_args()
    d = load(args.results)
    out = args.out or os.path.dirname(os.path.abspath(args.results))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_report.py: matplotlib is not installed for this python "
              "(Debian: apt-get install python3-matplotlib; scripts/setup.sh does it)", file=sys.stderr)
        return 3

    names = {k["index"]: k["name"] for k in d["kernels"]}
    info = {k["index"]: k for k in d["kernels"]}
    cases = d["cases"]
    runs = d["runs"]
    shown = [i for i, n in names.items() if n in KEY_KERNELS]
    colors = {}
    cmap = plt.get_cmap("tab10")
    for j, i in enumerate(shown):
        colors[i] = cmap(j % 10)

    def series(case, kernel, value, view="imu_view"):
        rs = sorted((r for r in runs if r["case"] == case and r["kernel"] == kernel and r[view]),
                    key=lambda r: r["imu_rate"])
        return positive([1.0 / r["imu_rate"] for r in rs], [value(r) for r in rs])

    def slopes(ax, x0, y0, orders):
        for p in orders:
            xs = [x0, x0 / 16]
            ax.plot(xs, [y0, y0 * (xs[1] / x0) ** p], color="0.6", lw=0.8, ls=":")
            ax.annotate(f"h^{p}", (xs[1], y0 * (xs[1] / x0) ** p), fontsize=7, color="0.4")

    written = []

    def save(fig, name):
        fig.tight_layout()
        path = os.path.join(out, name)
        fig.savefig(path, dpi=90)
        plt.close(fig)
        written.append(path)

    for metric, label, fname in (("att_rad", "largest attitude error [rad]", "plot_interval_attitude.png"),
                                 ("vel_mps", "largest velocity error [m/s]", "plot_interval_velocity.png")):
        fig, axes = grid(plt, len(cases), f"{label} vs IMU sample interval (equal IMU rate)")
        for c, ax in enumerate(axes[:len(cases)]):
            anchor = None
            for k in shown:
                xs, ys = series(c, k, lambda r: r[metric]["max"])
                if xs:
                    ax.loglog(xs, ys, "o-", ms=3, lw=1, color=colors[k], label=names[k])
                    if names[k] == "seed":
                        anchor = (xs[0], ys[0])
            if anchor:
                slopes(ax, anchor[0], anchor[1], (2, 4))
            ax.set_title(cases[c]["id"], fontsize=9)
            ax.set_xlabel("h [s]", fontsize=8)
            ax.tick_params(labelsize=7)
        axes[0].legend(fontsize=6, loc="best")
        save(fig, fname)

    alg_cases = [c for c, mc in enumerate(cases) if mc["algorithm"]]
    if alg_cases:
        fig, axes = grid(plt, len(alg_cases), "per-update algorithm drift vs sample interval; dashed: declared order")
        for ax, c in zip(axes, alg_cases):
            mc = cases[c]
            for k in shown:
                if mc["coning"]:
                    key, order = ("coning_drift_radps", info[k]["coning_order"])
                    if not any(r["case"] == c and r["kernel"] == k and r.get("algorithm", {}).get("has_coning")
                               for r in runs):
                        key = "att_update_drift_radps"
                elif mc["sculling"]:
                    key, order = ("dv_drift_mps2", info[k]["sculling_order"])
                else:
                    key, order = ("att_update_drift_radps", None)
                xs, ys = series(c, k, lambda r: r.get("algorithm", {}).get(key))
                if not xs:
                    continue
                ax.loglog(xs, ys, "o-", ms=3, lw=1, color=colors[k], label=names[k])
                if order is not None:
                    ax.loglog([xs[0], xs[-1]], [ys[0], ys[0] * (xs[-1] / xs[0]) ** order], "--", lw=0.7,
                              color=colors[k])
            unit = "m/s^2" if mc["sculling"] else "rad/s"
            what = "coning" if mc["coning"] else "dv" if mc["sculling"] else "attitude update"
            ax.set_title(f"{mc['id']}: {what} drift [{unit}]", fontsize=9)
            ax.set_xlabel("h [s]", fontsize=8)
            ax.tick_params(labelsize=7)
        axes[0].legend(fontsize=6, loc="best")
        save(fig, "plot_interval_algorithm.png")

    fig, axes = grid(plt, len(cases), "largest attitude error vs cost (all runs); line: Pareto front")
    for c, ax in enumerate(axes[:len(cases)]):
        rs = [r for r in runs if r["case"] == c]
        xs, ys = positive([r["flops_per_second"] for r in rs], [r["att_rad"]["max"] for r in rs])
        ax.loglog(xs, ys, ".", ms=3, color="0.7")
        front = d["pareto"][c]["att"]
        fx, fy = positive([runs[i]["flops_per_second"] for i in front], [runs[i]["att_rad"]["max"] for i in front])
        ax.loglog(fx, fy, "o-", ms=3, lw=1, color="C3")
        for i in front[:6]:
            r = runs[i]
            if r["att_rad"]["max"] > 0:
                ax.annotate(f"{names[r['kernel']]}@{r['imu_rate']:g}", (r["flops_per_second"], r["att_rad"]["max"]),
                            fontsize=5)
        ax.set_title(cases[c]["id"], fontsize=9)
        ax.set_xlabel("flops per second of navigation", fontsize=8)
        ax.tick_params(labelsize=7)
    save(fig, "plot_cost.png")

    fig, axes = grid(plt, len(cases), "attitude error vs time: seed against the best kernel (series rate)")
    for c, ax in enumerate(axes[:len(cases)]):
        rs = [r for r in runs if r["case"] == c and r.get("series")]
        if not rs:
            ax.set_visible(False)
            continue
        seed = next((r for r in rs if names[r["kernel"]] == "seed"), None)
        best = min(rs, key=lambda r: r["att_rad"]["max"])
        for r, col in ((seed, "C0"), (best, "C3")):
            if r is None:
                continue
            t, e = positive([p[0] for p in r["series"]], [p[1] for p in r["series"]])
            if t:
                ax.semilogy(t, e, lw=1, color=col, label=f"{names[r['kernel']]} @ {r['imu_rate']:g} Hz")
        ax.set_title(cases[c]["id"], fontsize=9)
        ax.set_xlabel("t [s]", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.legend(fontsize=6)
    save(fig, "plot_time.png")

    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
