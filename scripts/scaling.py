#!/usr/bin/env python3
"""Strong and weak scaling of mpsfloat (issue 5, item 4), and a model of
the time per step on P ranks fitted to the measurements. Strong: a fixed 2D
tank (input/wave_tank_2d.yaml at l0 = 5 mm) and a fixed 3D hull
(input/hull_3d_waves.yaml at 20 mm) on 1..4 ranks. Weak: particles per
rank fixed, the 2D dam break and the 3D dam break on 1 and 2 ranks (the
spacing shrunk by 2^(1/d) for 2 ranks). Reports time per step by phase,
KSP iterations, ghost (halo) particles per rank, load imbalance before and
after METIS repartitioning, parallel efficiency. On a machine with C cores
only runs with at most C ranks measure speed; the others are oversubscribed
and check correctness only (status, particles kept, results against 1
rank), and the report says so. Writes DOCS/scaling.md and
DOCS/img/scaling_*.png; every number comes from the runs made here."""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PHASES = ["neighbour_search", "halo_migration", "ppe_assembly", "ppe_solve", "output", "other"]
# Network constants of a cluster for the model's prediction: assumptions, not measurements (typical
# InfiniBand HDR/EDR with Open MPI: latency about 2 us, bandwidth about 10 GB/s per node link).
NET_LATENCY_S, NET_BANDWIDTH = 2e-6, 10e9
GHOST_BYTES, REFRESHES = 24, 8   # a refresh sends one 3-vector (or less) per ghost; about 8 refreshes per step


def cases(quick):
    """(name, kind, scene, ranks list, options per rank count)"""
    end2, end3 = (0.01, 0.006) if quick else (0.1, 0.04)
    ranks = [1, 2] if quick else [1, 2, 3, 4]
    strong = [
        ("tank_2d", "strong", "input/wave_tank_2d.yaml", ranks,
         lambda P: {"spacing": 0.01 if quick else 0.005, "end_time": end2, "output_interval": 1.0}),
        ("hull_3d", "strong", "input/hull_3d_waves.yaml", ranks,
         lambda P: {"spacing": 0.04 if quick else 0.02, "end_time": end3, "output_interval": 1.0}),
    ]
    s2, s3 = (0.004, 0.02) if quick else (0.0016, 0.008)
    weak = [
        ("dam_2d", "weak", "input/dam_break_2d.yaml", [1, 2],
         lambda P: {"spacing": round(s2 / P ** 0.5, 6), "end_time": 0.01 if quick else 0.05, "output_interval": 1.0}),
        ("dam_3d", "weak", "input/dam_break_3d.yaml", [1, 2],
         lambda P: {"spacing": round(s3 / P ** (1 / 3), 6), "end_time": 0.006 if quick else 0.03, "output_interval": 1.0}),
    ]
    return strong + weak


def group(col):
    """The vector a series column belongs to: <body>_f (fx, fy, fz), _m, the position, the angles."""
    head, _, tail = col.rpartition("_")
    if tail in ("fx", "fy", "fz", "mx", "my", "mz"):
        return f"{head}_{tail[0]}"
    if tail in ("x", "y", "z"):
        return f"{head}_pos"
    if tail in ("roll", "pitch", "yaw"):
        return f"{head}_angles"
    return col


def per_step(s):
    n = max(1, s["steps"])
    ph = {k: s["phases_s"][k] / n for k in PHASES}
    return ph, s["wall_time_s"] / n


def last_row(out):
    ser = M.read_series(out)
    return {k: v[-1] for k, v in ser.items()}


