"""Shared helpers of scripts/validate.py and scripts/bench.py: running
mpsfloat, reading what a run leaves behind (summary.json, series.csv,
options.txt, HDF5 snapshots), reference tables and machine facts."""
import argparse
import datetime
import glob
import hashlib
import json
import os
import platform
import re
import shlex
import subprocess
import sys
import time

import numpy as np

ROOT = os.environ.get("MPS_ROOT") or os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("MPS_BUILD") or os.path.join(ROOT, "build")
MPSFLOAT = os.path.join(BUILD, "mpsfloat")
PPE_FLOOR = os.path.join(BUILD, "mps_ppe_floor")
REFERENCE = os.environ.get("MPS_REFERENCE") or os.path.join(ROOT, "tests", "data", "reference")  # copied from ../shared/reference
if not os.path.isdir(REFERENCE):
    REFERENCE = "/work/shared/reference"

# As scripts/env.sh (for direct `python3 scripts/X.py` use): Open MPI as root, 2 ranks on fewer cores.
if hasattr(os, "geteuid") and os.geteuid() == 0:
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
os.environ.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")


def log(msg):
    print(f"[{time.strftime('%H:%M:%S')}] {msg}", flush=True)


def mpiexec(ranks):
    # unbound: Open MPI binds rank 0 of every mpiexec to core 0, so two 1-rank
    # runs side by side (--jobs 2) shared one core and left the other idle
    return ["mpiexec", "--bind-to", "none", "-n", str(ranks)]


def _cpu_busy():
    """Busy CPU seconds of the whole machine so far (/proc/stat), or None."""
    try:
        with open("/proc/stat") as f:
            v = [int(x) for x in f.readline().split()[1:]]
    except (OSError, ValueError):
        return None
    idle = v[3] + (v[4] if len(v) > 4 else 0)
    return (sum(v[:8]) - idle) / os.sysconf("SC_CLK_TCK")


def _children_cpu():
    import resource
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


class OtherLoad:
    """CPU used by everything but our child processes over an interval, in cores."""

    def __enter__(self):
        self.b0, self.c0, self.t0 = _cpu_busy(), _children_cpu(), time.time()
        return self

    def __exit__(self, *exc):
        b1, c1, t1 = _cpu_busy(), _children_cpu(), time.time()
        self.children_cpu = c1 - self.c0
        self.cores = np.nan if self.b0 is None or b1 is None or t1 <= self.t0 else \
            max(0.0, ((b1 - self.b0) - (c1 - self.c0)) / (t1 - self.t0))
        return False


def wait_quiet(max_wait, threshold=0.3, sample=3.0):
    """Waits (at most max_wait s) until other jobs use less than `threshold`
    cores over a `sample`-second window; returns (cores seen last, seconds waited)."""
    t0 = time.time()
    while True:
        with OtherLoad() as o:
            time.sleep(sample)
        waited = time.time() - t0
        if not (o.cores >= threshold) or waited >= max_wait:
            if waited > sample + 1:
                log(f"  waited {waited:.0f} s for a quieter machine (other jobs now {o.cores:.2f} cores)")
            return o.cores, waited
        time.sleep(7)


def same_run(a, b):
    """Two stamps name the same run whatever build directory the executable was in (summary.json records
    the build, and the docs say which builds made their runs)."""
    def norm(t):
        return re.sub(r"\S*/mpsfloat\b", "mpsfloat", t)
    return norm(a) == norm(b)


def scene_digest(scene):
    with open(os.path.join(ROOT, scene), "rb") as f:
        return hashlib.sha1(f.read()).hexdigest()


STOPPED = ("blowup", "noisy", "ksp_diverged")   # a run that stopped itself with a diagnosis


