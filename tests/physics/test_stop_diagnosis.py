"""A run that cannot go on stops itself: a pressure solve that does not
converge, or a blow-up (speed above max_speed, particles collapsing onto each
other, a number-density spike), ends with a non-zero exit, status and cause
in summary.json, and the last state on disk; so does a particle leaving the
domain (no headroom above a tank whose walls the run-up overtops; the message
names the first particle lost, where it was and the face it crossed). The guards are set tight here so
that they trip on an ordinary dam break. A pressure field that oscillates from
particle to particle (pressure_noise_limit) stops a still tank. Fluid driven
through a solid body stops the run with a diagnosis that names the body,
unless the wall clamp puts it back."""
import json, os, re, shutil, subprocess, sys
from mpsrun import EXE, MPIEXEC, ROOT, check, run, series, snapshots
import numpy as np

ok = True
cases = (("ksp_diverged", ["-ppe_ksp_max_it", "1"], "did not converge"), ("blowup", ["-max_speed", "0.3"], "maximum speed"),
         ("blowup", ["-min_distance", "0.99"], "collapsing"), ("blowup", ["-max_density_ratio", "1.01"], "clustering"),
         # walls lower than the splash and no headroom: spray leaves the domain
         ("blowup", ["-walls_0_max", "0.584,0.3", "-headroom", "0", "-end_time", "0.6"], "left the domain"))
cases = [c + (2,) for c in cases] + [cases[-1] + (1,)]   # 2 ranks; the lost particle's diagnosis at 1 rank too
for k, (status, opts, why, nranks) in enumerate(cases):
    out = os.path.abspath(f"phys_stop_{k}")
    shutil.rmtree(out, ignore_errors=True)
    cmd = [MPIEXEC, "-n", str(nranks), EXE, "-scene", os.path.join(ROOT, "input/dam_break_2d.yaml"),
           "-output_dir", out, "-quiet", "-spacing", "0.008", "-end_time", "0.3"] + opts
    r = subprocess.run(cmd, capture_output=True, text=True)
    s = json.load(open(os.path.join(out, "summary.json")))
    print(f"{status}, {nranks} rank(s): exit {r.returncode}; {s['message']}")
    ok &= check(r.returncode == 2, f"{status}: exit status 2")
    ok &= check(s["status"] == status and "step" in s["message"] and why in s["message"], f"{status}: status, step and cause ({why}) in summary.json")
    last = list(snapshots(out))[-1]
    ok &= check(abs(last[0] - s["sim_time"]) < 1e-12 and len(last[1]["id"]) == s["particles_final"],
                f"{status}: last state written at t = {last[0]:.4g}")
    if why == "left the domain":   # the diagnosis names the first particle lost, where it was and the face it crossed
        m = re.search(r"first: id (\d+) at \(x, z\) = \(([-0-9.e+]+), ([-0-9.e+]+)\) m moving .* past ([xz]) ([<>]) ([-0-9.e+]+) m", s["message"])
        ok &= check(m is not None, "left the domain: the first particle's id, position and the face it crossed named")
        if m:
            pid, pos, ax, side, bound = int(m[1]), {"x": float(m[2]), "z": float(m[3])}, m[4], m[5], float(m[6])
            snaps = list(snapshots(out))
            ok &= check(pos[ax] < bound if side == "<" else pos[ax] > bound, f"left the domain: its {ax} = {pos[ax]:.4g} m is past {bound:.4g} m")
            ok &= check(pid in set(snaps[0][1]["id"]) and pid not in set(last[1]["id"]),
                        f"left the domain: particle {pid} was in the first snapshot and is not in the last")
    if k == 0:  # the dam break sets no pressure_noise_limit: the noise is neither measured nor written
        ok &= check("pressure_noise" not in s and "p_noise" not in series(out).dtype.names, "no limit: no noise column or summary entry")

# A still tank stepped far below what its spacing needs (dt 0.2 ms at l0 = 1 cm):
# the relaxed source's noise (~ (l0/dt)^2) makes the pressure oscillate from
# particle to particle; with a limit set the run stops as noisy. The same tank
# at its own step, or with the mixed source the diagnosis suggests, runs on.
for name, opts, status in (("small step", ["-dt_max", "2e-4"], "noisy"), ("own step", [], "ok"),
                           ("small step, mixed source", ["-dt_max", "2e-4", "-source", "mixed"], "ok")):
    out = os.path.abspath("phys_stop_noisy_" + name.replace(" ", "_").replace(",", ""))
    shutil.rmtree(out, ignore_errors=True)
    cmd = [MPIEXEC, "-n", "2", EXE, "-scene", os.path.join(ROOT, "input/hydrostatic_2d.yaml"),
           "-output_dir", out, "-quiet", "-end_time", "0.5", "-pressure_noise_limit", "3"] + opts
    r = subprocess.run(cmd, capture_output=True, text=True)
    s = json.load(open(os.path.join(out, "summary.json")))
    pn = s["pressure_noise"]
    print(f"hydrostatic, {name}: exit {r.returncode}, status {s['status']}, noise {pn['max_mean']:.3g} at t = {pn['t_max_mean']:.3g} s; {s['message']}")
    ok &= check(r.returncode == (2 if status == "noisy" else 0) and s["status"] == status, f"hydrostatic, {name}: status {status}")
    if status == "noisy":
        ok &= check("pressure noise" in s["message"] and "pressure_noise_limit" in s["message"] and pn["max_mean"] > 3, f"{name}: cause in summary.json")
        last = list(snapshots(out))[-1]
        ok &= check(abs(last[0] - s["sim_time"]) < 1e-12 and s["sim_time"] < 0.5, f"{name}: stopped early, last state written at t = {last[0]:.4g}")
    else:
        ok &= check(pn["max_mean"] < 1.5 and 0.5 * (1 - 1e-9) <= s["sim_time"] < 0.5 + 2e-3, f"hydrostatic, {name}: noise {pn['max_mean']:.3g} well below the limit to the end")
        # the tank holds its water up: after the first steps from rest little of the inner fluid is at zero pressure
        ser = series(out)
        late = ser["t"] > 0.1
        ok &= check(pn["zero_fraction_max_mean"] < 0.1 and np.all(ser["p_zero"][late] < 0.1) and np.all(ser["p_noise"][late] > 0),
                    f"hydrostatic, {name}: zero-pressure fraction {pn['zero_fraction_max_mean']:.3g} at most (0.02 s mean), "
                    f"{np.max(ser['p_zero'][late]):.3g} after 0.1 s")

