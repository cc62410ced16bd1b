#!/usr/bin/env python3
"""Benchmark of mpsfloat: the 2D dam break at about 5k, 20k and 80k
particles on 1 and 2 ranks, against the cost floor of one CG+GAMG pressure
solve on a perfect lattice with the same number of unknowns
(build/mps_ppe_floor), plus GAMG against hypre (BoomerAMG) at 20k, the
solver before it kept GAMG set-ups (ppe_reuse 0, aggressive coarsening) at 80k and,
given --before-build, another build (an earlier revision) at 80k; then one
size beyond the targets' (320k, run once) to see whether the cost per
particle-step levels off once the matrix is out of cache. Writes
DOCS/benchmarks.md and DOCS/img/bench_*.png. With --dim 3 the same for the 3D
dam break (input/dam_break_3d.yaml) at about 12k, 45k and 117k particles
against a cubic lattice's floor, into DOCS/benchmarks_3d.md. Every number in
the report comes from the runs made by this script."""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Per dimension: the case, its description and the doc it goes to.
CASES = {2: {"scene": "input/dam_break_2d.yaml", "what": "K&O 1996 dam break, inviscid, collision on",
             "doc": "benchmarks.md", "img": "bench_cost.png", "lattice": "√N × √N (square)"},
         3: {"scene": "input/dam_break_3d.yaml", "what": "the K&O column extruded over a 0.1 m span, 2 wall "
             "and 2 dummy layers, inviscid, collision on", "doc": "benchmarks_3d.md", "img": "bench_cost_3d.png",
             "lattice": "∛N × ∛N × ∛N (cubic, `-dim 3`)"}}
PHASES = ["neighbour_search", "halo_migration", "ppe_assembly", "ppe_solve", "output", "other"]
KIB = 1024.0
# Variants of the default (GAMG, set-up kept for up to ppe_reuse steps): name -> options, floor PC
# "gamg-before": the solver as it was before it kept set-ups (a new one every step, aggressive coarsening)
# "build-before": the default options with the executable of --before-build
VARIANTS = {"hypre": ({"ppe_pc_type": "hypre"}, "hypre"),
            "gamg-before": ({"ppe_reuse": 0, "ppe_pc_gamg_aggressive_coarsening": 1}, "gamg"),
            "build-before": ({}, "gamg")}

# Targets (reported against, not tuned to).
T_FLOOR = 2.0    # whole step within 2x the floor solve at the mid case, one rank (core issue)
T_FLOOR_LARGE = 1.5   # whole step within 1.5x the floor solve at the large case, one rank (scale-up issue)
T_SCALE = 1.3    # us/particle-step of the large case within 1.3x the small case
T_EFF = 0.80     # 2-rank parallel efficiency of the large case
T_MEM = {2: 1.0, 3: 4.0}      # KiB per particle


def fluid_wall_count(outdir):
    """Fluid and wall particles at t = 0 (from snap_00000.h5)."""
    d = M.read_snapshot(M.snapshots(outdir)[0], ("kind",))
    k = d["kind"]
    return int(np.sum(k == 0)), int(np.sum(k == 1))


def floor_once(args, ranks, n, pc, rep, variant):
    """One floor measurement (10 solves, minimum), cached under WORKDIR for --reuse (one file per case's
    variant: the variants that share a preconditioner measure their own floor)."""
    extra = (["-ppe_pc_type", "hypre"] if pc == "hypre" else []) + (["-dim", "3"] if args.dim == 3 else [])
    cache = os.path.join(args.workdir, f"floor{'_3d' if args.dim == 3 else ''}_n{n}_np{ranks}_{pc}" + (f"_{variant}" if variant != pc else "") + f"_r{rep}.json")
    if args.reuse and os.path.exists(cache):
        with open(cache) as f:
            old = json.load(f)
        if "spmv_ns_per_nonzero" in old:
            M.log(f"reusing {cache}")
            return old
    r = M.run_floor(ranks, n, extra, repeat=10)
    with open(cache, "w") as f:
        json.dump(r, f)
    return r


def run_once(args, label, spacing, ranks, pc, rep):
    """One run of a case, then one floor measurement at the same rank count and preconditioner
    (so that both see the same machine state)."""
    tag = f"{label}_np{ranks}" + (f"_{pc}" if pc else "")
    out = os.path.join(args.workdir, f"{tag}_r{rep}")
    opts = {"spacing": spacing, "end_time": args.end_time, "dt_max": args.dt_max, "output_interval": 100.0}
    if pc:
        opts.update(VARIANTS[pc][0])
    if args.max_wait > 0 and not (args.reuse and os.path.exists(os.path.join(out, "summary.json"))):
        M.wait_quiet(args.max_wait)
    binary = os.path.join(args.before_build, "mpsfloat") if pc == "build-before" else None
    s = M.run_mps(args.scene, out, ranks, opts, reuse=args.reuse, logfile=out + ".log", binary=binary)
    s["_dir"] = out
    if s["status"] != "ok":
        M.log(f"warning: {tag} ended with status {s['status']}: {s.get('message')}")
    s["_fluid"], s["_wall"] = fluid_wall_count(out)
    s["_label"], s["_ranks"], s["_pc"], s["_spacing"] = label, ranks, pc or "gamg", spacing
    return s, floor_once(args, ranks, s["_fluid"] + s["_wall"], VARIANTS[pc][1] if pc else "gamg", rep, pc or "gamg")


