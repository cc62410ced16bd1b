#!/usr/bin/env python3
"""Archimedes in 3D against the spacing and the run time: the box of
input/floating_box_3d.yaml (0.2 x 0.2 x 0.1 m, density 500 kg/m^3, analytic
draft m / (rho A) = 0.05 m) at l0 = 20, 12.5 and 10 mm (the draft 2.5, 4 and 5
spacings; the water's and the box's edges lie on each lattice). Two runs per
spacing: the box free (the scene as it is, released at its analytic draft)
and held there (x, y, z and rotation fixed). Four stations near the tank's
corners each carry a volume gauge (the water's volume over the bed under a
window: the particles' count, which is conserved) and a highest-particle
gauge (the top fluid particle's top, l0/2 above its centre: the surface the
water actually stands at; the 3D water's lattice settles closer, so it stands
below the 0.2 m it was filled to). Per run, time means over the window after
the release's first transient:

- free: the draft below the nominal 0.2 m, 0.05 - (z - 0.2), and below the
  surface level, level - (z - 0.05), each against 0.05 m;
- held: the vertical fluid force against the weight m g, and against the
  hydrostatic force of the surface level, rho g A (level - keel).

Issue 5's goal: the draft within 2 %. Writes docs/archimedes_3d.md and
docs/img/archimedes_3d.png; every number comes from the runs made here."""
import concurrent.futures as cf
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402

SCENE = "input/floating_box_3d.yaml"
RHO, G = 1000.0, 9.81
AREA, DRAFT, LEVEL0, Z0 = 0.04, 0.05, 0.2, 0.2   # water plane area, analytic draft, fill level, box centre
WEIGHT = 500 * 0.2 * 0.2 * 0.1 * G
GAUGES = ((0.1, 0.1), (0.5, 0.1), (0.1, 0.5), (0.5, 0.5))
RUNS = {0.02: (2.0, 0.5), 0.0125: (1.5, 0.5), 0.01: (1.2, 0.4)}   # spacing: (end time, window start) [s]
VARIANTS = ("free", "held")


def options(sp, end, variant, quick):
    o = {"spacing": sp, "end_time": 0.1 if quick else end, "output_interval": 0.5}
    if variant == "held":
        o["bodies_0_fix"] = "x,y,z,rotation"
    for i, (x, y) in enumerate(GAUGES):
        o.update({f"probes_{i + 1}_name": f"v{i + 1}", f"probes_{i + 1}_type": "gauge",
                  f"probes_{i + 1}_at": f"{x:g},{y:g}", f"probes_{i + 1}_width": 0.04})
        j = i + 1 + len(GAUGES)
        o.update({f"probes_{j}_name": f"s{i + 1}", f"probes_{j}_type": "gauge", f"probes_{j}_at": f"{x:g},{y:g}"})
    return o


def measure(out, variant, t0):
    ser = M.read_series(out)
    t = ser["t"]
    m = t >= t0
    volume = float(np.mean([ser[f"v{i + 1}_eta"][m].mean() for i in range(len(GAUGES))]))
    level = float(np.mean([ser[f"s{i + 1}_eta"][m].mean() for i in range(len(GAUGES))]))
    r = dict(volume=volume, level=level, t0=t0, t1=float(t[-1]))
    if variant == "free":
        z = ser["box_z"][m]
        r.update(nominal=(DRAFT - (z.mean() - Z0)) / DRAFT - 1, against_level=(level - (z.mean() - DRAFT)) / DRAFT - 1,
                 spread=float(z.std()))
    else:
        fz = ser["box_fz"][m]
        r.update(nominal=fz.mean() / WEIGHT - 1, against_level=fz.mean() / (RHO * G * AREA * (level - (Z0 - DRAFT))) - 1,
                 spread=float(fz.std() / WEIGHT))
    return r


