#!/usr/bin/env python3
"""The ghost layer's slack on 2 ranks: while a GAMG set-up is kept, a
particle may stray up to halo_slack cells outside its rank's cells before it
migrates, and the ghosts are 1 + halo_slack cells deep. A thinner layer
means fewer ghosts (halo time and memory) but more migrations, and every
migration costs a new set-up. Runs the strong-scaling cases of
scripts/scaling (2D tank at 5 mm, 3D hull at 20 mm) on 2 ranks for several
slacks, plus each on 1 rank as the reference of the series, and writes
docs/halo_slack.md."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402

SLACKS = [1.0, 0.5, 0.25, 0.0]


def cases(quick):
    return [("tank_2d", "input/wave_tank_2d.yaml", {"spacing": 0.01 if quick else 0.005,
                                                     "end_time": 0.01 if quick else 0.1, "output_interval": 1.0}),
            ("hull_3d", "input/hull_3d_waves.yaml", {"spacing": 0.04 if quick else 0.02,
                                                     "end_time": 0.01 if quick else 0.08, "output_interval": 1.0})]


def series_gap(a, b):
    """Largest difference of the last series row's columns over the 1-rank run's largest magnitude."""
    ka = [k for k in a if k not in ("t", "dt", "step", "ksp_its", "ksp_residual", "wall_s")]
    scale = max(max(abs(a[k][-1]) for k in ka), 1e-30)
    return max(abs(a[k][-1] - b[k][-1]) for k in ka if k in b) / scale


def main():
    args = M.study_parser(__doc__, "halo_slack").parse_args()
    if args.quick:
        args.workdir += "_quick"
        args.docs = args.workdir
    os.makedirs(args.docs, exist_ok=True)
    mach = M.machine()
    rows, runs, notes = [], [], []
    for name, scene, opts in cases(args.quick):
        one = M.run_mps(scene, os.path.join(args.workdir, f"{name}_np1"), 1, opts, reuse=args.reuse)
        runs.append({"key": f"{name}_np1", "s": one})
        ser1 = M.read_series(os.path.join(args.workdir, f"{name}_np1"))
        mine = []
        for slack in SLACKS:
            key = f"{name}_np2_slack{slack:g}"
            out = os.path.join(args.workdir, key)
            if not args.reuse:
                M.wait_quiet(120)
            s = M.run_mps(scene, out, 2, dict(opts, halo_slack=slack), reuse=args.reuse)
            runs.append({"key": key, "s": s})
            par, n = s.get("parallel", {}), max(1, s["steps"])
            mine.append((slack, s["wall_time_s"] / n, par.get("ghosts_per_rank_mean", np.nan), s.get("ppe_setups", 0),
                         s["phases_s"]["halo_migration"] / n))
            rows.append([name, f"{slack:g}", s["particles"], s["steps"], M.fmt(par.get("ghosts_per_rank_mean", np.nan), ".0f"),
                         s.get("ppe_setups", "?"), M.fmt(s["mean_ksp_its"], ".1f"),
                         M.fmt(1e3 * s["wall_time_s"] / n, ".1f"), M.fmt(1e3 * s["phases_s"]["halo_migration"] / n, ".1f"),
                         M.fmt(1e3 * s["phases_s"]["ppe_solve"] / n, ".1f"),
                         M.fmt((s["peak_rss_bytes"] - s["baseline_rss_bytes"]) / 1024 / s["particles"], ".2f"),
                         M.fmt(one["wall_time_s"] / (2 * s["wall_time_s"]) * s["steps"] / max(1, one["steps"]), ".2f"),
                         M.fmt(series_gap(ser1, M.read_series(out)), ".1e"), M.fmt(s.get("_other_cores", np.nan), ".2f"),
                         s["status"] + ("" if s["particles_final"] == s["particles"] else " (lost particles)")])
        fast = min(mine, key=lambda m: m[1])
        d = {m[0]: m for m in mine}
        notes.append(f"* {name}: from slack 1 to 0 the ghosts per rank go {d[1.0][2]:.0f} → {d[0.0][2]:.0f} "
                     f"({100 * (d[0.0][2] / d[1.0][2] - 1):+.0f} %), the set-ups {d[1.0][3]} → {d[0.0][3]}, the halo phase "
                     f"{1e3 * d[1.0][4]:.1f} → {1e3 * d[0.0][4]:.1f} ms/step; the fastest step is at slack {fast[0]:g} "
                     f"({1e3 * fast[1]:.1f} ms against {1e3 * d[1.0][1]:.1f} at the default 1; one run each, so "
                     "differences of a few per cent are the machine's noise).")
    L = ["# Ghost layer slack on 2 ranks\n",
         f"Written by `scripts/halo_slack`; every number comes from the runs it made. Machine: {mach['cpu']}, "
         f"{mach['nproc']} cores, {mach['mpi']}, {mach['date']}, solver `{runs[0]['s'].get('git_revision', '?')}`.\n",
         "While a GAMG set-up is kept (`ppe_reuse` > 0, more than one rank), migration is lazy: a particle stays on "
         "its rank while it lies within `halo_slack` cell sizes (the largest influence radius) of the rank's cells, "
         "so that the pressure system keeps its rows, and ghosts are the particles nearer than 1 + `halo_slack` cell "
         "sizes to another rank's cells (distances to the cells' boxes). Every stray that goes further migrates, and "
         "a migration means a new set-up on the next step. Same cases as docs/scaling.md's strong scaling.\n",
         "*ghosts/rank*: time mean of each rank's ghosts; *set-ups*: GAMG set-ups in the run; *efficiency*: "
         "t1/(2 t2) per step against the 1-rank run; *series gap*: the last row of series.csv (probes, bodies) "
         "against the 1-rank run, largest difference over the largest magnitude; *other jobs*: cores other jobs "
         "used meanwhile (timings are pessimistic when well above 0).\n",
         M.md_table(["case", "halo_slack", "particles", "steps", "ghosts/rank", "set-ups", "KSP its", "ms/step",
                     "halo ms/step", "solve ms/step", "memory [KiB/particle]", "efficiency", "series gap",
                     "other jobs [cores]", "status"], rows) + "\n",
         "\n".join(notes) + "\n",
         "## Runs\n", M.runs_table(runs)]
    M.write_doc(os.path.join(args.docs, "halo_slack.md"), L)
    return 0 if all(r["s"]["status"] == "ok" for r in runs) else 1


if __name__ == "__main__":
    sys.exit(main())