def best_of(runs):
    """The fastest run and the fastest floor measurement, with every run's numbers kept."""
    best = dict(min((r for r, _ in runs), key=lambda r: r["wall_time_s"]))
    best["_all_walls"] = [r["wall_time_s"] for r, _ in runs]
    best["_all_other"] = [r.get("_other_cores", np.nan) for r, _ in runs]
    fl = dict(min((f for _, f in runs), key=lambda f: f["seconds"]))
    fl["_all_seconds"] = [f["seconds"] for _, f in runs]
    return best, fl


def ppe_unknowns(args, label, spacing):
    """PPE unknowns of the solver's first two steps (largest operator in -ppe_ksp_view)."""
    import re
    out = os.path.join(args.workdir, f"unknowns_{label}")
    log = out + ".log"
    M.run_mps(args.scene, out, 1, {"spacing": spacing, "end_time": 2 * args.dt_max, "dt_max": args.dt_max,
                              "output_interval": 100.0, "ppe_ksp_view": None},
              reuse=args.reuse and os.path.exists(log), logfile=log)
    if not os.path.exists(log):
        return None
    with open(log) as f:
        rows = [int(m) for m in re.findall(r"rows=(\d+)", f.read())]
    return max(rows) if rows else None


def derive(s, floor):
    """Per-case metrics; floor: mps_ppe_floor result at the same rank count."""
    w, n, st = s["wall_time_s"], s["particles"], max(1, s["steps"])
    ph = s["phases_s"]
    d = {
        "share": {k: ph.get(k, 0.0) / w if w > 0 else np.nan for k in PHASES},
        "step_s": w / st,
        "ppe_step_s": (ph["ppe_assembly"] + ph["ppe_solve"]) / st,
        "solve_step_s": ph["ppe_solve"] / st,
        "mem_b": (s["peak_rss_bytes"] - s["baseline_rss_bytes"]) / n,
        "peak_b": s["peak_rss_bytes"] / n,
        "floor_s": floor["seconds"] if floor else np.nan,
        "floor_its": floor["its"] if floor else np.nan,
    }
    d["r_ppe"] = d["ppe_step_s"] / d["floor_s"]
    d["r_step"] = d["step_s"] / d["floor_s"]
    d["r_solve"] = d["solve_step_s"] / d["floor_s"]
    s["_d"] = d
    return d


def plot(cases, hyp, floors, path):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(13.5, 4.8))
    for r, mk, col in ((1, "o", "C0"), (2, "s", "C1")):
        cs = [c for c in cases if c["_ranks"] == r]
        rr = f"{r} rank{'s' if r > 1 else ''}"
        a1.loglog([c["particles"] for c in cs], [c["us_per_particle_step"] for c in cs], mk + "-", color=col,
                  label=f"mpsfloat, GAMG, {rr}: whole step")
        a1.loglog([c["particles"] for c in cs], [1e6 * c["_d"]["floor_s"] / c["particles"] for c in cs],
                  mk + ":", color=col, mfc="none", label=f"floor solve / particles, {rr}")
    for c in hyp:
        mk = {"hypre": "^v", "gamg-before": "Dd", "build-before": "Xx"}[c["_pc"]][c["_ranks"] - 1]
        a1.loglog([c["particles"]], [c["us_per_particle_step"]], mk, color="C0" if c["_ranks"] == 1 else "C1", mec="k",
                  label=f"mpsfloat, {c['_pc']}, {c['_ranks']} rank{'s' if c['_ranks'] > 1 else ''}")
    a1.set_xlabel("particles")
    a1.set_ylabel("µs per particle-step (wall)")
    a1.grid(alpha=0.3, which="both")
    a1.legend(fontsize=7)
    a1.set_title("cost per particle-step")
    allc = cases + hyp
    names = [f"{c['_label']}\n{c['_ranks']}r {c['_pc']}" for c in allc]
    bottom = np.zeros(len(allc))
    for k in PHASES:
        v = np.array([100 * c["_d"]["share"][k] for c in allc])
        a2.bar(names, v, bottom=bottom, label=k)
        bottom += v
    a2.plot(names, [100 * c["_d"]["floor_s"] / c["_d"]["step_s"] for c in allc], "k_", ms=22, mew=2,
            label="floor solve / whole step")
    a2.set_ylabel("% of wall time (phases: max over ranks)")
    a2.tick_params(axis="x", labelsize=7)
    a2.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    a2.set_title("phase shares")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _per_pps(c, k):
    return 1e6 * c["phases_s"].get(k, 0.0) / (c["particles"] * max(1, c["steps"]))


def growth_note(cs, cl, q):
    """Which phases make the µs/particle-step grow from case cs to case cl."""
    ratio = cl["us_per_particle_step"] / cs["us_per_particle_step"]
    d = {k: _per_pps(cl, k) - _per_pps(cs, k) for k in PHASES}
    top = max(d, key=d.get)
    tot = cl["us_per_particle_step"] - cs["us_per_particle_step"]
    if tot <= 0:
        return "No growth."
    return (f"Of the +{tot:.2f} µs, {top} contributes {d[top]:+.2f} µs"
            + (f" (the floor itself grows {q:.2f}×, so most of the growth is the solver's GAMG cost per unknown)."
               if ratio <= 1.1 * q else f"; the whole step grows more than the floor solve ({q:.2f}×)."))


def phase_eff(c1, c2):
    out = []
    for k in ("ppe_solve", "ppe_assembly", "neighbour_search", "halo_migration"):
        a, b = _per_pps(c1, k), _per_pps(c2, k)
        if b > 0:
            out.append(f"{k} {100 * a / (2 * b):.0f} %")
    return ", ".join(out)


