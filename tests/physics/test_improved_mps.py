"""The improved-MPS options (issue 4) and the energy probes.
(a) energy probes: at t = 0 the fluid's mechanical energy is rho g A H / 2
    of the still column (exact on the lattice; series.csv keeps 8 digits)
    and its kinetic energy is 0.
(b) the symmetric (momentum-conserving) gradient quiets the hydrostatic
    tank: the bottom probe's standard deviation after settling drops below
    a third of the standard gradient's in the same scene (docs/improved_mps.md:
    0.006 against 0.118 rho g H at l0 = 10 mm), and the water is nearer rest.
(c) every option (hs, ecs and mixed sources, hl Laplacian, shifting) runs
    the dam break to the end, and the symmetric gradient with shifting gives
    the same front at 1 and 2 ranks (within 1e-3 l0). Shifting amplifies
    the solver's tolerance-level differences between partitions (at the
    default rtol 1e-8 the fronts part by 1.7 mm by 0.3 s; at 1e-13 they agree
    to 1e-8 m, as do those of the symmetric gradient alone; both together
    measured 1.8e-6 m = 2e-4 l0, rounding in another summation order), so this
    check solves to rtol 1e-13. The same rank count repeats bit for bit."""
import os, sys
import numpy as np
from mpsrun import run, series, check

ok = True
H, pH = 0.3, 1000 * 9.81 * 0.3
res = {}
for name, opts in (("standard", []), ("symmetric", ["-gradient", "symmetric"])):
    out = os.path.abspath(f"phys_improved_hydro_{name}")
    s = run("input/hydrostatic_2d.yaml", out, 2, "-end_time", 1.5, "-output_interval", 1.5, *opts)
    ser = series(out)
    ok &= check(s["status"] == "ok", f"hydrostatic, {name} gradient: run finished")
    sel = ser["t"] >= 0.75
    res[name] = (ser["bottom_p"][sel].std() / pH, ser["fluid_kinetic"][sel].mean())
    print(f"{name}: bottom probe std {res[name][0]:.4f} rho g H, kinetic energy {res[name][1]:.4f} J/m")
    if name == "standard":
        ok &= check(abs(ser["fluid_kinetic"][0]) == 0, "kinetic energy 0 at rest")
ok &= check(res["symmetric"][0] < res["standard"][0] / 3, f"symmetric gradient: pressure noise {res['symmetric'][0]:.4f} below a third of {res['standard'][0]:.4f}")
ok &= check(res["symmetric"][1] < res["standard"][1], "symmetric gradient: the tank nearer rest")

out = os.path.abspath("phys_improved_energy")
s = run("input/dam_break_2d.yaml", out, 1, "-spacing", 0.016, "-end_time", 0.01, "-output_interval", 0.01)
ser = series(out)
L, Hc = 0.144, 0.288  # the 0.146 x 0.292 column holds 9 x 18 particles of 16 mm
E0 = 1000 * 9.81 * L * Hc * Hc / 2
ok &= check(abs(ser["fluid_energy"][0] / E0 - 1) < 1e-7, f"energy probe at t = 0: {ser['fluid_energy'][0]:.6f} against rho g A H/2 = {E0:.6f} J/m")

for name, opts in (("hs", ["-source", "hs"]), ("ecs", ["-source", "ecs"]), ("hl", ["-laplacian", "hl"]), ("shift", ["-shifting", 0.05])):
    out = os.path.abspath(f"phys_improved_dam_{name}")
    s = run("input/dam_break_2d.yaml", out, 2, "-spacing", 0.008, "-end_time", 0.3, "-output_interval", 0.3, *opts)
    ok &= check(s["status"] == "ok" and s["particles_final"] == s["particles"], f"dam break with {name}: run finished, nothing lost")
fronts = {}
for np_ in (1, 2):
    out = os.path.abspath(f"phys_improved_ranks_np{np_}")
    s = run("input/dam_break_2d.yaml", out, np_, "-spacing", 0.008, "-end_time", 0.3, "-output_interval", 0.3, "-gradient", "symmetric", "-shifting", 0.05, "-ppe_ksp_rtol", 1e-13)
    fronts[np_] = series(out)["front_x"]
d = float(np.nanmax(np.abs(fronts[1] - fronts[2])))
ok &= check(d < 1e-3 * 0.008, f"symmetric gradient and shifting: 1 and 2 ranks agree ({d:.2e} m)")
sys.exit(0 if ok else 1)
