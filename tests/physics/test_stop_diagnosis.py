"""A run that cannot go on stops itself: a pressure solve that does not
converge, or a blow-up (speed above max_speed, particles collapsing onto each
other, a number-density spike), ends with a non-zero exit, status and cause
in summary.json, and the last state on disk; so does a particle leaving the
domain (no headroom above a tank whose walls the run-up overtops). The guards are set tight here so
that they trip on an ordinary dam break."""
import json, os, shutil, subprocess, sys
from mpsrun import EXE, MPIEXEC, ROOT, snapshots, check

ok = True
cases = (("ksp_diverged", ["-ppe_ksp_max_it", "1"], "did not converge"), ("blowup", ["-max_speed", "0.3"], "maximum speed"),
         ("blowup", ["-min_distance", "0.99"], "collapsing"), ("blowup", ["-max_density_ratio", "1.01"], "clustering"),
         # walls lower than the splash and no headroom: spray leaves the domain
         ("blowup", ["-walls_0_max", "0.584,0.3", "-headroom", "0", "-end_time", "0.6"], "left the domain"))
for k, (status, opts, why) in enumerate(cases):
    out = os.path.abspath(f"phys_stop_{k}")
    shutil.rmtree(out, ignore_errors=True)
    cmd = [MPIEXEC, "-n", "2", EXE, "-scene", os.path.join(ROOT, "input/dam_break_2d.yaml"),
           "-output_dir", out, "-quiet", "-spacing", "0.008", "-end_time", "0.3"] + opts
    r = subprocess.run(cmd, capture_output=True, text=True)
    s = json.load(open(os.path.join(out, "summary.json")))
    print(f"{status}: exit {r.returncode}; {s['message']}")
    ok &= check(r.returncode == 2, f"{status}: exit status 2")
    ok &= check(s["status"] == status and "step" in s["message"] and why in s["message"], f"{status}: status, step and cause ({why}) in summary.json")
    last = list(snapshots(out))[-1]
    ok &= check(abs(last[0] - s["sim_time"]) < 1e-12 and len(last[1]["id"]) == s["particles_final"],
                f"{status}: last state written at t = {last[0]:.4g}")
sys.exit(0 if ok else 1)
