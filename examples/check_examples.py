#!/usr/bin/python3
"""Runs the installed strapbench on the example plugins (examples/README.md) and checks what a user is told:
  - eigen-seed (scalar-only, plain Eigen, its own state) scores within 1e-12 relative of the built-in seed
    on every run of the report, or within the accuracy gate's rounding floor of that number (4 ulp per
    update of the metric's scale, ci/README.md): the two codes round differently (Eigen's AngleAxis against
    the kernel's series), and an error of 1e-7 rad is a difference of quaternions that round at 1e-16;
  - lane-seed (the seed as a lane-generic plugin) scores the seed's numbers bit for bit, with its census;
  - the accuracy gate passes eigen-seed against a baseline of its own and fails the build without its
    coning term (exit 1), naming the rows;
  - eigen-program (the same step as a standalone program on strapbench's text files, `--program`) scores as
    eigen-seed does, and the accuracy gate passes it against a baseline of its own;
  - bad plugins, programs and options exit 2 with a one-line error that names them, and write nothing.
Exit 0 when all hold; the first failure's message otherwise."""
import argparse
import json
import math
import os
import subprocess
import sys

RELATIVE = 1e-12
METRICS = ("att_rad", "heading_rad", "vel_mps", "horiz_m", "vert_m")
# The accuracy gate's rounding floor (ci/gates/include/strapbench/gates/accuracy.hpp): kFloorUlps = 4 ulp per
# update times the metric's scale: 1 rad; the motions' largest speed (300 m/s, high-dynamics) and height
# (10 km, cruise) rounded up; the WGS84 semi-major axis for horizontal position.
FLOOR_ULPS, EPS = 4, 2.0**-52
SCALE = {"att_rad": 1.0, "heading_rad": 1.0, "vel_mps": 1e3, "horiz_m": 6378137.0, "vert_m": 1e4}


def run(cmd, expect, what):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != expect:
        sys.exit(f"{what}: exit {p.returncode}, expected {expect}\n$ {' '.join(cmd)}\n{p.stdout}{p.stderr}")
    return p


def runs_of(results, name):
    index = [k["index"] for k in results["kernels"] if k["name"] == name]
    if not index:
        sys.exit(f"results.json: no kernel {name}")
    return {(r["case"], r["imu_rate"]): r for r in results["runs"] if r["kernel"] == index[0]}


def numbers(run_row):
    """name -> (value, rounding floor): the error statistics (the drifts are their finals over the run
    time, the series their samples, so these stand for both)."""
    floor = FLOOR_ULPS * EPS * max(1, run_row["updates"])
    out = {}
    for m in METRICS:
        for s in ("max", "rms", "final"):
            out[f"{m}.{s}"] = (run_row[m][s], floor * SCALE[m])
    return out


