#!/usr/bin/python3
"""strapbench gate accuracy from the command line: the committed baseline passes; a baseline that says an
error was smaller fails on that row; a kernel that left the catalogue fails, one new since the baseline is
reported; bad input exits 2 naming what is wrong, with nothing written; --update --kernels merges.

usage: cli_test.py STRAPBENCH COMMITTED_ACCURACY_BASELINE [subset]

subset (the sanitizer build): the committed baseline's pass on three kernels instead of all; the whole pass
runs in the Release build, and under the sanitizers in AccuracyGate.TheUnchangedCataloguePassesEveryRowOfThe-
Baseline.
"""
import json
import os
import subprocess
import sys
import tempfile

strapbench, committed = sys.argv[1:3]
subset = ["seed", "quat4", "dcm4-exact"] if sys.argv[3:] == ["subset"] else None


def run(*args):
    p = subprocess.run([strapbench, "gate", *args], capture_output=True, text=True)
    print("$ strapbench gate", " ".join(args), "->", p.returncode)
    return p


def load(path):
    with open(path) as f:
        return json.load(f)


def save(path, doc):
    with open(path, "w") as f:
        json.dump(doc, f)


with tempfile.TemporaryDirectory() as d:
    out = os.path.join(d, "out.json")
    base = load(committed)

    if subset:
        p = run("accuracy", "--baseline", committed, "--json", out, "--kernels", ",".join(subset))
        expected = sum(1 for r in base["rows"] if r["kernel"] in subset)
    else:
        p = run("accuracy", "--baseline", committed, "--json", out)
        expected = len(base["rows"])
    assert p.returncode == 0, p.stdout + p.stderr
    v = load(out)
    assert v["status"] == "pass" and v["compared"] == expected and expected > 0 and v["moved"] == [], v

    # A baseline 1% below today's seed error on one row: that row, and only it, regresses.
    edited = json.loads(json.dumps(base))
    target = next(r for r in edited["rows"] if r["kernel"] == "seed" and r["metric"] == "att_max_rad")
    target["value"] /= 1.01
    save(os.path.join(d, "tighter.json"), edited)
    p = run("accuracy", "--baseline", os.path.join(d, "tighter.json"), "--json", out, "--kernels", "seed")
    assert p.returncode == 1, p.stdout
    v = load(out)
    assert v["regressions"] == 1 and v["moved"][0]["baseline"]["item"] == target["item"], v
    assert abs(v["moved"][0]["ratio"] - 1.01) < 1e-9, v
    assert "REGRESSION" in p.stdout and target["item"] in p.stdout, p.stdout

    # quat3 renamed to a kernel that no longer exists: gone (fail); quat3 itself is new (reported).
    renamed = json.loads(json.dumps(base))
    for r in renamed["rows"]:
        if r["kernel"] == "quat3":
            r["kernel"] = "quat3-retired"
    save(os.path.join(d, "renamed.json"), renamed)
    p = run("accuracy", "--baseline", os.path.join(d, "renamed.json"), "--json", out, "--kernels", "seed,quat3")
    assert p.returncode == 1, p.stdout
    v = load(out)
    assert v["kernels_gone"] == ["quat3-retired"] and v["kernels_new"] == ["quat3"], v
    assert "kernel gone since the baseline: quat3-retired" in p.stdout, p.stdout

    # A metric gone from the run (a row the baseline has and the gate no longer measures) fails.
    extra = json.loads(json.dumps(base))
    extra["rows"].append({"kernel": "seed", "item": "cruise@100Hz", "metric": "vanished_metric", "value": 1,
                          "floor": 0})
    save(os.path.join(d, "extra.json"), extra)
    p = run("accuracy", "--baseline", os.path.join(d, "extra.json"), "--kernels", "seed")
    assert p.returncode == 1 and "ROW GONE" in p.stdout, p.stdout

    # Could not run: exit 2, the input named, nothing written.
    for args, needle in [(["accuracy", "--kernels", "no-such-kernel"], "--kernels: no kernel named"),
                         (["accuracy", "--baseline", os.path.join(d, "missing.json")], "cannot open"),
                         (["accuracy", "--baseline", committed, "--bogus", "1"], "unknown option --bogus"),
                         (["sideways"], "must be accuracy, work or speed"),
                         (["work", "--probe", os.path.join(d, "no-probe")], "no such file")]:
        if os.path.exists(out):
            os.unlink(out)
        p = run(*args, "--json", out) if args[0] != "sideways" else run(*args)
        assert p.returncode == 2 and needle in p.stderr, (args, p.stderr)
        assert not os.path.exists(out), args
    wrong_gate = load(committed)
    wrong_gate["gate"] = "work"
    save(os.path.join(d, "wrong.json"), wrong_gate)
    p = run("accuracy", "--baseline", os.path.join(d, "wrong.json"))
    assert p.returncode == 2 and "gate: must be \"accuracy\"" in p.stderr, p.stderr
    with open(os.path.join(d, "broken.json"), "w") as f:
        f.write('{"format": "strapbench-gate-baseline/1",\n "gate": "accuracy",\n "rows": [,]}\n')
    p = run("accuracy", "--baseline", os.path.join(d, "broken.json"))
    assert p.returncode == 2 and "broken.json:3:" in p.stderr, p.stderr

    # --update --kernels seed replaces seed's rows and keeps every other kernel's, byte for byte.
    merged = os.path.join(d, "merged.json")
    save(merged, edited)
    p = run("accuracy", "--baseline", merged, "--update", "--kernels", "seed")
    assert p.returncode == 0, p.stderr
    m = load(merged)
    assert len(m["rows"]) == len(base["rows"]), (len(m["rows"]), len(base["rows"]))
    key = lambda r: (r["kernel"], r["item"], r["metric"])
    # The rewritten file gives a diverged row's null its reason ("value_null_reason"); the values are equal.
    plain = lambda rows: sorted(({k: v for k, v in r.items() if not k.endswith("_null_reason")} for r in rows), key=key)
    assert plain(m["rows"]) == plain(base["rows"]), "seed's rows measured afresh"
    assert all(r["value_null_reason"].startswith("non-finite") for r in m["rows"] if r["value"] is None)
print("ok")