def run_mps(scene, outdir, ranks, opts, reuse=False, logfile=None, binary=None, reuse_stopped=False):
    """Runs mpsfloat (or `binary`, another build's) on `ranks` ranks with extra
    options `opts` (a dict or a list); returns the summary (dict). With reuse, an earlier run in outdir
    made with the same command line and scene file and status ok is taken as
    it is (a stamp from before the scene's digest was recorded counts when it
    is newer than the scene file); with reuse_stopped also one that stopped itself with a diagnosis
    (for a study that reports where a setting stops)."""
    if isinstance(opts, dict):
        args = []
        for k, v in opts.items():
            args += [f"-{k}"] + ([] if v is None else [str(v)])
    else:
        args = list(opts)
    cmd = mpiexec(ranks) + [binary or MPSFLOAT, "-scene", scene, "-output_dir", outdir, "-overwrite", "-quiet"] + args
    stamp = os.path.join(outdir, "command.txt")
    summ = os.path.join(outdir, "summary.json")
    text = shlex.join(cmd) + f"\n# scene sha1 {scene_digest(scene)}"  # an edited scene file is a new run
    if reuse and os.path.exists(stamp) and os.path.exists(summ):
        with open(stamp) as f:
            old = f.read().strip()
        s = read_summary(outdir)
        legacy = same_run(old, shlex.join(cmd)) and os.path.getmtime(stamp) > os.path.getmtime(os.path.join(ROOT, scene))
        if (same_run(old, text) or legacy) and (s.get("status") == "ok" or reuse_stopped and s.get("status") in STOPPED):
            try:
                with open(os.path.join(outdir, "other_load.json")) as f:
                    ol = json.load(f)
                s["_other_cores"], s["_cpu_s"] = ol["other_jobs_cores"], ol.get("cpu_s", float("nan"))
            except (OSError, ValueError, KeyError):
                s["_other_cores"] = s["_cpu_s"] = float("nan")
            log(f"reusing {outdir} ({s['particles']} particles, {s['steps']} steps, {s['wall_time_s']:.1f} s)")
            return s
    os.makedirs(os.path.dirname(os.path.abspath(outdir)), exist_ok=True)
    log(f"run: {text}")
    t0 = time.time()
    for attempt in range(2):  # one retry when no summary came out at all (e.g. the binary was relinking)
        if os.path.exists(summ):
            os.remove(summ)
        with OtherLoad() as load:
            p = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if os.path.exists(summ):
            break
        sys.stderr.write(f"mpsfloat failed (exit {p.returncode}) without summary.json:\n{p.stdout[-3000:]}\n")
        time.sleep(3)
    if logfile:
        with open(logfile, "w") as f:
            f.write(text + "\n" + p.stdout)
    if not os.path.exists(summ):
        sys.stderr.write(p.stdout[-4000:])
        raise RuntimeError(f"mpsfloat failed (exit {p.returncode}) without summary.json: {text}")
    s = read_summary(outdir)
    with open(stamp, "w") as f:
        f.write(text + "\n")
    with open(os.path.join(outdir, "other_load.json"), "w") as f:
        json.dump({"other_jobs_cores": load.cores, "cpu_s": load.children_cpu}, f)
    log(f"  -> status {s['status']}, {s['particles']} particles, {s['steps']} steps, "
        f"{s['wall_time_s']:.2f} s run wall ({time.time() - t0:.1f} s elapsed), exit {p.returncode}; "
        f"other jobs used {load.cores:.2f} cores meanwhile")
    if s.get("status") != "ok":
        sys.stderr.write(f"warning: run ended with status {s['status']}: {s.get('message')}\n")
        sys.stderr.write(p.stdout[-2000:])
    s["_command"] = text
    s["_exit"] = p.returncode
    s["_other_cores"] = load.cores
    s["_cpu_s"] = load.children_cpu
    return s


def run_floor(ranks, n, extra=(), repeat=5):
    cmd = mpiexec(ranks) + [PPE_FLOOR, "-n", str(n), "-repeat", str(repeat)] + list(extra)
    log(f"run: {shlex.join(cmd)}")
    for attempt in range(2):  # one retry: the build directory is shared and may be relinking
        with OtherLoad() as load:
            p = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = [l for l in p.stdout.splitlines() if l.startswith("{")]
        if line:
            break
        sys.stderr.write(f"mps_ppe_floor failed (exit {p.returncode}):\n{p.stdout[-2000:]}{p.stderr[-2000:]}\n")
        time.sleep(3)
    if not line:
        sys.stderr.write(p.stdout + p.stderr)
        raise RuntimeError(f"mps_ppe_floor failed (exit {p.returncode}): {shlex.join(cmd)}")
    r = json.loads(line[-1])
    r["_command"] = shlex.join(cmd)
    r["_other_cores"] = load.cores
    log(f"  -> {r['unknowns']} unknowns, {r['its']} its, {r['seconds']:.4f} s ({r['pc_type']}, {r['converged_reason']})")
    return r