def main():
    ap = M.study_parser(__doc__, "archimedes_3d")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    plan = [(sp, v) for sp in ((0.02,) if args.quick else sorted(RUNS)) for v in VARIANTS]   # dearest first

    def one(r):
        sp, v = r
        out = os.path.join(args.workdir, f"{v}_{1000 * sp:g}mm")
        try:
            return r, out, M.run_mps(SCENE, out, 1, options(sp, RUNS[sp][0], v, args.quick), reuse=args.reuse)
        except Exception as e:  # keep going: the report says which run failed
            M.log(f"run {out} failed: {e}")
            return r, out, None

    with cf.ThreadPoolExecutor(max_workers=args.jobs) as ex:
        done = list(ex.map(one, plan))
    rows, pts, summ = [], {}, []
    for (sp, v), out, s in sorted(done, key=lambda d: (d[0][1], -d[0][0])):
        if s is None:
            rows.append([v, f"{1000 * sp:g}"] + ["n/a"] * 10 + ["failed"])
            continue
        summ.append(s)
        t0 = 0.05 if args.quick else RUNS[sp][1]
        a = measure(out, v, t0) if s["status"] == "ok" else None
        if a and not args.quick:
            pts.setdefault(v, []).append((s["wall_time_s"], abs(a["nominal"]), abs(a["against_level"]), sp))
        rows.append([v, f"{1000 * sp:g}", f"{DRAFT / sp:.1f}", s["particles"], s["steps"],
                     f"[{a['t0']:g}, {a['t1']:.2f}]" if a else "n/a",
                     f"{1000 * (a['volume'] - LEVEL0):+.2f}" if a else "n/a",
                     f"{1000 * (a['level'] - LEVEL0):+.2f}" if a else "n/a",
                     f"{100 * a['nominal']:+.2f} %" if a else "n/a",
                     f"{100 * a['against_level']:+.2f} %" if a else "n/a",
                     (f"{1000 * a['spread']:.2f} mm" if v == "free" else f"{a['spread']:.3f} W") if a else "n/a",
                     f"{s['wall_time_s']:.0f}", s["status"]])
    mach = M.machine()
    L = ["# Archimedes in 3D: the floating box against the spacing\n",
         f"Written by `scripts/archimedes_3d` (`scripts/archimedes_3d.py`); every number comes from the runs it made. "
         f"Machine: {mach['cpu']}, {mach['nproc']} cores; {mach['mpi']}; date {mach['date']}; repository revision "
         f"`{mach['git']}`. {M.revisions_note(summ)} Runs: {args.jobs} at a time, 1 rank each (the wall times "
         "include sharing the machine).\n",
         "`input/floating_box_3d.yaml` as it is (standard MPS numerics, no damping zone, 0.6 x 0.6 m tank, water "
         "0.2 m deep), the box released at rest at its analytic draft d = 0.05 m (*free*, all six degrees of "
         "freedom) or held there (*held*). Four stations at "
         + ", ".join(f"({x:g}, {y:g})" for x, y in GAUGES) + " m, relative to the 0.2 m filled: *volume level*, "
         "the mean of their volume gauges (window half-width 0.04 m, over the bed the wall particles mark), which "
         "counts particles and so holds the filled level unless water moves across the tank; *surface level*, the "
         "mean of their highest-particle gauges (the top particle's top), where the water actually stands. Until "
         "session 22 the volume gauges took the lowest fluid particle for the bed, and the first row's settling "
         "towards the bed made them read 1-4 mm low: the earlier doc's 'measured level'. Time means over the "
         "window. *free*: the draft below the nominal level, 0.05 - (z - 0.2), and below the surface level, "
         "level - (z - 0.05), against 0.05 m; spread: the standard deviation of the box's height. *held*: the "
         "vertical fluid force against the weight m g (nominal) and against rho g A (surface level - keel); "
         "spread: the force's standard deviation. The issue's goal: the draft within 2 %.\n",
         M.md_table(["box", "l0 [mm]", "d/l0", "particles", "steps", "window [s]", "volume level - 0.2 m [mm]",
                     "surface level - 0.2 m [mm]", "vs nominal", "vs surface level", "spread", "wall [s]", "status"],
                    rows) + "\n"]
    for v, p in sorted(pts.items()):
        for what, j in (("against the nominal level", 1), ("against the surface level", 2)):
            within = [f"{1000 * q[3]:g} mm" for q in sorted(p, key=lambda q: -q[3]) if q[j] <= 0.02]
            L.append(f"{v} box, {what}: |error| from {100 * min(q[j] for q in p):.2f} to {100 * max(q[j] for q in p):.2f} %"
                     " over the spacings; within 2 % at " + (", ".join(within) if within else "none") + ".\n")
    if pts:
        M.error_plot(os.path.join(args.docs, "img", "archimedes_3d.png"), pts, ("vs nominal", "vs surface level"), 2,
                     "|error| [%]")
        L.append("![error against wall time](img/archimedes_3d.png)\n")
    M.write_doc(os.path.join(args.docs if not args.quick else args.workdir, "archimedes_3d.md"), L)


if __name__ == "__main__":
    main()
