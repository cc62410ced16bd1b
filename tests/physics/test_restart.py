"""Checkpoint and restart. N steps straight equal N/2 + restart + N/2: every
column of series.csv to the last printed digit at 1 and at 2 ranks; a
restart at another rank count agrees within solver tolerance; SIGTERM
finishes the step, writes a checkpoint and stops (exit 3), and the run
continues from it; damaged, truncated, foreign or mismatched checkpoints, an
end before the checkpoint and an output directory that holds another run
(another run of the same scene and steps too) are refused with a clear
message and leave the output untouched; -overwrite removes an earlier run's
checkpoints."""
import glob, json, os, re, shutil, signal, subprocess, sys, time
import h5py
import numpy as np
from mpsrun import EXE, MPIEXEC, ROOT, series, at_times, check

SCENE = os.path.join(ROOT, "input/dam_break_2d.yaml")
# the noise pass on (a limit the dam break never reaches), so its running mean goes through the checkpoint too
BASE = ["-scene", SCENE, "-spacing", "0.008", "-quiet", "-pressure_noise_limit", "1000"]


def mps(n, *opts, expect=0):
    cmd = [MPIEXEC, "-n", str(n), EXE] + BASE + [str(o) for o in opts]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)  # a rank left waiting would hang
    if r.returncode != expect:
        print(" ".join(cmd), "\n", r.stdout[-1500:], r.stderr[-1500:])
    return r


def fresh(d):
    shutil.rmtree(d, ignore_errors=True)
    return os.path.abspath(d)


ok = True
for n in (1, 2):
    a, b = fresh(f"rs_straight_np{n}"), fresh(f"rs_split_np{n}")
    # every run here writes checkpoints every 0.05 s: at each one the solver starts a new preconditioner
    # (as a restarted run does), which changes the pressures within the solver's tolerance, not bit for bit
    ok &= check(mps(n, "-output_dir", a, "-end_time", 0.2, "-checkpoint_every", 0.05).returncode == 0, f"np{n}: straight run")
    ok &= check(mps(n, "-output_dir", b, "-end_time", 0.1, "-checkpoint_every", 0.05).returncode == 0, f"np{n}: first half")
    ck = sorted(glob.glob(os.path.join(b, "checkpoint_*.h5")))
    ok &= check(len(ck) == 2, f"np{n}: two checkpoints kept ({[os.path.basename(c) for c in ck]})")
    if n == 1:   # the first half's state, to continue on 2 ranks below
        shutil.copytree(b, fresh("rs_other"))
    ok &= check(mps(n, "-output_dir", b, "-end_time", 0.2, "-restart", ck[-1], "-checkpoint_every", 0.05).returncode == 0, f"np{n}: restart")
    same = open(os.path.join(a, "series.csv")).read() == open(os.path.join(b, "series.csv")).read()
    ok &= check(same, f"np{n}: series.csv identical to the last digit")
    pa, pb = (json.load(open(os.path.join(d, "summary.json")))["pressure_noise"] for d in (a, b))
    ok &= check(pa == pb, f"np{n}: the pressure noise's running mean continues through the restart ({pa})")
    # a checkpoint that the restarted run wrote (its series row from after the restart) continues too
    new = sorted(set(glob.glob(os.path.join(b, "checkpoint_*.h5"))) - set(ck))
    ok &= check(len(new) >= 1 and mps(n, "-output_dir", b, "-end_time", 0.2, "-restart", new[0], "-checkpoint_every", 0.05).returncode == 0,
                f"np{n}: restart from the restarted run's checkpoint ({[os.path.basename(c) for c in new]})")
    ok &= check(open(os.path.join(a, "series.csv")).read() == open(os.path.join(b, "series.csv")).read(), f"np{n}: series.csv identical again")

# another rank count: the 1-rank checkpoint continued on 2 ranks
c = os.path.abspath("rs_other")
ck = sorted(glob.glob(os.path.join(c, "checkpoint_*.h5")))[-1]
ok &= check(mps(2, "-output_dir", c, "-end_time", 0.2, "-restart", ck).returncode == 0, "1-rank checkpoint continued on 2 ranks")
sa, sc = series(os.path.abspath("rs_straight_np1")), series(c)
due = np.arange(0.11, 0.2, 0.01)   # after the restart at 0.1 s
front = [at_times(ser, "front_x", due) for ser in (sa, sc)]
diff = np.abs(front[0] - front[1]).max()
ok &= check(min(sa["t"][-1], sc["t"][-1]) >= 0.2 and len(sc) > 150 and diff < 0.01 * 0.146, f"front within 1% of L ({diff:.2e} m, {len(sc)} rows)")

