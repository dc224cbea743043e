"""Fixtures of the module's tests: the CLI binary (STRAPBENCH_EXE, set by CTest) and a reference run that
both the CLI and the module read."""
import os
import subprocess

import numpy as np
import pytest

import strapbench


def cli_path():
    exe = os.environ.get("STRAPBENCH_EXE")
    if not exe or not os.access(exe, os.X_OK):
        pytest.skip("STRAPBENCH_EXE (the strapbench CLI) not set: run through ctest")
    return exe


def run_cli(*args, check=True):
    """Runs `strapbench ARGS`; returns the CompletedProcess (text)."""
    p = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"strapbench {' '.join(map(str, args))}: exit {p.returncode}: {p.stderr}")
    return p


def cli_error(*args):
    """The message of a CLI run that must fail with bad input (exit 2): stderr after 'error: '."""
    p = run_cli(*args, check=False)
    assert p.returncode == 2, (p.returncode, p.stderr)
    first = p.stderr.strip().splitlines()[-1]
    return first.split("error: ", 1)[1]


def init_text(record):
    """A state as --init takes it: repr gives the shortest digits that read back to the same double."""
    return ",".join(repr(float(x)) for x in record)


def save_imu(path, imu):
    np.savetxt(path, imu, fmt="%.17g")  # no header: line k + 1 holds row k
    return path


def save_nav(path, nav):
    np.savetxt(path, np.atleast_2d(nav), fmt="%.17g")
    return path


def load(path_or_text, columns):
    """A CLI's navigation output as an array, bit for bit (17 significant digits read back exactly)."""
    return np.loadtxt(path_or_text, comments="#", ndmin=2).reshape(-1, columns)


@pytest.fixture(scope="session")
def flight(tmp_path_factory):
    """`strapbench reference flight --rate 200 --duration 3`: its directory and the module's arrays."""
    d = tmp_path_factory.mktemp("flight")
    run_cli("reference", "flight", "--rate", 200, "--duration", 3, "--out", d)
    imu, truth = strapbench.reference("flight", rate=200, duration=3)
    return d, imu, truth


def same_bits(a, b):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and a.tobytes() == b.tobytes()
