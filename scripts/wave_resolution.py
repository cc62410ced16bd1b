#!/usr/bin/env python3
"""The piston wave maker's incident wave height against the spacing and the
run time: the damping-zone tank of docs/bodies.md (c) (input/wave_tank_2d.yaml
shortened to 3.2 m, depth 0.3 m, H = 0.04 m asked through Biesel's transfer)
at T = 1.0 s (kh = 1.37) and 1.6 s (kh = 0.75), at l0 = 15, 10 and 7.5 mm (H/l0
= 2.7, 4 and 5.3; the water's edges, 3.0 x 0.3 m, lie on each lattice). The scene's
step bound (signal_speed 4: dt = courant l0 / 4 m/s) keeps l0/dt, and so the
water's stiffness, the same at every spacing. The analysis is bodies.md's:
first-harmonic heights of the volume gauges, incident height H_I from the pair
at 1.1 and 0.8 m from the paddle (Goda & Suzuki). Writes
docs/wave_resolution.md and docs/img/wave_resolution.png; every number comes
from the runs made here."""
import concurrent.futures as cf
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402
import validate_bodies as VB  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SPACINGS = (0.0075, 0.01, 0.015)
PERIODS = (1.0, 1.6)


def main():
    ap = M.study_parser(__doc__, "wave_resolution")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    plan = [(T, sp) for sp in ((0.02,) if args.quick else SPACINGS) for T in ((1.0,) if args.quick else PERIODS)]

    def one(r):
        T, sp = r
        out = os.path.join(args.workdir, f"wave_T{T:g}_{1000 * sp:g}mm")
        try:
            return r, out, M.run_mps(VB.WAVE, out, 1, VB.wave_opts(sp, T, "damping", args.quick), reuse=args.reuse)
        except Exception as e:  # keep going: the report says which run failed
            M.log(f"run {out} failed: {e}")
            return r, out, None

    with cf.ThreadPoolExecutor(max_workers=args.jobs) as ex:
        done = list(ex.map(one, plan))
    rows, pts, summ = [], {}, []
    for (T, sp), out, s in sorted(done, key=lambda d: (d[0][0], -d[0][1])):
        if s is None:
            rows.append([f"{T:g}", f"{1000 * sp:g}"] + ["n/a"] * 7 + ["failed"])
            continue
        summ.append(s)
        ok = s["status"] == "ok" and not args.quick
        a = VB.wave_analysis(out, T, "v") if ok else None
        err = a["HI"] / VB.WAVE_H - 1 if a else float("nan")
        if a:
            pts.setdefault(T, []).append((s["wall_time_s"], abs(err), sp))
        rows.append([f"{T:g}", f"{1000 * sp:g}", f"{VB.WAVE_H / sp:.1f}", s["particles"], s["steps"],
                     f"{a['HI']:.4f}" if a else "n/a", f"{100 * err:+.1f} %" if a else "n/a",
                     f"{a['KR']:.3f}" if a else "n/a",
                     " / ".join(f"{h:.4f}" for h in a["Hg"]) if a else "n/a",
                     f"{s['wall_time_s']:.0f}", s["status"]])
    mach = M.machine()
    L = ["# The wave maker's height against the spacing\n",
         f"Written by `scripts/wave_resolution` (`scripts/wave_resolution.py`); every number comes from the runs it "
         f"made. Machine: {mach['cpu']}, {mach['nproc']} cores; {mach['mpi']}; date {mach['date']}; repository "
         f"revision `{mach['git']}`. {M.revisions_note(summ)} Runs: {args.jobs} at a time, 1 rank each (the wall "
         "times include sharing the machine).\n",
         "The damping-zone tank of docs/bodies.md (c): `input/wave_tank_2d.yaml` shortened to 3.2 m (paddle face at "
         "x = 3.0 m, water 0.3 m deep, damping zone over the first 1.41 m), the piston's stroke from Biesel's "
         f"transfer for H = {VB.WAVE_H} m. Volume gauges at x = " + ", ".join(f"{x:g}" for x in VB.GAUGES) +
         " m; H_I from the pair at x = " + " and ".join(f"{VB.GAUGES[i]:g}" for i in VB.GAUGE_PAIR) +
         " m (Goda & Suzuki, first harmonics over whole periods from the time the absorber's reflection is steady "
         "there to the end). The step: the scene's `signal_speed: 4` bound, dt = 0.2 l0 / (4 m/s), so l0/dt is "
         "the same at every spacing. The issue's goal: H_I within 10 % of the target.\n",
         M.md_table(["T [s]", "l0 [mm]", "H/l0", "particles", "steps", "H_I [m]", "vs target", "K_R",
                     "first-harmonic H at x = " + " / ".join(f"{x:g}" for x in VB.GAUGES) + " m", "wall [s]", "status"],
                    rows) + "\n"]
    for T, p in sorted(pts.items()):
        within = [f"{1000 * sp:g} mm" for _, e, sp in sorted(p, key=lambda q: -q[2]) if e <= 0.1]
        L.append(f"T = {T:g} s: |H_I/H - 1| from {100 * min(q[1] for q in p):.1f} to {100 * max(q[1] for q in p):.1f} % "
                 f"over the spacings; within 10 % at " + (", ".join(within) if within else "none") + ".\n")
    if pts:
        fig, ax = plt.subplots(figsize=(6, 4))
        for T, p in sorted(pts.items()):
            p.sort()
            ax.loglog([q[0] for q in p], [100 * max(q[1], 1e-3) for q in p], "o-", label=f"T = {T:g} s")
            for w, e, sp in p:
                ax.annotate(f"{1000 * sp:g} mm", (w, 100 * max(e, 1e-3)), fontsize=8)
        ax.axhline(10, color="0.5", ls="--", lw=0.8)
        ax.set_xlabel("wall time [s] (1 rank)")
        ax.set_ylabel("|H_I / H - 1| [%]")
        ax.legend()
        fig.tight_layout()
        os.makedirs(os.path.join(args.docs, "img"), exist_ok=True)
        fig.savefig(os.path.join(args.docs, "img", "wave_resolution.png"), dpi=110)
        L.append("![error against wall time](img/wave_resolution.png)\n")
    M.write_doc(os.path.join(args.docs if not args.quick else args.workdir, "wave_resolution.md"), L)


if __name__ == "__main__":
    main()