def fit_model(rows):
    """c, the time per particle-step on one rank; kappa, the overhead factor of the timed 2-rank
    runs over an ideal halving (t_2 / (c N / 2): halo exchange, ghosts, imbalance and the two ranks
    sharing the machine's memory bandwidth, which this machine cannot separate); k, the halo
    surface coefficient of G = k (N/P)^((d-1)/d) at 2 ranks."""
    out = {}
    for dim in (2, 3):
        one = [r for r in rows if r["dim"] == dim and r["P"] == 1]
        two = [r for r in rows if r["dim"] == dim and r["P"] == 2 and r["timed"]]
        if not one:
            continue
        c = float(np.median([r["t_step"] / r["N"] for r in one]))
        kappa = float(np.median([r["t_step"] / (c * r["N"] / 2) for r in two])) if two else float("nan")
        kk = float(np.median([r["ghosts_mean"] / (r["N"] / r["P"]) ** ((dim - 1) / dim) for r in two])) if two else float("nan")
        halo = float(np.median([r["ph"]["halo_migration"] / r["t_step"] for r in two])) if two else float("nan")
        out[dim] = dict(c=c, kappa=kappa, k=kk, halo_share=halo, its=float(np.median([r["its"] for r in one])))
    return out


def ghosts_model(m, dim, N, P):
    """Ghosts per rank: the halo surface of N/P particles times the neighbouring parts of a compact
    METIS partition (P = 2: one)."""
    return m["k"] * (N / P) ** ((dim - 1) / dim) * min(2 * dim, P - 1)


def predict(m, dim, N, P, its, levels=4):
    """Time per step on P ranks of a cluster: the measured per-rank work and overhead, plus the network's
    halo messages and reductions (assumed constants)."""
    if P == 1:
        return m["c"] * N
    ghosts = ghosts_model(m, dim, N, P)
    halo = REFRESHES * (min(2 * dim, P - 1) * NET_LATENCY_S + ghosts * GHOST_BYTES / NET_BANDWIDTH)
    reductions = its * (2 + 2 * levels) * NET_LATENCY_S * math.log2(P)   # CG dots + GAMG level norms
    return m["kappa"] * m["c"] * N / P + halo + reductions


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="small and short (a smoke test of the script)")
    ap.add_argument("--reuse", action="store_true", help="take finished runs with the same command line as they are")
    ap.add_argument("--workdir", default=os.path.join(M.ROOT, "out", "scaling"))
    ap.add_argument("--docs", default=os.path.join(M.ROOT, "docs"))
    args = ap.parse_args()
    if args.quick:
        args.workdir += "_quick"
        args.docs = args.workdir
    os.makedirs(os.path.join(args.docs, "img"), exist_ok=True)
    cores = os.cpu_count() or 1
    mach = M.machine()
    rows = []
    for name, kind, scene, ranks, opts in cases(args.quick):
        base = None
        for P in ranks:
            out = os.path.join(args.workdir, f"{name}_np{P}")
            timed = P <= cores
            if timed and not args.reuse:
                M.wait_quiet(120)
            s = M.run_mps(scene, out, P, opts(P), reuse=args.reuse)
            ph, t_step = per_step(s)
            par = s.get("parallel", {})
            r = dict(name=name, kind=kind, scene=scene, P=P, N=s["particles"], dim=s["dimension"], s=s, out=out,
                     timed=timed and s.get("_other_cores", 0) < 0.3, ph=ph, t_step=t_step, its=s["mean_ksp_its"],
                     ghosts_mean=par.get("ghosts_per_rank_mean", 0.0), ghosts_max=par.get("ghosts_per_rank_max", 0.0),
                     owned_max=par.get("owned_per_rank_max", s["particles"]), imb0=par.get("imbalance_initial", 1.0),
                     imb_mean=par.get("imbalance_mean", 1.0) if par.get("imbalance_checks") else float("nan"), imb_trig=par.get("imbalance_trigger_max", 0.0),
                     imb_after=par.get("imbalance_after_repartition", 0.0), rebal=s.get("rebalances", 0),
                     imb_nz=par.get("ppe_nonzeros_imbalance", float("nan")),
                     spacing=opts(P)["spacing"], ok=s["status"] == "ok" and s["particles_final"] == s["particles"])
            # time per step of the slowest rank, approximated by the owned maximum (phases are rank maxima)
            r["t_step_max"] = t_step
            if P == 1:
                base = r
                r["series"] = M.read_series(out)
            elif base and kind == "strong":
                a, b = base["series"], M.read_series(out)
                keys = [k for k in b if k not in ("t", "dt", "ksp_its", "ksp_rnorm", "p_noise", "n_particles") and k in a
                        and np.all(np.isfinite(a[k])) and np.all(np.isfinite(b[k])) and len(a[k]) == len(b[k])]
                # each column against the scale of its vector over the run (a force's components, a body's
                # angles): a component that should be zero by symmetry has no scale of its own
                scale = {}
                for k in keys:
                    scale[group(k)] = max(scale.get(group(k), 0.0), float(np.max(np.abs(a[k]))))
                r["agree"] = max((np.max(np.abs(b[k] - a[k])) / max(1e-300, scale[group(k)]) for k in keys),
                                 default=float("nan"))
                r["agree_keys"] = keys
            rows.append(r)
    model = fit_model(rows)
    report(args, rows, model, mach, cores)