# source_relaxation_dt: below the step it names the source's relaxation shrinks
# as dt, so the number-density error relaxes at a fixed rate per unit time. The
# same tank at a quarter of its own step (0.5 ms, measured without a stop):
# standard MPS's noise grows to 2.0 by t = 0.5 s, with the relaxation per unit
# time to 0.7 (measured), and the tank still holds its water up. At or above
# its step nothing changes: the tank's own step gives the series bit for bit.
noise, bottom = {}, {}
for name, opts in (("quarter step", []), ("quarter step, relaxation per time", ["-source_relaxation_dt", "2e-3"]),
                   ("own step, relaxation per time", ["-dt_max", "2e-3", "-source_relaxation_dt", "2e-3"])):
    out = os.path.abspath("phys_stop_relax_" + name.replace(" ", "_").replace(",", ""))
    s = run("input/hydrostatic_2d.yaml", out, 2, "-end_time", 0.5, "-pressure_noise_limit", 1e6, "-dt_max", 5e-4, *opts)  # fails on a non-zero exit
    ser = series(out)
    late = ser["t"] > 0.25
    noise[name] = s["pressure_noise"]["max_mean"]
    bottom[name] = ser["bottom_p"][late].mean() / (1000 * 9.81 * (0.3 - 0.005)) - 1
    print(f"hydrostatic, {name}: status {s['status']}, largest noise {noise[name]:.3g}, bottom pressure {100 * bottom[name]:+.2f} % (t > 0.25 s)")
    ok &= check(s["status"] == "ok", f"hydrostatic, {name}: runs to the end")
q, qr = noise["quarter step"], noise["quarter step, relaxation per time"]
ok &= check(qr < 0.5 * q, f"quarter step: the relaxation per unit time halves the noise at least ({qr:.3g} against {q:.3g})")
ok &= check(abs(bottom["quarter step, relaxation per time"]) < 0.05, "quarter step, relaxation per time: bottom pressure within 5 % of hydrostatic")
with open(os.path.join("phys_stop_noisy_own_step", "series.csv")) as a, open(os.path.join("phys_stop_relax_own_step_relaxation_per_time", "series.csv")) as b:
    ok &= check(a.read() == b.read(), "own step: source_relaxation_dt at the step changes nothing (series.csv identical)")

# A fixed plate three particles thick (0.048 m at l0 = 16 mm) with one wall
# layer and no dummy layer, so its middle row is empty, in the path of the
# impact scene's surge: water goes into it. The leak check stops the run and
# names the body; with the clamp on, the same run ends with every particle out.
# When the first particle gets through depends on the order of the sums: at
# 0.41-0.67 s over rank counts, partitions and plate widths, so 1 s of surge.
plate = ["-spacing", "0.016", "-end_time", "1.0", "-bodies_0_name", "plate", "-bodies_0_type", "box", "-bodies_0_min", "0.40,0",
         "-bodies_0_max", "0.448,0.3", "-bodies_0_fix", "x,z,roll", "-bodies_0_density", "1000", "-bodies_0_dummy_layers", "0"]
for clamp in ("off", "on"):
    out = os.path.abspath("phys_stop_body_leak_" + clamp)
    shutil.rmtree(out, ignore_errors=True)
    cmd = [MPIEXEC, "-n", "2", EXE, "-scene", os.path.join(ROOT, "input/stress/impact_2d.yaml"), "-output_dir", out, "-quiet",
           "-wall_clamp", clamp] + plate
    r = subprocess.run(cmd, capture_output=True, text=True)
    s = json.load(open(os.path.join(out, "summary.json")))
    print(f"plate, wall_clamp {clamp}: exit {r.returncode}, status {s['status']}, clamps {s['wall_clamps']}; {s['message']}")
    if clamp == "off":
        ok &= check(r.returncode == 2 and s["status"] == "blowup" and "went through body 'plate'" in s["message"], "plate: the leak stops the run and names the body")
    else:
        ok &= check(r.returncode == 0 and s["status"] == "ok" and s["wall_clamps"] > 0 and s["particles_final"] == s["particles"],
                    "plate, clamp on: runs to the end, fluid put back")
sys.exit(0 if ok else 1)