def read_summary(outdir):
    with open(os.path.join(outdir, "summary.json")) as f:
        return json.load(f)


def read_series(outdir):
    """series.csv as a dict of float arrays keyed by column name."""
    path = os.path.join(outdir, "series.csv")
    with open(path) as f:
        head = f.readline().strip().split(",")
    data = np.genfromtxt(path, delimiter=",", skip_header=1, dtype=float)
    data = np.atleast_2d(data)
    return {h: data[:, i] for i, h in enumerate(head)}


def read_options(outdir):
    """options.txt (the resolved scene keys of the run) as a dict of strings."""
    opts = {}
    with open(os.path.join(outdir, "options.txt")) as f:
        for line in f:
            line = line.strip()
            if not line.startswith("-"):
                continue
            k, _, v = line[1:].partition(" ")
            opts[k] = v
    return opts


def option_vec(opts, key, default=None):
    if key not in opts:
        return default
    return [float(x) for x in re.split(r"[,\s]+", opts[key].strip("[] ")) if x]


def snapshots(outdir):
    return sorted(glob.glob(os.path.join(outdir, "snap_*.h5")))


def read_snapshot(path, fields=("position", "pressure", "kind", "id")):
    import h5py
    with h5py.File(path, "r") as f:
        d = {k: f[k][...] for k in fields}
        d["time"] = float(f.attrs["time"])
    return d


def read_reference(name):
    """A reference CSV: (comment lines without '# ', dict of columns)."""
    path = os.path.join(REFERENCE, name)
    comments, rows, head = [], [], None
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            if line.startswith("#"):
                comments.append(line.lstrip("#").strip())
            elif head is None:
                head = line.split(",")
            else:
                rows.append([float(x) for x in line.split(",")])
    a = np.array(rows)
    return comments, {h: a[:, i] for i, h in enumerate(head)}


def _sh(cmd):
    try:
        return subprocess.run(cmd, shell=True, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                              text=True, cwd=ROOT).stdout.strip()
    except OSError:
        return ""


def machine():
    model = _sh("lscpu | grep 'Model name'")
    model = model.split(":", 1)[1].strip() if ":" in model else (model or platform.processor())
    rev = _sh("git rev-parse --short=12 HEAD") or "unknown"
    dirty = _sh("git status --porcelain --untracked-files=no -- src include CMakeLists.txt")
    return {
        "nproc": _sh("nproc"),
        "cpu": model,
        "date": datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z"),
        "git": rev + ("+local changes in src/include/CMakeLists.txt" if dirty else ""),
        "kernel": platform.release(),
        "mpi": _sh("mpiexec --version | head -1"),
        "python": sys.executable,
    }


def moving_average(t, y, width):
    """Moving average of y over a window of `width` seconds (uneven steps; the
    window is cut at the ends of the series)."""
    c = np.concatenate([[0], np.cumsum(y[1:] * np.diff(t))])
    lo = np.interp(t - width / 2, t, c)
    hi = np.interp(t + width / 2, t, c)
    return (hi - lo) / np.maximum(np.clip(t + width / 2, t[0], t[-1]) - np.clip(t - width / 2, t[0], t[-1]), 1e-12)


def md_table(headers, rows):
    out = ["| " + " | ".join(headers) + " |", "|" + "|".join("---" for _ in headers) + "|"]
    for r in rows:
        out.append("| " + " | ".join(str(x) for x in r) + " |")
    return "\n".join(out)


def plan_runs_table(runs, res):
    """Markdown table of a study's runs [(key, scene, out, opts)] and their summaries."""
    tab = []
    for key, scene, out, opts in runs:
        s = res.get(key)
        tab.append([key, f"`{scene}`"] + ([s["particles"], s["steps"], f"{s['sim_time']:g}", s["ranks"],
                                           f"{s['wall_time_s']:.0f}", f"{s['us_per_particle_step']:.1f}", s["status"],
                                           s.get("git_revision", "?")] if s else ["—"] * 6 + ["not run / failed", "—"]))
    return md_table(["run", "scene", "particles", "steps", "t_end [s]", "ranks", "wall [s]", "µs/particle-step",
                     "status", "revision"], tab)