def memory_fit(cases, ranks):
    """Least-squares (peak - baseline) = a + b * particles over the GAMG sizes."""
    cs = [c for c in cases if c["_ranks"] == ranks]
    if len(cs) < 2:
        return None
    n = np.array([c["particles"] for c in cs], float)
    m = np.array([c["peak_rss_bytes"] - c["baseline_rss_bytes"] for c in cs], float)
    b, a = np.polyfit(n, m, 1)
    return a, b


def growth_by_size(P, by, floors, every, title):
    """Cost per particle-step from each size to the next (each about 4x the particles), against the
    floor's cost per unknown and one bare A x per nonzero: does the growth level off beyond the caches?"""
    F = M.fmt
    P(f"\n### {title}\n")
    P("From each size to the next. If the cost per particle-step grows only because the data outgrow the "
      "caches, the growth should stop once they are far out of them; if it grows with the solver's iterations "
      "or with GAMG's work per unknown, it goes on.\n")
    rows, said = [], []
    for r in (1, 2):
        steps = []
        for a, b in zip(every, every[1:]):
            if (a, r) not in by or (b, r) not in by:
                continue
            ca, cb = by[(a, r)], by[(b, r)]
            steps.append(f"{cb['us_per_particle_step'] / ca['us_per_particle_step']:.2f}× ({a} → {b})")
            fa, fb = floors[(a, r, "gamg")], floors[(b, r, "gamg")]
            sp = (F(fb["spmv_ns_per_nonzero"] / fa["spmv_ns_per_nonzero"], ".2f") + "×"
                  if "spmv_ns_per_nonzero" in fa and "spmv_ns_per_nonzero" in fb else "n/a")
            nza, nzb = (c.get("ppe_nonzeros", 0) / c["particles"] for c in (ca, cb))
            pernz = (F((cb["us_per_particle_step"] / nzb) / (ca["us_per_particle_step"] / nza), ".2f") + "×"
                     if nza > 0 and nzb > 0 else "n/a")
            rows.append([r, f"{a} → {b}", f"{ca['particles']} → {cb['particles']}",
                         f"{ca['us_per_particle_step']:.2f} → {cb['us_per_particle_step']:.2f}",
                         F(cb["us_per_particle_step"] / ca["us_per_particle_step"], ".2f") + "×",
                         f"{nza:.1f} → {nzb:.1f}" if nza > 0 and nzb > 0 else "n/a", pernz,
                         f"{ca['mean_ksp_its']:.1f} → {cb['mean_ksp_its']:.1f}",
                         F((fb["seconds"] / fb["unknowns"]) / (fa["seconds"] / fa["unknowns"]), ".2f") + "×",
                         f"{fa['its']} → {fb['its']}", sp,
                         f"{ca['_d']['mem_b'] / KIB:.2f} → {cb['_d']['mem_b'] / KIB:.2f}"])
        if steps:
            said.append(f"{r} rank{'s' if r > 1 else ''}: " + ", then ".join(steps))
    P(M.md_table(["ranks", "sizes", "particles", "µs/particle-step", "growth", "PPE nonzeros per particle",
                  "growth per nonzero", "mean KSP its", "floor solve per unknown", "floor its", "A x per nonzero",
                  "memory [KiB/particle]"], rows))
    P("\nThe cost per particle-step grows " + "; ".join(said) + ".\n")
    P("*PPE nonzeros per particle* is the last pressure matrix's nonzeros (summary.json `ppe_nonzeros`) over all "
      "particles: wall and dummy particles, a larger share of a small tank, have short rows or none, so the "
      "pressure system per particle grows with the size of the tank; *growth per nonzero* divides it out of "
      "the cost per particle-step.\n")


def before_after(P, before, by, label):
    """Table and speed-up of `before` runs against the default runs of the same case."""
    F = M.fmt
    rows = []
    for c in before:
        g = by[(label, c["_ranks"])]
        for x in (c, g):
            rows.append([x["_pc"], x["_ranks"], F(x["us_per_particle_step"], ".2f"), F(x["mean_ksp_its"], ".1f"),
                         x.get("ppe_setups", "?"), x["steps"], F(1e3 * x["_d"]["solve_step_s"], ".2f"),
                         F(1e3 * x["_d"]["step_s"], ".2f"), F(x["_d"]["r_step"], ".2f"),
                         F(x["_d"]["mem_b"] / KIB, ".2f")])
    P(M.md_table(["variant", "ranks", "µs/particle-step", "mean KSP its", "GAMG set-ups", "steps",
                  "solve/step [ms]", "whole step [ms]", "whole step / floor", "memory [KiB/particle]"], rows))
    P("\nSpeed-up of the whole step, before → after: " + "; ".join(
        f"{c['_ranks']} rank{'s' if c['_ranks'] > 1 else ''}: "
        f"{c['_d']['step_s'] / by[(label, c['_ranks'])]['_d']['step_s']:.2f}×" for c in before)
        + "; memory per particle, before → after: " + "; ".join(
        f"{c['_ranks']} rank{'s' if c['_ranks'] > 1 else ''}: {c['_d']['mem_b'] / KIB:.2f} → "
        f"{by[(label, c['_ranks'])]['_d']['mem_b'] / KIB:.2f} KiB" for c in before) + ".\n")