# bad checkpoints: refused, output untouched
d = os.path.abspath("rs_split_np1")
before = open(os.path.join(d, "series.csv")).read()
good = sorted(glob.glob(os.path.join(d, "checkpoint_*.h5")))[-1]
trunc = os.path.abspath("rs_truncated.h5")
with open(good, "rb") as f, open(trunc, "wb") as g:
    g.write(f.read()[: os.path.getsize(good) // 2])
def damaged(name, dataset, index, value):
    """A copy of the good checkpoint with one value of a dataset changed."""
    path = os.path.abspath(name)
    shutil.copy(good, path)
    with h5py.File(path, "r+") as h:
        h[dataset][index] = value
    return path
def bad_row():
    """A copy of the good checkpoint whose series row h5py rewrote as a variable-length string."""
    path = os.path.abspath("rs_bad_row.h5")
    shutil.copy(good, path)
    with h5py.File(path, "r+") as h:
        h.attrs["series_row"] = "0.1,0.0004\n"
    return path
cases = [("missing", os.path.abspath("no_such_checkpoint.h5"), [], "cannot read checkpoint"),
         ("a kind out of range", damaged("rs_bad_kind.h5", "kind", 5, 7), [], "is damaged: a particle's kind is out of range"),
         ("a position not finite", damaged("rs_bad_position.h5", "position", (3, 1), float("nan")), [], "is damaged: a position or velocity is not finite"),
         ("a series row not of the checkpoint's kind", bad_row(), [], "is damaged: its series row is not a string"),
         ("truncated", trunc, [], "checkpoint"),
         ("not a checkpoint", os.path.join(d, "snap_00001.h5"), [], "is not an mpsfloat checkpoint"),
         ("another spacing", good, ["-spacing", "0.004"], "does not match the scene: key 'spacing'"),
         ("another scene", good, ["-scene", os.path.join(ROOT, "input/dam_break_3d.yaml")], "was written for scene"),
         ("another tank", good, ["-walls_0_max", "0.8,0.6"], "does not match the scene: the number of cells"),
         ("another water column", good, ["-fluid_0_max", "0.146,0.3"], "does not match the scene: the particle count"),
         ("an end before the checkpoint", good, ["-end_time", "0.05"], "key 'end_time' = 0.05 is not after the time of checkpoint")]
for what, path, extra, expect in cases:
    r = mps(1, "-output_dir", d, "-end_time", 0.2, "-restart", path, *extra, expect=1)
    msg = next((l for l in r.stderr.splitlines() if "mpsfloat: error" in l), "")
    print(f"{what}: exit {r.returncode}: {msg}")
    ok &= check(r.returncode == 1 and expect in msg and path in msg, f"{what}: refused, naming the file")
# damage in the last rank's slice on 2 ranks: every rank stops, none is left waiting
with h5py.File(good, "r") as h:
    last = len(h["kind"]) - 1
path = damaged("rs_bad_kind_last.h5", "kind", last, 7)
r = mps(2, "-output_dir", d, "-end_time", 0.3, "-restart", path, expect=1)
ok &= check(r.returncode == 1 and "is damaged: a particle's kind is out of range" in r.stderr, "2 ranks, damage in rank 1's slice: refused")

# the output directory must hold the run that wrote the checkpoint, with the columns this scene writes
r = mps(1, "-output_dir", d, "-end_time", 0.3, "-restart", good, "-pressure_noise_limit", "0", expect=1)
ok &= check(r.returncode == 1 and "its columns are not those this scene writes" in r.stderr, "noise columns switched off: refused")
other = fresh("rs_foreign")
ok &= check(mps(1, "-output_dir", other, "-end_time", 0.02).returncode == 0, "another run of the scene, to 0.02 s")
other_before = open(os.path.join(other, "series.csv")).read()
r = mps(1, "-output_dir", other, "-end_time", 0.3, "-restart", good, expect=1)
ok &= check(r.returncode == 1 and "has no row at the checkpoint's time" in r.stderr, "restart into another run's directory: refused")
ok &= check(open(os.path.join(other, "series.csv")).read() == other_before, "the other run's series was left untouched")
ok &= check(open(os.path.join(d, "series.csv")).read() == before, "the output was left untouched")
# two runs of the same scene with the same fixed steps (a parameter study): the directory of the other
# one has a row at the checkpoint's time too, but not the checkpoint's row
fixed = ["-end_time", 0.06, "-dt_max", 0.0004]
x, y = fresh("rs_study_a"), fresh("rs_study_b")
ok &= check(mps(1, "-output_dir", x, *fixed, "-checkpoint_every", 0.05).returncode == 0, "parameter study: run a")
ok &= check(mps(1, "-output_dir", y, *fixed, "-gravity", "0,-9.8").returncode == 0, "parameter study: run b, another gravity")
ck = sorted(glob.glob(os.path.join(x, "checkpoint_*.h5")))[-1]
with h5py.File(ck, "r") as h:
    tck = float(h.attrs["state"][0])
ra, rb = (next((l for l in open(os.path.join(q, "series.csv")) if l[0].isdigit() and float(l.split(",")[0]) == float(f"{tck:.10g}")), "") for q in (x, y))
ok &= check(ra and rb and ra.split(",")[0] == rb.split(",")[0] and ra != rb, f"both have a row at the checkpoint's time t = {tck:.6g} s, with other values")
y_before = open(os.path.join(y, "series.csv")).read()
r = mps(1, "-output_dir", y, "-end_time", 0.1, "-restart", ck, expect=1)
ok &= check(r.returncode == 1 and "is not the checkpoint's" in r.stderr and y in r.stderr, "restart into the other run's directory: refused, naming it")
ok &= check(open(os.path.join(y, "series.csv")).read() == y_before, "the other run's series was left untouched")
ok &= check(mps(1, "-output_dir", x, "-end_time", 0.1, "-restart", ck, "-gravity", "0,-9.8").returncode == 0,
            "the checkpoint's own directory, with an option changed for the rest of the run: continues")
old = os.path.abspath("rs_no_row.h5")   # a checkpoint written before it kept its row: the other checks only
shutil.copy(ck, old)
with h5py.File(old, "r+") as h:
    del h.attrs["series_row"]
ok &= check(mps(1, "-output_dir", y, "-end_time", 0.1, "-restart", old).returncode == 0, "a checkpoint without its row: the older checks only")

# an earlier run's checkpoints count as that run: refused without -overwrite, removed with it
# (a restart could otherwise take one of them for the new run's)
e = fresh("rs_earlier")
os.makedirs(e)
shutil.copy(good, e)
r = mps(1, "-output_dir", e, "-end_time", 0.02, expect=1)
ok &= check(r.returncode == 1 and "holds an earlier run (checkpoint_" in r.stderr, "a directory with a checkpoint: refused")
ok &= check(mps(1, "-output_dir", e, "-end_time", 0.02, "-overwrite").returncode == 0, "-overwrite")
ok &= check(not glob.glob(os.path.join(e, "checkpoint_*.h5")), "-overwrite removed the earlier run's checkpoint")

# SIGTERM: checkpoint and stop, then continue
s = fresh("rs_signal")
p = subprocess.Popen([EXE] + BASE + ["-output_dir", s, "-end_time", "0.6"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
t0 = time.time()
while time.time() - t0 < 60 and not (os.path.exists(os.path.join(s, "series.csv")) and os.path.getsize(os.path.join(s, "series.csv")) > 3000):
    time.sleep(0.2)
p.send_signal(signal.SIGTERM)
rc = p.wait(60)
summ = json.load(open(os.path.join(s, "summary.json")))
ck = sorted(glob.glob(os.path.join(s, "checkpoint_*.h5")))
print(f"SIGTERM: exit {rc}, {summ['message']}")
ok &= check(rc == 3 and summ["status"] == "interrupted" and len(ck) == 1, "SIGTERM: exit 3, status interrupted, a checkpoint")
ok &= check(mps(1, "-output_dir", s, "-end_time", 0.6, "-restart", ck[0]).returncode == 0, "the interrupted run continues")
ser = series(s)
ok &= check(0.6 <= ser["t"][-1] < 0.6 + 1e-3 and np.all(np.diff(ser["t"]) > 0), "series.csv complete, no duplicate or gap")

# killed (SIGKILL) after a checkpoint, before any snapshot: the checkpoint's row of series.csv is on disk
# (the restart checks for it), and the run continues from the checkpoint
k = fresh("rs_killed_ckpt")
p = subprocess.Popen([EXE] + BASE + ["-output_dir", k, "-end_time", "5", "-output_interval", "10", "-checkpoint_every", "0.02"],
                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
t0 = time.time()
while time.time() - t0 < 60 and not glob.glob(os.path.join(k, "checkpoint_*.h5")):
    time.sleep(0.05)
p.kill()
p.wait()
ck = sorted(glob.glob(os.path.join(k, "checkpoint_*.h5")))
with h5py.File(ck[-1], "r") as h:   # the newest: its row is the one the stdio buffer could still hold
    t_ck = float(h.attrs["state"][0])
end = t_ck + 0.05
ok &= check(mps(1, "-output_dir", k, "-end_time", end, "-restart", ck[-1]).returncode == 0,
            f"killed after a checkpoint (t = {t_ck:.4f} s): the run continues from it")
ser = series(k)
ok &= check(end <= ser["t"][-1] < end + 1e-3 and np.all(np.diff(ser["t"]) > 0), "its series.csv complete, no duplicate or gap")

# killed at any moment (SIGKILL, no chance to clean up): every snapshot the
# XDMF index names is complete and readable
k = fresh("rs_killed")
p = subprocess.Popen([EXE] + BASE + ["-output_dir", k, "-end_time", "5", "-output_interval", "0.002"],
                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
time.sleep(4)
p.kill()
p.wait()
xmf = open(os.path.join(k, "particles.xmf")).read()
named = sorted(set(re.findall(r"(snap_\d+\.h5):/position", xmf)))
readable = 0
for f in named:
    with h5py.File(os.path.join(k, f), "r") as h:
        readable += int(len(h["id"]) == len(h["position"]) > 0)
ok &= check(len(named) > 3 and readable == len(named), f"killed run: the {len(named)} snapshots the XDMF names are all readable")
sys.exit(0 if ok else 1)