def add_study_options(ap, workdir):
    """The options every study script of bodies shares: work directory, ranks
    and jobs, --quick and --report-only."""
    ap.add_argument("--workdir", default=workdir)
    ap.add_argument("--ranks", type=int, default=1, help="MPI ranks per run (default 1)")
    ap.add_argument("--jobs", type=int, default=2, help="runs at a time (default 2)")
    ap.add_argument("--quick", action="store_true", help="tiny runs to test the script (not a validation)")
    ap.add_argument("--report-only", action="store_true", help="only analyse the runs already in the work directory")


def add_finished_runs(runs, res, command_text):
    """Adds to res every run of the plan that already finished in its directory
    with the same command line (command_text(key, scene, out, opts)) and scene."""
    for key, scene, out, opts in runs:
        if not res.get(key) and os.path.exists(os.path.join(out, "summary.json")):
            stamp = os.path.join(out, "command.txt")
            lines = open(stamp).read().strip().split("\n") if os.path.exists(stamp) else [""]
            if same_run(lines[0], command_text(key, scene, out, opts)) and \
                    lines[1:2] in ([], [f"# scene sha1 {scene_digest(scene)}"]):
                res[key] = read_summary(out)


def fmt(x, spec=".3g"):
    if x is None or (isinstance(x, float) and not np.isfinite(x)):
        return "n/a"
    return format(x, spec)


# The pressure numerics for water near rest and gentle waves (docs/pressure_bias.md): scene keys as options
AT_REST = {"gradient": "corrected", "surface_pressure": "hydrostatic"}
# Standard MPS (K&O 1996), whatever the scene file sets
STANDARD = {"gradient": "standard", "surface_pressure": "zero"}


def study_parser(doc, name):
    """Command-line options shared by the validation studies that write docs/NAME.md."""
    ap = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="coarse and short (a smoke test of the script)")
    ap.add_argument("--reuse", action="store_true", help="take finished runs with the same command line as they are")
    ap.add_argument("--workdir", default=os.path.join(ROOT, "out", name))
    ap.add_argument("--docs", default=os.path.join(ROOT, "docs"))
    return ap


def finish_axes(ax, xlabel, ylabel, title=None, legend=8, log=False):
    """Labels, grid (on both tick levels if log) and legend (font size; 0: none) as the studies' plots have them."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(alpha=0.3, which="both" if log else "major")
    if legend:
        ax.legend(fontsize=legend)


def save_figure(fig, path, dpi=110):
    import matplotlib.pyplot as plt
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)


def error_plot(path, pts, names, goal, ylabel):
    """Error against wall time, log-log, as the studies draw it: pts {group label: [(wall [s], error a,
    error b, spacing [m])]}; error a solid with each spacing marked, error b dashed in the same colour;
    names (a, b) end the legend's labels; goal [%] a grey line. Saves the figure at path."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for g, p in sorted(pts.items()):
        p = sorted(p)
        line, = ax.loglog([q[0] for q in p], [100 * max(q[1], 1e-4) for q in p], "o-", label=f"{g}, {names[0]}")
        ax.loglog([q[0] for q in p], [100 * max(q[2], 1e-4) for q in p], "s--", color=line.get_color(),
                  mfc="none", label=f"{g}, {names[1]}")
        for w, e, _, sp in p:
            ax.annotate(f"{1000 * sp:g} mm", (w, 100 * max(e, 1e-4)), fontsize=8)
    ax.axhline(goal, color="0.5", ls="--", lw=0.8)
    ax.set_xlabel("wall time [s] (1 rank)")
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_doc(path, lines):
    with open(path, "w") as f:
        f.write("\n".join(lines))
    log(f"wrote {path}")


def runs_table(rows):
    """The table of runs (dicts with key and summary s) that ends a validation doc."""
    return md_table(["run", "particles", "steps", "wall [s]", "status"],
                    [[r["key"], r["s"]["particles"], r["s"]["steps"], f"{r['s']['wall_time_s']:.0f}", r["s"]["status"]]
                     for r in rows]) + "\n"


def revisions_note(summaries):
    """A sentence on the solver revisions the runs were made with."""
    revs = sorted({s.get("git_revision", "?") for s in summaries})
    if len(revs) == 1:
        return f"All runs were made with the same solver build (`{revs[0]}`)."
    return ("**The runs were made with different solver builds** (" + ", ".join(f"`{r}`" for r in revs)
            + "), so runs of different builds are not strictly comparable.")