def report(args, cases, hyp, floors, mach, path, img):
    F = M.fmt
    L = []
    P = L.append
    by = {(c["_label"], c["_ranks"]): c for c in cases}
    labels = [l for l, _ in args.sizes]
    small, mid, large = labels[0], labels[len(labels) // 2], labels[-1]
    every = labels + [l for l, _ in args.beyond]
    P("# Benchmarks" + (" in 3D" if args.dim == 3 else "") + "\n")
    P("Generated by `scripts/bench` (" + ("`--quick`, reduced cases" if args.quick else "full cases")
      + "); every number below comes from the runs it made. Do not edit by hand: rerun the script.\n")
    P(M.md_table(["machine", "value"], [
        ["CPU (`lscpu`)", mach["cpu"]], ["cores (`nproc`)", mach["nproc"]], ["date", mach["date"]],
        ["git revision", f"`{mach['git']}`"], ["MPI", mach["mpi"]],
        ["PETSc", cases[0].get("petsc_version", "?").strip()],
        ["solver revision in summary.json", f"`{cases[0].get('git_revision', '?')}`"]]))
    P("\n" + M.revisions_note([c for c in cases + hyp if c["_pc"] != "build-before"]))
    P("\n**The machine has 2 cores and is shared**: other sessions ran their own solver jobs at the same time. "
      "Before each run the script waits (up to " + f"{args.max_wait:g}" + " s) until other jobs use less than 0.3 "
      "core, and it measures what they used during the run: *other jobs [cores]* = (busy CPU time of the whole "
      "machine from /proc/stat − CPU time of our own run) / wall time, at most 2. A 2-rank run needs both "
      "cores, so any other job slows it directly; values well above 0 mean the timing is pessimistic. "
      "*CPU [s]* is the CPU time of the whole run (all ranks, set-up included; Open MPI polls while it waits, "
      "so on 2 ranks it is close to 2 × the elapsed time whatever the work). "
      "Timings are noisy: compare ratios within this one run rather than absolute numbers across runs.\n")
    P("## Set-up\n")
    P(f"* Case: `{args.scene}` ({CASES[args.dim]['what']}) with `-spacing` "
      + ", ".join(f"{s:g} ({l})" for l, s in args.sizes)
      + "".join(f" and, beyond the targets' sizes, {s:g} ({l}, run once)" for l, s in args.beyond)
      + f", `-end_time {args.end_time:g} -dt_max {args.dt_max:g}` (a cap on dt so that every size makes a similar number of "
      "steps over the same early collapse), `-output_interval 100` (only the initial snapshot is written), `-quiet`. "
      + (f"Each case was run {args.repeat} times ({args.sizes[0][0]}: {args.repeat + 2}, {args.sizes[1][0]}: "
         f"{args.repeat + 1}, being cheap and the noisiest), alternating 1 and 2 ranks so that a drift of the "
         "machine hits both alike; the fastest run is kept and every run's wall time is listed. "
         if args.repeat > 1 else "")
      + "Time = `wall_time_s` (the time loop; set-up excluded).\n"
      "* µs per particle-step = wall time / Σ_steps particles (`us_per_particle_step`).\n"
      "* Phase shares = `phases_s` / wall time; each phase is the maximum over ranks, *other* = wall − the named "
      "phases (explicit step, number density, surface detection, pressure gradient, rebalancing checks).\n"
      "* Memory per particle = (`peak_rss_bytes` − `baseline_rss_bytes`) / particles: the growth of the peak "
      "resident set (getrusage ru_maxrss), summed over ranks, from right after PetscInitialize to the end of "
      "the run — i.e. what the particles, neighbour lists, matrix, preconditioner and MPI buffers add on top of "
      "the libraries. The total peak RSS per particle (libraries included) is given too.\n"
      f"* Floor = `build/mps_ppe_floor -n N{' -dim 3' if args.dim == 3 else ''}`: the MPS pressure matrix of a perfect "
      f"{'cubic' if args.dim == 3 else 'square'} lattice (l0 = 1, "
      "r_e = 3.1 l0, a_ij = r_e/r − 1, diagonal = sum over all lattice neighbours, outside ones Dirichlet), "
      "rows in contiguous blocks over the ranks, and ONE solve as the solver makes it at a step that builds a "
      "new preconditioner: a fresh KSP configured as the solver's (`MpsPPECreateKSP`: "
      "CG, GAMG without aggressive coarsening and aggregating on the matrix itself, rtol 1e-8, unpreconditioned norm; "
      "set up by `MpsPPESetUp`, whose Galerkin products free their intermediate data), set-up included, zero initial guess, right-hand side of "
      "ones; minimum of 10 repetitions, measured right after each run of the case (so under the same machine state) and the smallest of those kept. **N = the number of fluid + wall particles at t = 0** (read from "
      "snap_00000.h5): the solver's rows (free-surface particles are decoupled Dirichlet rows; dummy particles "
      f"are no rows). The lattice is {CASES[args.dim]['lattice']}.\n"
      "* Floor ratios: PPE per step = (`ppe_assembly` + `ppe_solve`)/steps; whole step = wall/steps; each "
      "divided by the floor solve time at the same rank count.\n")

    P("## Results\n")
    rows = []
    for c in cases + hyp:
        d = c["_d"]
        rows.append([c["_label"], c["_ranks"], c["_pc"], f"{c['_spacing']:g}", c["particles"],
                     f"{c['_fluid']}+{c['_wall']}", c["steps"],
                     F(c["wall_time_s"]) + (" (" + ", ".join(F(x) for x in c["_all_walls"]) + ")"
                                            if len(c.get("_all_walls", [])) > 1 else ""),
                     F(c["us_per_particle_step"], ".2f"), F(c["mean_ksp_its"], ".1f"),
                     F(d["mem_b"] / KIB, ".2f"), F(d["peak_b"] / KIB, ".2f"),
                     F(c.get("_cpu_s", np.nan), ".3g"),
                     ", ".join(F(x, ".2f") for x in c.get("_all_other", [c.get("_other_cores", np.nan)])), c["status"]])
    P(M.md_table(["case", "ranks", "PC", "spacing [m]", "particles", "fluid+wall", "steps", "wall [s] (each run)",
                  "µs/particle-step", "mean KSP its", "memory [KiB/particle]", "peak RSS total [KiB/particle]",
                  "CPU [s]", "other jobs [cores] (each run)", "status"], rows))
    P("\nPhase shares of the wall time (each phase is the maximum over ranks, so on 2 ranks the named phases "
      "can add up to more than the wall time and *other*, the remainder, is then understated):\n")
    rows = []
    for c in cases + hyp:
        sh = c["_d"]["share"]
        rows.append([c["_label"], c["_ranks"], c["_pc"]] + [F(100 * sh[k], ".1f") + " %" for k in PHASES])
    P(M.md_table(["case", "ranks", "PC"] + PHASES, rows))
    P("\nAgainst the floor (one lattice solve with N = fluid+wall unknowns, same ranks and preconditioner):\n")
    rows = []
    for c in cases + hyp:
        d = c["_d"]
        fl = floors[(c["_label"], c["_ranks"], c["_pc"])]
        rows.append([c["_label"], c["_ranks"], c["_pc"], fl["unknowns"], c.get("_unknowns") or "n/a", fl["its"],
                     F(1e3 * fl["seconds"], ".2f") + (" (" + ", ".join(f"{1e3 * x:.1f}" for x in fl["_all_seconds"]) + ")"
                                                      if len(fl.get("_all_seconds", [])) > 1 else ""),
                     F(1e3 * d["solve_step_s"], ".2f"), F(1e3 * d["ppe_step_s"], ".2f"), F(1e3 * d["step_s"], ".2f"),
                     F(d["r_solve"], ".2f"), F(d["r_ppe"], ".2f"), F(d["r_step"], ".2f"),
                     F(fl.get("peak_rss_growth_bytes", np.nan) / fl["unknowns"] / KIB, ".2f"),
                     F(fl.get("_other_cores", np.nan), ".2f")])
    P(M.md_table(["case", "ranks", "PC", "floor unknowns", "solver PPE unknowns (steps 1-2)", "floor its",
                  "floor solve [ms] (each measurement)", "solve/step [ms]",
                  "PPE (assembly+solve)/step [ms]", "whole step [ms]", "solve / floor", "PPE / floor",
                  "whole step / floor", "floor memory [KiB/unknown]", "other jobs during floor [cores]"], rows))
    P("\n*solver PPE unknowns* is the size of the solver's own pressure matrix in its first two steps (from "
      "`-ppe_ksp_view` in a separate 2-step run on 1 rank): fluid and wall particles, those on the free "
      "surface as decoupled Dirichlet rows. The floor sets GAMG up for every solve and starts from a zero "
      "guess, where the solver keeps a set-up for up to `ppe_reuse` steps and starts from the previous "
      "pressure, so ratios below 1 are expected. *floor memory* is the floor program's peak RSS growth "
      "(matrix, vectors, KSP, GAMG hierarchy; summed over ranks) per unknown.\n")
    P("\n2-rank parallel efficiency t1/(2 t2), with t the µs per particle-step:\n")
    rows = []
    for l in every:
        if (l, 1) in by and (l, 2) in by:
            e = by[(l, 1)]["us_per_particle_step"] / (2 * by[(l, 2)]["us_per_particle_step"])
            f1, f2 = floors[(l, 1, "gamg")]["seconds"], floors[(l, 2, "gamg")]["seconds"]
            rows.append([l, by[(l, 1)]["particles"], F(100 * e, ".0f") + " %", F(100 * f1 / (2 * f2), ".0f") + " %"])
    P(M.md_table(["case", "particles", "mpsfloat efficiency", "floor solve efficiency"], rows))

    # kept set-up vs a new one each step; another build against this one
    fresh = [c for c in hyp if c["_pc"] == "gamg-before"]
    if fresh:
        fl = fresh[0]["_label"]
        P(f"\n### Before and after: GAMG set-up kept, no aggressive coarsening, at {fl}\n")
        P("The default keeps the GAMG hierarchy for up to `ppe_reuse` = 10 steps (while the rows stay on their "
          "ranks and a solve needs at most `ppe_reuse_growth` = 1.5 times the iterations of the first one) and "
          "aggregates without aggressive coarsening; `gamg-before` is the same run with `-ppe_reuse 0 "
          "-ppe_pc_gamg_aggressive_coarsening 1`, i.e. the solver before these two changes (a new hierarchy every "
          "step, PETSc's default one level of aggressive coarsening, MIS-2 in 3.18). Both solve to the same tolerance.\n")
        before_after(P, fresh, by, fl)
    older = [c for c in hyp if c["_pc"] == "build-before"]
    if older:
        fl = older[0]["_label"]
        P(f"\n### Before and after: build `{older[0].get('git_revision', '?')}` → this build, at {fl}\n")
        P(f"`build-before` is the executable of `--before-build {args.before_build}` (its summary.json names the "
          f"revision above) with this build's options and case, run right after this build's runs of the same "
          f"case; this build is `{by[(fl, 1)].get('git_revision', '?')}`. Both solve to the same tolerance.\n")
        before_after(P, older, by, fl)

    # GAMG vs hypre
    hyp_only = [c for c in hyp if c["_pc"] == "hypre"]
    if hyp_only:
        P(f"\n### GAMG against hypre (BoomerAMG) at {mid}\n")
        rows = []
        for c in hyp_only:
            g = by[(mid, c["_ranks"])]
            for x in (g, c):
                rows.append([x["_pc"], x["_ranks"], F(x["us_per_particle_step"], ".2f"), F(x["mean_ksp_its"], ".1f"),
                             F(1e3 * x["_d"]["solve_step_s"], ".2f"), F(1e3 * x["_d"]["step_s"], ".2f"),
                             F(1e3 * floors[(mid, x["_ranks"], x["_pc"])]["seconds"], ".2f")])
        P(M.md_table(["PC", "ranks", "µs/particle-step", "mean KSP its", "solve/step [ms]", "whole step [ms]",
                      "floor solve [ms]"], rows))
        verdict = []
        for c in hyp_only:
            g = by[(mid, c["_ranks"])]
            win = "hypre" if c["_d"]["solve_step_s"] < g["_d"]["solve_step_s"] else "GAMG"
            ratio = max(c["_d"]["solve_step_s"], g["_d"]["solve_step_s"]) / min(c["_d"]["solve_step_s"], g["_d"]["solve_step_s"])
            verdict.append(f"{c['_ranks']} rank{'s' if c['_ranks'] > 1 else ''}: **{win}** "
                           f"(solve per step {ratio:.2f}× faster; whole step GAMG "
                           f"{1e3 * g['_d']['step_s']:.2f} ms vs hypre {1e3 * c['_d']['step_s']:.2f} ms)")
        P("\nFaster pressure solve: " + "; ".join(verdict) + ".\n")

    # targets
    P("## Targets\n")
    rows = []
    if (mid, 1) in by and args.dim == 2:  # the floor targets are the 2D tank's
        v = by[(mid, 1)]["_d"]["r_step"]
        rows.append([f"whole step ≤ {T_FLOOR:g}× floor solve, {mid}, 1 rank", F(v, ".2f") + "×",
                     "yes" if v <= T_FLOOR else "no"])
    if (large, 1) in by and args.dim == 2:
        v = by[(large, 1)]["_d"]["r_step"]
        rows.append([f"whole step ≤ {T_FLOOR_LARGE:g}× floor solve, {large}, 1 rank", F(v, ".2f") + "×",
                     "yes" if v <= T_FLOOR_LARGE else "no"])
    for r in (1, 2):
        if (small, r) in by and (large, r) in by:
            v = by[(large, r)]["us_per_particle_step"] / by[(small, r)]["us_per_particle_step"]
            rows.append([f"µs/particle-step {large} ≤ {T_SCALE:g}× {small}, {r} rank{'s' if r > 1 else ''}",
                         F(v, ".2f") + "×", "yes" if v <= T_SCALE else "no"])
    if (large, 1) in by and (large, 2) in by:
        v = by[(large, 1)]["us_per_particle_step"] / (2 * by[(large, 2)]["us_per_particle_step"])
        rows.append([f"2-rank efficiency ≥ {100 * T_EFF:.0f} % at {large}", F(100 * v, ".0f") + " %",
                     "yes" if v >= T_EFF else "no"])
    for r in (1, 2):
        if (large, r) in by:
            v = by[(large, r)]["_d"]["mem_b"] / KIB
            rows.append([f"memory ≤ {T_MEM[args.dim]:g} KiB/particle at {large}, {r} rank{'s' if r > 1 else ''}",
                         F(v, ".2f") + " KiB", "yes" if v <= T_MEM[args.dim] else "no"])
    P(M.md_table(["target", "measured", "met"], rows))
    fits = [(r, memory_fit(cases, r)) for r in (1, 2)]
    fits = [(r, f) for r, f in fits if f]
    if fits:
        P("\nMemory split into a fixed and a per-particle part, least-squares fit of (peak − baseline) = a + b × "
          "particles over the GAMG sizes: " + "; ".join(
              f"{r} rank{'s' if r > 1 else ''}: a = {f[0] / 2**20:.1f} MiB, b = {f[1] / KIB:.2f} KiB/particle"
              for r, f in fits) + ". (ru_maxrss is a high-water mark, so transient peaks such as the "
          "preconditioner set-up count in full.)\n")
    P("\nWhat limits each target (sentences computed from the tables above):\n")
    if (mid, 1) in by:
        d = by[(mid, 1)]["_d"]
        P(f"* Floor, {mid}, 1 rank: the solve is {d['r_solve']:.2f}× the floor solve, assembly brings the PPE to "
          f"{d['r_ppe']:.2f}×, and everything outside the PPE (neighbour search, halo, explicit step, density, "
          f"gradient) takes the step to {d['r_step']:.2f}×; the PPE is "
          f"{100 * (d['share']['ppe_assembly'] + d['share']['ppe_solve']):.0f} % of the step.")
    for r in (1, 2):
        if (small, r) in by and (large, r) in by:
            cs, cl = by[(small, r)], by[(large, r)]
            fs, fl = floors[(small, r, "gamg")], floors[(large, r, "gamg")]
            q = (fl["seconds"] / fl["unknowns"]) / (fs["seconds"] / fs["unknowns"])
            P(f"* Scaling, {r} rank{'s' if r > 1 else ''}: µs/particle-step {cs['us_per_particle_step']:.2f} → "
              f"{cl['us_per_particle_step']:.2f} ({cl['us_per_particle_step'] / cs['us_per_particle_step']:.2f}×); "
              f"mean KSP iterations {cs['mean_ksp_its']:.1f} → {cl['mean_ksp_its']:.1f}; the floor solve per unknown "
              f"{1e6 * fs['seconds'] / fs['unknowns']:.2f} → {1e6 * fl['seconds'] / fl['unknowns']:.2f} µs "
              f"({q:.2f}×, {fs['its']} → {fl['its']} iterations). " + growth_note(cs, cl, q)
              + (f" One bare product A x of the floor's lattice matrix costs {fs['spmv_ns_per_nonzero']:.2f} → "
                 f"{fl['spmv_ns_per_nonzero']:.2f} ns per nonzero "
                 f"({fl['spmv_ns_per_nonzero'] / fs['spmv_ns_per_nonzero']:.2f}×, "
                 f"{fs['nonzeros'] * 12 / 2**20:.1f} → {fl['nonzeros'] * 12 / 2**20:.1f} MiB of values and column "
                 "indices): " + ("what the memory hierarchy charges the solve's main kernel as the matrix outgrows the "
                                 "caches, the same for any solver built on it." if fl["spmv_ns_per_nonzero"] > 1.1 * fs["spmv_ns_per_nonzero"]
                                 else "flat or falling, so on this machine the caches do not make the growth between these sizes.")
                 if "spmv_ns_per_nonzero" in fs else ""))
    if (large, 1) in by and (large, 2) in by:
        e = by[(large, 1)]["us_per_particle_step"] / (2 * by[(large, 2)]["us_per_particle_step"])
        fe = floors[(large, 1, "gamg")]["seconds"] / (2 * floors[(large, 2, "gamg")]["seconds"])
        P(f"* 2-rank efficiency at {large}: {100 * e:.0f} % for the solver and {100 * fe:.0f} % for the floor solve "
          f"alone (same lattice, GAMG, rows split in two blocks). Per phase (t1/(2 t2) of each phase's time per "
          "particle-step; phases are maxima over ranks): " + phase_eff(by[(large, 1)], by[(large, 2)]) + ". "
          f"The pressure solve is {100 * by[(large, 2)]['_d']['share']['ppe_solve']:.0f} % of the 2-rank step"
          + (", and the lattice solve alone does not reach the target either, so the GAMG solve on 2 ranks of "
             "this machine is the limit." if fe < T_EFF else "."))
    if (large, 1) in by:
        fl = floors[(large, 1, "gamg")]
        if "peak_rss_growth_bytes" in fl:
            c = by[(large, 1)]
            part = fl["peak_rss_growth_bytes"] / fl["unknowns"] / KIB * (c["_fluid"] + c["_wall"]) / c["particles"]
            P(f"* Memory at {large}: {c['_d']['mem_b'] / KIB:.2f} KiB/particle on 1 rank; the floor program's "
              f"pressure system with as many unknowns (matrix, vectors, KSP, GAMG) takes {part:.2f} KiB/particle "
              f"({fl['peak_rss_growth_bytes'] / fl['unknowns'] / KIB:.2f} KiB per unknown × fluid+wall / particles)"
              + (", more than the whole run, because every lattice row is a full interior row where the solver's "
                 "wall rows reach about half as many neighbours and its free-surface rows none"
                 if part > c["_d"]["mem_b"] / KIB else "")
              + "; the 2-rank figure sums two processes and also holds ghosts and halo buffers.")
    if args.beyond:
        growth_by_size(P, by, floors, every, f"Beyond the targets' sizes: {every[-1]}")
    elif args.dim == 3:
        growth_by_size(P, by, floors, every, "From size to size")
    P("\nPer case:\n")
    for l in every:
        for r in (1, 2):
            if (l, r) not in by:
                continue
            c = by[(l, r)]
            sh = c["_d"]["share"]
            top = sorted(PHASES, key=lambda k: -sh[k])[:2]
            P(f"* {l}, {r} rank{'s' if r > 1 else ''}: largest phases {top[0]} {100 * sh[top[0]]:.0f} % and "
              f"{top[1]} {100 * sh[top[1]]:.0f} %; the solve takes {c['_d']['r_solve']:.2f}× the floor with "
              f"{c['mean_ksp_its']:.1f} mean iterations (floor: {floors[(l, r, 'gamg')]['its']}); assembly is "
              f"{100 * sh['ppe_assembly']:.0f} % of the step.")
    P("")
    if args.dim == 2:
        P("For scale (from the brief, not measured here): an open MPS code (Eigen BiCGSTAB, diagonal "
          "preconditioner) on this machine costs 11 µs/particle-step at 7k particles and 24 µs at 24k, "
          "~3 KiB/particle.\n")
    P(f"![cost per particle-step and per phase](img/{img})\n")
    P("## Reproduce\n")
    P("```\nscripts/bench            # full cases (about 20-30 minutes on 2 cores)\n"
      "scripts/bench --quick    # small cases, report under out/bench_quick/docs\n"
      "scripts/bench --dim 3    # the 3D dam break (docs/benchmarks_3d.md, about 10 minutes)\n```\n")
    P("Runs made:\n")
    P("```")
    for c in cases + hyp:
        P(c.get("_command") or open(os.path.join(c["_dir"], "command.txt")).read().strip())
    for k in floors:
        P(floors[k]["_command"])
    P("```\n")
    with open(path, "w") as f:
        f.write("\n".join(L))


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="small cases (a minute or two), report outside docs/")
    ap.add_argument("--dim", type=int, choices=(2, 3), default=2, help="2: the 2D dam break (default); 3: the 3D "
                    "one, against a cubic lattice's floor, without the hypre and before-set-ups comparisons")
    ap.add_argument("--workdir", help="run directories (default out/bench[_quick])")
    ap.add_argument("--docs", help="where benchmarks.md and img/ go (default docs/, or WORKDIR/docs with --quick)")
    ap.add_argument("--repeat", type=int, help="runs per case, the fastest kept (default 2, 1 with --quick)")
    ap.add_argument("--max-wait", type=float, help="seconds to wait for a quiet machine before each run "
                    "(default 120, 0 with --quick)")
    ap.add_argument("--no-hypre", action="store_true", help="skip the hypre comparison")
    ap.add_argument("--no-before", action="store_true", help="skip the run of the solver before set-ups were kept")
    ap.add_argument("--before-build", help="build directory of an earlier revision: its mpsfloat is run on the "
                    "largest case too and reported as before -> after")
    ap.add_argument("--no-beyond", action="store_true", help="skip the size beyond the targets' (320k)")
    ap.add_argument("--reuse", action="store_true", help="reuse finished runs made with the same command")
    args = ap.parse_args()
    args.scene = CASES[args.dim]["scene"]
    if args.dim == 3:  # three sizes only, and none of the 2D tank's comparisons
        args.sizes = [("3k", 0.025), ("6k", 0.02), ("12k", 0.016)] if args.quick else \
            [("12k", 0.016), ("45k", 0.0083), ("117k", 0.0052)]
        args.beyond = []
        args.end_time, args.dt_max = (0.01 if args.quick else 0.05), 4e-4
        args.no_hypre = args.no_before = True
    elif args.quick:
        args.sizes = [("1.4k", 0.008), ("2.6k", 0.0055), ("4k", 0.004)]
        args.beyond = [("8k", 0.0028)]
        args.end_time, args.dt_max = 0.02, 4e-4
    else:
        args.sizes = [("5k", 0.0035), ("20k", 0.0016), ("80k", 0.00076)]
        args.beyond = [("320k", 0.00038)]   # half the 80k spacing
        args.end_time, args.dt_max = 0.05, 4e-4
    if args.no_beyond:
        args.beyond = []
    if args.max_wait is None:
        args.max_wait = 0 if args.quick else 120
    if args.repeat is None:
        args.repeat = 1 if args.quick else 2
    args.workdir = os.path.abspath(args.workdir or os.path.join(
        M.ROOT, "out", ("bench_quick" if args.quick else "bench") + ("_3d" if args.dim == 3 else "")))
    docs = os.path.abspath(args.docs or (os.path.join(args.workdir, "docs") if args.quick else os.path.join(M.ROOT, "docs")))
    os.makedirs(os.path.join(docs, "img"), exist_ok=True)
    os.makedirs(args.workdir, exist_ok=True)
    mach = M.machine()

    cases, hyp, floors = [], [], {}
    mid = args.sizes[len(args.sizes) // 2]
    todo = [(label, sp, None) for label, sp in args.sizes]
    if not args.no_hypre:
        todo.append((mid[0], mid[1], "hypre"))
    if args.before_build:
        args.before_build = os.path.abspath(args.before_build)
        if not os.access(os.path.join(args.before_build, "mpsfloat"), os.X_OK):
            ap.error(f"--before-build {args.before_build}: no executable mpsfloat there")
        todo.insert(len(todo) - 1, (args.sizes[-1][0], args.sizes[-1][1], "build-before"))  # next to the large case
    if not args.no_before:
        todo.append((args.sizes[-1][0], args.sizes[-1][1], "gamg-before"))
    todo += [(label, sp, None) for label, sp in args.beyond]
    for k, (label, sp, pc) in enumerate(todo):
        # small cases are cheap: repeat them more, since their timings are the noisiest
        nrep = args.repeat + (2 if k == 0 and pc is None and args.repeat > 1 else 0) \
            + (1 if k == 1 and pc is None and args.repeat > 1 else 0)
        if pc in ("gamg-before", "build-before") or (label, sp) in args.beyond:
            nrep = 1  # the before-and-after comparisons and the size beyond: one run each (the slowest cases)
        runs = {1: [], 2: []}
        for rep in range(nrep):
            for r in (1, 2):  # alternate, so that a drift of the machine hits both rank counts alike
                runs[r].append(run_once(args, label, sp, r, pc, rep))
        for r in (1, 2):
            c, fl = best_of(runs[r])
            floors[(label, r, pc or "gamg")] = fl
            (hyp if pc else cases).append(c)
    unknowns = {label: ppe_unknowns(args, label, sp) for label, sp in args.sizes + args.beyond}
    for c in cases + hyp:
        c["_unknowns"] = unknowns.get(c["_label"])
        derive(c, floors[(c["_label"], c["_ranks"], c["_pc"])])
    img, doc = CASES[args.dim]["img"], os.path.join(docs, CASES[args.dim]["doc"])
    plot(cases, hyp, floors, os.path.join(docs, "img", img))
    report(args, cases, hyp, floors, mach, doc, img)
    M.log(f"wrote {doc} and {os.path.join(docs, 'img', img)}")
    for c in cases + hyp:
        d = c["_d"]
        M.log(f"{c['_label']} np{c['_ranks']} {c['_pc']}: {c['particles']} particles, {c['steps']} steps, "
              f"{c['us_per_particle_step']:.2f} us/pps, its {c['mean_ksp_its']:.1f}, {d['mem_b'] / KIB:.2f} KiB/p, "
              f"step/floor {d['r_step']:.2f}, PPE/floor {d['r_ppe']:.2f}")
    return 1 if any(c["status"] != "ok" for c in cases + hyp) else 0


if __name__ == "__main__":
    sys.exit(main())