def report(args, rows, model, mach, cores):
    L = ["# Scaling\n",
         "Written by `scripts/scaling`" + (" --quick (small, short: a smoke test, not a measurement)" if args.quick else "")
         + f"; every number comes from the runs it made. Machine: {mach['cpu']}, {mach['nproc']} cores, {mach['mpi']}, "
         f"{mach['date']}, solver `{mach['git']}`.\n",
         f"**Only runs on at most {cores} ranks measure speed here**; runs on more ranks are oversubscribed "
         "(several ranks share a core) and check correctness only: they finish, keep every particle and agree with "
         "the 1-rank run; their times are printed in grey in the tables for completeness and are not speed. Timed "
         "runs started when the machine was quiet (other load below 0.3 cores); a run that saw more load is marked.\n",
         "Time per step is wall time over steps; phases are the per-rank maxima of the PETSc log events "
         "(`phases_s` of summary.json; `other` is the rest of the step: explicit step, number density, gradient, "
         "bodies, probes). Ghosts: the other ranks' particles each rank keeps within the halo (time mean over "
         "steps): the communication volume of a halo refresh. Imbalance: max/mean over the ranks of the owned "
         "particles' loads, the larger of the two the partition balances (the particles' own work, a model, and "
         "their pressure rows', each its nonzeros in the last matrix since session 30; docs/numerics.md), after the first step "
         "(the initial METIS partition of the cell grid, made with the model), on average over the checks every "
         "`rebalance_every` steps, the largest that triggered a repartition and the mean at the check after one. "
         "PPE nonzeros max/mean: the largest rank's nonzeros of the last pressure matrix over the mean "
         "(`ppe_nonzeros_imbalance`), the load of the assembly and the solve. "
         "Snapshot MB/s: the collective HDF5 write of the snapshots (here the one at t = 0; all ranks write one "
         "file), bytes over the write time (item 5: the output cost must not grow with the rank count).\n"]
    for kind in ("strong", "weak"):
        L.append(f"## {kind.capitalize()} scaling\n")
        tab = []
        for r in [r for r in rows if r["kind"] == kind]:
            base = next(b for b in rows if b["name"] == r["name"] and b["P"] == 1)
            if kind == "strong":
                eff = base["t_step"] / (r["P"] * r["t_step"])
            else:
                eff = base["t_step"] / r["t_step"] * (r["N"] / r["P"]) / base["N"]   # per-rank work may differ slightly
            grey = (lambda x: x) if r["P"] <= cores else (lambda x: f"({x})")
            tab.append([r["name"], r["dim"], r["P"], r["N"], f"{r['spacing']:g}", r["s"]["steps"],
                        grey(f"{1e3 * r['t_step']:.1f}")] + [grey(f"{1e3 * r['ph'][p]:.1f}") for p in PHASES[:4]] +
                       [grey(f"{1e3 * (r['ph']['output'] + r['ph']['other']):.1f}"), f"{r['its']:.1f}",
                        f"{r['ghosts_mean']:.0f}", f"{r['imb0']:.3f}", f"{r['imb_mean']:.3f}" if np.isfinite(r["imb_mean"]) else "–",
                        f"{r['imb_trig']:.3f}" if r["rebal"] else "–", f"{r['imb_after']:.3f}" if r["rebal"] else "–",
                        r["rebal"], f"{r['imb_nz']:.3f}" if np.isfinite(r["imb_nz"]) else "–",
                        grey(f"{eff:.2f}") if r["P"] > 1 else "1",
                        grey(f"{r['s'].get('snapshot_MB_per_s', float('nan')):.0f}"),
                        ("ok" if r["ok"] else "FAILED") + ("" if r["timed"] or r["P"] > cores else " (load)")])
        L.append(M.md_table(["case", "d", "ranks", "particles", "l0 [m]", "steps", "ms/step", "neigh", "halo",
                             "assembly", "solve", "other", "KSP its", "ghosts/rank", "imb. start", "imb. mean",
                             "imb. trigger", "imb. after", "repart.", "PPE nonzeros max/mean", "efficiency",
                             "snapshot MB/s", "status"], tab) + "\n")
        if kind == "strong":
            ag = [r for r in rows if r["kind"] == "strong" and "agree" in r]
            if ag:
                L.append("Against 1 rank (every row of series.csv: probes and body columns, each difference over the "
                         "largest magnitude of its vector in the 1-rank run (the three force components together, "
                         "the three angles together); the runs differ only through the "
                         "solver tolerance and the summation order, which a chaotic flow amplifies with time; "
                         "series.csv keeps 8 significant digits): " +
                         "; ".join(f"{r['name']} on {r['P']} ranks: largest relative difference {r['agree']:.1e} "
                                   f"over {', '.join(r['agree_keys'])}" for r in ag) + ".\n")
    # plots
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for name in sorted({r["name"] for r in rows if r["kind"] == "strong"}):
        rr = [r for r in rows if r["name"] == name]
        P = np.array([r["P"] for r in rr])
        t = np.array([r["t_step"] for r in rr])
        timed = P <= cores
        ax[0].loglog(P[timed], t[timed], "o-", label=f"{name} (measured)")
        ax[0].loglog(P[~timed], t[~timed], "x", color="grey")
        d = rr[0]["dim"]
        if d in model:
            Pm = np.array([1, 2, 4, 8, 16, 32, 64, 128, 256])
            ax[0].loglog(Pm, [predict(model[d], d, rr[0]["N"], p, rr[0]["its"]) for p in Pm], "--", label=f"{name} (model, cluster)")
    ax[0].set_xlabel("ranks")
    ax[0].set_ylabel("s per step")
    ax[0].legend(fontsize=7)
    ax[0].set_title("strong scaling (x: oversubscribed)")
    for name in sorted({r["name"] for r in rows if r["kind"] == "weak"}):
        rr = [r for r in rows if r["name"] == name]
        ax[1].plot([r["P"] for r in rr], [1e6 * r["t_step"] * r["P"] / r["N"] for r in rr], "o-", label=name)
    ax[1].set_xlabel("ranks")
    ax[1].set_ylabel("µs per particle-step x ranks")
    ax[1].set_title("weak scaling")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(args.docs, "img", "scaling.png"), dpi=110)
    L.append("![scaling](img/scaling.png)\n")
    # model
    L.append("## Model\n")
    L.append("t_step(N, P) = κ c N/P + H(P) + R(P), per dimension. c, the time per particle-step on one rank, "
             "and κ, the overhead of the timed 2-rank runs over an ideal halving, t_2 / (c N / 2), are measured. "
             "κ holds everything two ranks on this machine add: the halo exchange and the ghosts' bookkeeping, "
             "the load imbalance, more KSP iterations, and the two ranks sharing the memory bandwidth (the PPE "
             "solve, two thirds of a step, is bandwidth-bound); this machine cannot separate them, and the halo "
             "phase itself is a small part (its share of the 2-rank step is in the table). The model assumes "
             "that κ holds for every rank of a cluster node as full as this machine was. H(P) = "
             f"{REFRESHES} halo refreshes per step over the network, each of f(P) messages (latency "
             f"{NET_LATENCY_S * 1e6:g} µs) carrying G(P) records of {GHOST_BYTES} bytes at "
             f"{NET_BANDWIDTH / 1e9:g} GB/s, with G(P) = k (N/P)^((d-1)/d) f(P) ghosts per rank (the halo "
             "surface against the volume; k measured at 2 ranks, one cut; f(P) = min(2d, P − 1) neighbouring "
             "parts of a compact METIS partition); R(P) = KSP its × (2 + 2·4) reductions × latency × log2 P (the "
             "CG dot products and the norms of a four-level GAMG hierarchy). The network constants are "
             "assumptions for a cluster (InfiniBand), not measured here.\n")
    tab = []
    for d, m in sorted(model.items()):
        tab.append([d, f"{1e6 * m['c']:.2f}", f"{m['kappa']:.2f}" if np.isfinite(m["kappa"]) else "–",
                    f"{100 * m['halo_share']:.1f} %" if np.isfinite(m["halo_share"]) else "–",
                    f"{m['k']:.2f}" if np.isfinite(m["k"]) else "–", f"{m['its']:.1f}"])
    L.append(M.md_table(["d", "c [µs/particle-step]", "κ (2 ranks)", "halo phase share at 2 ranks", "k",
                         "KSP its (1 rank)"], tab) + "\n")
    # the model against the oversubscribed ghost counts (counts do not depend on speed)
    tab = []
    for r in rows:
        if r["P"] > 2 and r["dim"] in model and np.isfinite(model[r["dim"]]["k"]):
            m, d = model[r["dim"]], r["dim"]
            G = ghosts_model(m, d, r["N"], r["P"])
            tab.append([r["name"], r["P"], f"{r['ghosts_mean']:.0f}", f"{r['ghosts_max']:.0f}", f"{G:.0f}"])
    if tab:
        L.append("Ghost counts do not depend on speed, so the oversubscribed runs test the halo part of the model:\n")
        L.append(M.md_table(["case", "ranks", "ghosts/rank (mean)", "ghosts/rank (max)", "model G(P)"], tab) + "\n")
    tab = []
    for name in sorted({r["name"] for r in rows if r["kind"] == "strong"}):
        r0 = next(r for r in rows if r["name"] == name and r["P"] == 1)
        d = r0["dim"]
        if d not in model or not np.isfinite(model[d]["kappa"]):
            continue
        line = [name, r0["N"]]
        for P in (2, 8, 32, 128, 512):
            t = predict(model[d], d, r0["N"], P, r0["its"])
            line.append(f"{1e3 * t:.2f} ({predict(model[d], d, r0['N'], 1, r0['its']) / (P * t):.2f})")
        tab.append(line)
    if tab:
        L.append("Predicted time per step on a cluster in ms (parallel efficiency against the model's 1 rank, c N; it cannot "
                 "exceed 1/κ, the measured 2-rank overhead):\n")
        L.append(M.md_table(["case", "particles", "P = 2", "8", "32", "128", "512"], tab) + "\n")
    L.append("Where it stops holding: (1) when the particles per rank fall to a few thousand the ghost layer "
             "(about 3 r_e thick) is as large as the owned set and the fixed per-step latencies (halo messages, "
             "two reductions per CG iteration, the body reduce and broadcast) dominate; the model then only bounds "
             "the time from below. (2) GAMG's coarse levels are solved on fewer ranks than P; at some hundreds of "
             "ranks their set-up (redone every `ppe_reuse` steps at most, sooner when the rows change) and the coarse solve grow with P, which "
             "the log2 P term does not capture. (3) Memory bandwidth: c is measured with one or two ranks on a "
             "machine whose memory bandwidth is shared; a full cluster node with many ranks per node has less "
             "bandwidth per rank, so c grows with ranks per node. (4) Load imbalance of violent flows (spray, "
             "a dam break's front) enters as the measured imbalance factor only between repartitions; (5) the "
             "METIS partition is computed on rank 0 from the whole cell grid, a serial step that grows with the "
             "grid.\n")
    L.append(M.revisions_note([r["s"] for r in rows]) + "\n")
    path = os.path.join(args.docs, "scaling.md")
    with open(path, "w") as f:
        f.write("\n".join(L))
    M.log(f"wrote {path}")


if __name__ == "__main__":
    main()
