"""Helpers for the physics tests: run mpsfloat, read its output."""
import csv, glob, json, os, shutil, subprocess, sys

import h5py
import numpy as np

ROOT = os.environ.get("MPS_ROOT", os.path.join(os.path.dirname(__file__), "..", ".."))
EXE = os.environ.get("MPS_EXE", os.path.join(ROOT, "build", "mpsfloat"))
MPIEXEC = os.environ.get("MPS_MPIEXEC", "mpiexec")
REF = os.path.join(ROOT, "tests", "data", "reference")


def run(scene, outdir, np_=2, *opts):
    """Runs a scene; returns the summary, with what the run wrote on stderr (warnings) under "_stderr"."""
    if os.path.isdir(outdir):
        shutil.rmtree(outdir)
    cmd = [MPIEXEC, "-n", str(np_), EXE, "-scene", os.path.join(ROOT, scene),
           "-output_dir", outdir, "-quiet"] + [str(o) for o in opts]
    print("$", " ".join(cmd), flush=True)
    r = subprocess.run(cmd, capture_output=True, text=True)
    sys.stdout.write(r.stdout[-2000:])
    sys.stderr.write(r.stderr[-2000:])
    if r.returncode != 0:
        raise SystemExit(f"FAIL: mpsfloat exited with {r.returncode}")
    with open(os.path.join(outdir, "summary.json")) as f:
        s = json.load(f)
    s["_stderr"] = r.stderr
    return s


def series(outdir):
    return np.genfromtxt(os.path.join(outdir, "series.csv"), delimiter=",", names=True)


def at_times(ser, col, times):
    """Column col of a series at the last step before each of times (steps differ between runs, so
    compare runs there)."""
    return ser[col][np.searchsorted(ser["t"], np.asarray(times) * (1 + 1e-9)) - 1]


def snapshots(outdir):
    """Yields (time, dict of arrays) for every snapshot."""
    for f in sorted(glob.glob(os.path.join(outdir, "snap_*.h5"))):
        with h5py.File(f, "r") as h:
            yield float(h.attrs["time"]), {k: h[k][:] for k in h.keys()}


def reference(name):
    """A reference CSV (comment lines start with #) as a dict of columns."""
    path = os.path.join(REF, name)
    with open(path) as f:
        rows = [l for l in f if not l.startswith("#")]
    r = csv.DictReader(rows)
    data = [row for row in r]
    return {k: np.array([float(d[k]) for d in data]) for k in r.fieldnames}


def check(cond, msg):
    print(("ok   " if cond else "FAIL ") + msg, flush=True)
    return bool(cond)