def compare(results, name, relative):
    """Every number of every run of `name` against the seed's; returns (runs, the largest relative gap)."""
    seed, mine = runs_of(results, "seed"), runs_of(results, name)
    if set(seed) != set(mine):
        sys.exit(f"{name}: runs {sorted(set(seed) ^ set(mine))} are not in both")
    worst = worst_floor = 0.0
    for key, s in seed.items():
        m = mine[key]
        if (s["updates"], s["finite"]) != (m["updates"], m["finite"]):
            sys.exit(f"{name} {key}: updates/finite {m['updates']}/{m['finite']}, seed {s['updates']}/{s['finite']}")
        a, b = numbers(s), numbers(m)
        for f, (x, floor) in a.items():
            y = b[f][0]
            gap = abs(x - y)
            if gap == 0:
                continue
            worst = max(worst, gap / max(abs(x), abs(y)))
            worst_floor = max(worst_floor, gap / floor) if floor > 0 else math.inf
            if gap > relative * max(abs(x), abs(y)) and (relative == 0 or gap > floor):
                sys.exit(f"{name} case {key[0]} at {key[1]} Hz, {f}: {y!r}, seed {x!r} "
                         f"({gap / max(abs(x), abs(y)):.3g} relative, {gap / floor:.3g} of the rounding floor)")
    return len(seed), worst, worst_floor


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--plugins", required=True, help="the examples' build directory")
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    cli, w = a.cli, a.work
    # A program's failed runs keep their files in $TMPDIR (its polar runs fail: the navigation file holds no
    # latitude past 90 deg): here, in the work directory, not in /tmp.
    os.environ["TMPDIR"] = os.path.join(w, "tmp")
    os.makedirs(os.environ["TMPDIR"], exist_ok=True)
    eigen, no_coning, lane = (os.path.join(a.plugins, f + ".so") for f in ("eigen_seed", "eigen_seed_no_coning", "lane_seed"))
    program = "eigen-program=" + os.path.join(a.plugins, "eigen_program") + " {imu} {init} {out}"

    listing = run([cli, "kernels", "--plugin", eigen, "--plugin", lane], 0, "kernels").stdout
    for want in ("eigen-seed", "plugin-scalar " + eigen, "lane-seed", "plugin " + lane):
        if want not in listing:
            sys.exit(f"strapbench kernels --plugin: no '{want}' in\n{listing}")

    out = os.path.join(w, "report")
    run([cli, "report", "--quick", "--no-plots", "--kernels", "eigen-seed,lane-seed,eigen-program", "--plugin",
         eigen, "--plugin", lane, "--program", program, "--out", out], 0, "report")
    with open(os.path.join(out, "results.json")) as f:
        results = json.load(f)
    n, worst, floor = compare(results, "eigen-seed", RELATIVE)
    print(f"eigen-seed: {n} runs, every error statistic within {RELATIVE:g} relative of the seed's or its "
          f"rounding floor (largest gap {worst:.3g} relative, {floor:.3g} of the floor)")
    n, worst, floor = compare(results, "eigen-program", RELATIVE)
    print(f"eigen-program: {n} runs through its files, every error statistic within {RELATIVE:g} relative of "
          f"the seed's or its rounding floor (largest gap {worst:.3g} relative, {floor:.3g} of the floor)")
    n, _, _ = compare(results, "lane-seed", 0.0)
    print(f"lane-seed: {n} runs, every number the seed's bit for bit")
    kinds = {k["name"]: k for k in results["kernels"]}
    if kinds["lane-seed"]["flops_per_update"] != kinds["seed"]["flops_per_update"]:
        sys.exit(f"lane-seed census {kinds['lane-seed']['flops_per_update']}, seed {kinds['seed']['flops_per_update']}")
    if kinds["eigen-seed"]["flops_per_update"] is not None or kinds["eigen-seed"]["kind"] != "plugin-scalar":
        sys.exit(f"eigen-seed in results.json: {kinds['eigen-seed']}")
    if kinds["eigen-program"]["kind"] != "program":
        sys.exit(f"eigen-program in results.json: {kinds['eigen-program']}")
    with open(os.path.join(out, "cost.json")) as f:
        cost = {k["name"]: k for k in json.load(f)["kernels"]}
    if "process CPU time" not in cost["eigen-program"].get("scalar_time", ""):
        sys.exit(f"cost.json: eigen-program's time not said to be process CPU time: {cost['eigen-program']}")
    # Without a census a kernel has no cost in flops: it is on no Pareto front and recommended nowhere.
    uncounted = {k["index"] for k in results["kernels"] if k["flops_per_update"] is None}
    on_fronts = [r for p in results["pareto"] for r in p["att"] + p["vel"]]
    chosen = [r["run"] for r in results["recommendations"] if r["run"] >= 0]
    if any(results["runs"][r]["kernel"] in uncounted for r in on_fronts + chosen):
        sys.exit("results.json: a kernel without a census is on a Pareto front or recommended")
    with open(os.path.join(out, "report.md")) as f:
        md = f.read()
    for want in ("eigen-seed (plugin-scalar)", "lane-seed (plugin)", "eigen-program (program)"):
        if want not in md:
            sys.exit(f"report.md: no '{want}'")

    base = os.path.join(w, "eigen-seed-baseline.json")
    run([cli, "gate", "accuracy", "--plugin", eigen, "--baseline", base, "--update"], 0, "gate --update")
    with open(base) as f:
        rows = json.load(f)["rows"]
    if not rows or any(r["kernel"] != "eigen-seed" for r in rows):
        sys.exit(f"{base}: expected eigen-seed's rows alone")
    run([cli, "gate", "accuracy", "--plugin", eigen, "--baseline", base], 0, "gate, same plugin")
    outcome = os.path.join(w, "gate-no-coning.json")
    p = run([cli, "gate", "accuracy", "--plugin", no_coning, "--baseline", base, "--json", outcome], 1,
            "gate, coning removed")
    with open(outcome) as f:
        moved = [m for m in json.load(f)["moved"] if m["change"] == "REGRESSION"]
    coning = [m for m in moved if m["baseline"]["item"].startswith("coning") and m["baseline"]["metric"] == "att_max_rad"]
    if not coning or not all(m["baseline"]["kernel"] == "eigen-seed" for m in moved):
        sys.exit(f"gate without coning: the coning cases' attitude rows are not among the regressions\n{p.stdout}")
    if not any(l.startswith("eigen-seed") and "REGRESSION" in l for l in p.stdout.splitlines()):
        sys.exit(f"gate without coning: no regressed row named on its output\n{p.stdout}")
    ratios = [m["ratio"] for m in coning]
    print(f"gate: eigen-seed passes its own baseline ({len(rows)} rows); without coning it fails on "
          f"{len(moved)} rows, the coning cases' attitude {min(ratios):.3g} to {max(ratios):.4g} times the baseline")

    # The CI example (ci/examples/gate-plugin.sh): the plugin built from its project, gated.
    here = os.path.dirname(os.path.abspath(__file__))
    script = os.path.join(here, "..", "ci", "examples", "gate-plugin.sh")
    prefix = os.path.dirname(os.path.dirname(os.path.abspath(cli)))
    run([script, prefix, here, "eigen_seed", base], 0, "ci/examples/gate-plugin.sh eigen_seed")
    run([script, prefix, here, "eigen_seed_no_coning", base], 1, "ci/examples/gate-plugin.sh eigen_seed_no_coning")
    print("ci/examples/gate-plugin.sh: eigen_seed passes (exit 0), eigen_seed_no_coning fails (exit 1)")

    ref = os.path.join(w, "flight")
    run([cli, "reference", "flight", "--rate", "200", "--duration", "5", "--out", ref], 0, "reference")
    tracks = {}
    for name, plugin in (("seed", None), ("lane-seed", lane), ("eigen-seed", eigen)):
        out_nav = os.path.join(ref, name + ".nav")
        cmd = [cli, "mechanize", "--imu", os.path.join(ref, "imu.txt"), "--init-file",
               os.path.join(ref, "truth.txt"), "--kernel", name, "--out", out_nav]
        run(cmd + (["--plugin", plugin] if plugin else []), 0, "mechanize --kernel " + name)
        with open(out_nav) as f:
            tracks[name] = [[float(x) for x in l.split()] for l in f if not l.startswith("#")]
    if tracks["lane-seed"] != tracks["seed"]:
        sys.exit("mechanize: lane-seed's track is not the seed's")
    if len(tracks["eigen-seed"]) != len(tracks["seed"]):
        sys.exit("mechanize: eigen-seed's track has another number of epochs than the seed's")
    gap = max(abs(a - b) for r, q in zip(tracks["seed"], tracks["eigen-seed"]) for a, b in zip(r[:4], q[:4]))
    if gap > 1e-9:  # time [s], lat, lon [deg], h [m]: rounding, 1e-9 deg is 0.1 mm
        sys.exit(f"mechanize: eigen-seed's position {gap:.3g} from the seed's")
    print(f"mechanize --plugin: lane-seed's {len(tracks['seed'])} epochs the seed's exactly, eigen-seed's "
          f"time and position within {gap:.2g}")

    # propagate --plugin: 64 vehicles, one shared stream, 2 threads; the seed on the batch engine, the
    # plugins each vehicle through their run.
    with open(os.path.join(ref, "truth.txt")) as f:
        init = ",".join(next(l for l in f if not l.startswith("#")).split())
    finals = {}
    for name, plugin in (("seed", None), ("lane-seed", lane), ("eigen-seed", eigen)):
        cmd = [cli, "propagate", "--imu", os.path.join(ref, "imu.txt"), "--init", init, "--n", "64",
               "--threads", "2", "--kernel", name]
        p = run(cmd + (["--plugin", plugin] if plugin else []), 0, "propagate --kernel " + name)
        finals[name] = [[float(x) for x in l.split()] for l in p.stdout.splitlines() if not l.startswith("#")]
    if len(finals["seed"]) != 64 or finals["lane-seed"] != finals["seed"]:
        sys.exit("propagate: lane-seed's 64 final states are not the seed's")
    gap = max(abs(a - b) for r, q in zip(finals["seed"], finals["eigen-seed"]) for a, b in zip(r[:4], q[:4]))
    if len(finals["eigen-seed"]) != 64 or gap > 1e-9:
        sys.exit(f"propagate: eigen-seed's final positions {gap:.3g} from the seed's")
    print(f"propagate --plugin: lane-seed's 64 final states the seed's (batch engine) exactly, eigen-seed's "
          f"time and position within {gap:.2g}")

    program_base = os.path.join(w, "eigen-program-baseline.json")
    run([cli, "gate", "accuracy", "--program", program, "--baseline", program_base, "--update"], 0,
        "gate --program --update")
    run([cli, "gate", "accuracy", "--program", program, "--baseline", program_base], 0, "gate, same program")
    print("gate: eigen-program passes its own baseline")

    bad_dir = os.path.join(w, "bad-report")
    not_a_plugin = os.path.join(w, "not-a-plugin.so")
    with open(not_a_plugin, "w") as f:
        f.write("text\n")
    cases = [
        ([cli, "report", "--quick", "--plugin", not_a_plugin, "--out", bad_dir], not_a_plugin, "not a loadable"),
        ([cli, "report", "--quick", "--plugin", eigen, "--plugin", eigen, "--out", bad_dir], eigen, "taken"),
        ([cli, "gate", "accuracy", "--plugin", eigen], "--plugin", "own baseline"),
        ([cli, "kernels", "--plugin", os.path.join(w, "missing.so")], "missing.so", "not a loadable"),
        ([cli, "report", "--quick", "--program", "=x", "--out", bad_dir], "--program =x", "empty NAME"),
        ([cli, "report", "--quick", "--program", "mine=", "--out", bad_dir], "--program mine=", "empty COMMAND"),
        ([cli, "report", "--quick", "--program", program + " {foo}", "--out", bad_dir], "{foo}", "unknown placeholder"),
        ([cli, "report", "--quick", "--program", "mine=" + os.path.join(w, "missing-program"), "--out", bad_dir],
         "missing-program", "not an executable file"),
        ([cli, "report", "--quick", "--program", "seed=" + program.split("=", 1)[1], "--out", bad_dir], "'seed'",
         "taken"),
        ([cli, "gate", "accuracy", "--program", program], "--program", "own baseline"),
    ]
    for cmd, names, says in cases:
        p = run(cmd, 2, "bad input")
        line = p.stderr.strip()
        if names not in line or says not in line or "\n" in line:
            sys.exit(f"bad input: expected one line naming {names!r} and saying {says!r}, got\n{p.stderr}")
    if os.path.exists(bad_dir):
        sys.exit(f"bad input: {bad_dir} was written")
    print(f"bad input: {len(cases)} cases, each one line naming its file, program or option, exit 2, nothing written")


if __name__ == "__main__":
    main()
