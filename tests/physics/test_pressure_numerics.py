"""Pressure of water at rest with the corrected gradient and the hydrostatic
free-surface value (gradient: corrected, surface_pressure: hydrostatic;
docs/pressure_bias.md), against standard MPS, in the hydrostatic tank at
l0 = 10 mm (0.3 m of water, 3 s, means over t >= 1 s):
- standard MPS reads high (bottom +1.8 %, mid-depth +3.4 %, measured) and
  noisy (0.12 rho g H step to step);
- the corrected pair is within 1 % of rho g (H - y) at both probes
  (measured: bottom +0.2 %, mid -0.3 % at 1 rank), with a tenth of the
  noise and a quieter tank; the same at 2 ranks (the surface values of the
  ghosts come through the halo) within 0.5 % of the 1-rank mean."""
import os, sys
from mpsrun import run, series, check

rg, H = 1000 * 9.81, 0.3
ok = True
res = {}
for name, ranks, opts in (("standard", 1, []),
                          ("corrected", 1, ["-gradient", "corrected", "-surface_pressure", "hydrostatic"]),
                          ("corrected_np2", 2, ["-gradient", "corrected", "-surface_pressure", "hydrostatic"])):
    out = os.path.abspath(f"phys_pressure_{name}")
    s = run("input/hydrostatic_2d.yaml", out, ranks, "-end_time", 3, "-output_interval", 3, *opts)
    ok &= check(s["status"] == "ok" and s["particles_lost"] == 0, f"{name}: run finished")
    ser = series(out)
    sel = ser["t"] >= 1.0
    r = {p: ser[f"{p}_p"][sel].mean() / (rg * (H - y)) - 1 for p, y in (("bottom", 0.005), ("mid", 0.15))}
    r["noise"] = ser["bottom_p"][sel].std() / (rg * (H - 0.005))
    r["ke"] = ser["fluid_kinetic"][sel].mean()
    res[name] = r
    print(f"{name}: bottom {100 * r['bottom']:+.2f} %, mid {100 * r['mid']:+.2f} %, noise {r['noise']:.4f}, "
          f"kinetic energy {r['ke']:.4f} J/m")
st, co, c2 = res["standard"], res["corrected"], res["corrected_np2"]
ok &= check(st["bottom"] > 0.01 and st["mid"] > 0.01, "standard MPS reads high at rest (the bias this option removes)")
for n, r in (("1 rank", co), ("2 ranks", c2)):
    ok &= check(abs(r["bottom"]) < 0.01 and abs(r["mid"]) < 0.01, f"corrected, {n}: bottom and mid-depth pressure within 1 %")
    ok &= check(r["noise"] < st["noise"] / 3 and r["ke"] < st["ke"] / 2, f"corrected, {n}: quieter than standard")
ok &= check(abs(c2["bottom"] - co["bottom"]) < 0.005, "corrected: 1 and 2 ranks agree within 0.5 %")
sys.exit(0 if ok else 1)
