#!/usr/bin/env python3
"""Validation of mpsfloat: 2D dam break (Koshizuka & Oka 1996 geometry)
against Martin & Moyce (1952) and the K&O experiment (the surge front, and
Martin & Moyce's residual column at the back wall), the 2D hydrostatic
tank against p = rho g (H - y), and the same dam break in 3D (the column
extruded across a narrow tank) against the same references and against the
2D runs at its spacing, each at three resolutions. Writes
DOCS/validation.md and DOCS/img/validation_*.png. Every number in the report
comes from the runs made (or reused with --reuse) by this script."""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DAM_SCENE = "input/dam_break_2d.yaml"
DAM3_SCENE = "input/dam_break_3d.yaml"
# the 2D scene's residual-column gauge, on the 3D tank's mid-span (the 3D scene has two probes)
COLUMN_3D = {"probes_2_name": "column", "probes_2_type": "gauge", "probes_2_at": "0.006,0.05"}
# the 3D scene's walls on the 2D scene: its layers, and the wall clamp (auto turns it on in 3D, off here)
WALLS_3D = {"wall_clamp": "on", "walls_0_wall_layers": 2, "walls_0_dummy_layers": 2}
HYD_SCENE = "input/hydrostatic_2d.yaml"
Z_CUT = 3.9          # compare only until the simulated front reaches Z = 3.9 (wall at Z = 4)
MARGIN = 3           # hydrostatic interior: this many l0 from the free surface and the side walls
SHIFT_RANGE = 0.6    # best constant time shift searched in [-0.6, 0.6] (units of T)

REF_MM = "mm1952_n2_2_front_table.csv"
REF_KO = "ko1996_front_exp_pysph.csv"
REF_KO_MPS = "ko1996_front_mps_pysph.csv"
REF_COL = "mm1952_n2_2_residual_height_table.csv"   # tau = t sqrt(g/a), eta = h / (2a)


def gravity(opts):
    g = M.option_vec(opts, "gravity")
    return float(np.linalg.norm(g)) if g else 9.81


# ---------------------------------------------------------------- dam break
def front_errors(T, Z, Tr, Zr, T_cut, shift=True):
    """Errors of a simulated curve Z(T) (the front, or the residual column) at the reference times Tr <= T_cut;
    with shift, also the RMS after the best constant time shift."""
    sel = Tr <= T_cut + 1e-12
    tr, zr = Tr[sel], Zr[sel]
    d = np.interp(tr, T, Z) - zr
    k = int(np.argmax(np.abs(d))) if d.size else 0
    res = {"n": int(sel.sum()), "rms": float(np.sqrt(np.mean(d ** 2))) if d.size else np.nan,
           "max": float(d[k]) if d.size else np.nan, "bias": float(np.mean(d)) if d.size else np.nan,
           "T_last": float(tr.max()) if d.size else np.nan}
    if not shift:
        return res
    # best constant shift s of the simulated curve (Z_sim(T - s)) on the same points
    best = (np.inf, 0.0)
    for s in np.arange(-SHIFT_RANGE, SHIFT_RANGE + 1e-9, 0.002):
        ds = np.interp(tr - s, T, Z) - zr
        r = float(np.sqrt(np.mean(ds ** 2)))
        if r < best[0]:
            best = (r, float(s))
    res["rms_shift"], res["shift"] = best
    return res


def dam_case(args, spacing, extra=None, scene=DAM_SCENE, name="dam"):
    """The dam break at one spacing (extra: more scene keys as options; scene: another column with a front
    probe, such as the 3D one extruded across its tank)."""
    out = os.path.join(args.workdir, f"{name}_{spacing:g}")
    s = M.run_mps(scene, out, args.ranks,
                  {"spacing": spacing, "end_time": args.dam_end, "output_interval": 0.05, **(extra or {})},
                  reuse=args.reuse, logfile=os.path.join(args.workdir, f"{name}_{spacing:g}.log"))
    ser, opts = M.read_series(out), M.read_options(out)
    lo, hi = M.option_vec(opts, "fluid_0_min"), M.option_vec(opts, "fluid_0_max")
    L, g = hi[0] - lo[0], gravity(opts)
    t, x = ser["t"], ser["front_x"]
    ok = np.isfinite(x)
    t, x = t[ok], x[ok]
    T, Z = t * np.sqrt(2 * g / L), x / L
    above = np.nonzero(Z >= Z_CUT)[0]
    if above.size and above[0] > 0:
        i = above[0]
        T_cut = float(T[i - 1] + (Z_CUT - Z[i - 1]) * (T[i] - T[i - 1]) / (Z[i] - Z[i - 1]))
        reached = True
    else:
        T_cut, reached = float(T[-1]), False
    c = {"spacing": spacing, "summary": s, "T": T, "Z": Z, "T_cut": T_cut, "reached": reached,
         "t_cut": T_cut / np.sqrt(2 * g / L), "L": L, "g": g, "Z0": float(Z[0]), "out": out}
    for key, name in (("mm", REF_MM), ("ko", REF_KO)):
        _, ref = M.read_reference(name)
        c[key] = front_errors(T, Z, ref["T"], ref["Z"], T_cut)
    if "column_eta" in ser:   # the residual column: the highest particle at the back wall
        H = hi[-1] - lo[-1]   # the column's height: the last axis is the vertical one
        c["tau"], c["eta"] = ser["t"] * np.sqrt(g / L), ser["column_eta"] / H
        _, ref = M.read_reference(REF_COL)
        c["col"] = front_errors(c["tau"], c["eta"], ref["tau"], ref["eta"], float(c["tau"][-1]), shift=False)
    return c


# -------------------------------------------------------------- hydrostatic
def hydro_case(args, spacing, extra=None):
    """The hydrostatic tank at one spacing (extra: more scene keys as options)."""
    out = os.path.join(args.workdir, f"hydro_{spacing:g}")
    s = M.run_mps(HYD_SCENE, out, args.ranks,
                  {"spacing": spacing, "end_time": args.hyd_end, "output_interval": args.hyd_interval,
                   **(extra or {})},
                  reuse=args.reuse, logfile=os.path.join(args.workdir, f"hydro_{spacing:g}.log"))
    ser, opts = M.read_series(out), M.read_options(out)
    H = M.option_vec(opts, "fluid_0_max")[1] - M.option_vec(opts, "fluid_0_min")[1]
    y_bed = M.option_vec(opts, "walls_0_min")[1]
    x0, x1 = M.option_vec(opts, "walls_0_min")[0], M.option_vec(opts, "walls_0_max")[0]
    rho = float(opts.get("density", 1000))
    g = gravity(opts)
    l0 = spacing
    pH = rho * g * H
    t0, t1 = args.window
    tol = 1e-6

    # (a) per-particle time average over the snapshots in [t0, t1]
    snaps = []
    for path in M.snapshots(out):
        d = M.read_snapshot(path, ("position", "pressure", "kind", "id", "velocity"))
        if t0 - tol <= d["time"] <= t1 + tol:
            snaps.append(d)
    if not snaps:
        raise RuntimeError(f"no snapshots in [{t0}, {t1}] in {out}")
    nid = int(max(d["id"].max() for d in snaps)) + 1
    sp, sx, sy, cnt = np.zeros(nid), np.zeros(nid), np.zeros(nid), np.zeros(nid, int)
    vmax, v2 = 0.0, []
    for d in snaps:
        f = d["kind"] == 0
        ids = d["id"][f].astype(int)
        sp[ids] += d["pressure"][f]
        sx[ids] += d["position"][f, 0]
        sy[ids] += d["position"][f, 1]
        cnt[ids] += 1
        vmax = max(vmax, float(np.linalg.norm(d["velocity"][f], axis=1).max()))
        v2.append(float(np.mean(np.sum(d["velocity"][f] ** 2, axis=1))))
    full = cnt == len(snaps)
    pm, xm, ym = sp[full] / len(snaps), sx[full] / len(snaps), sy[full] / len(snaps)
    interior = (ym < y_bed + H - MARGIN * l0) & (xm > x0 + MARGIN * l0) & (xm < x1 - MARGIN * l0)
    ref = rho * g * (y_bed + H - ym)
    da = (pm - ref)[interior]
    e_avg = float(np.sqrt(np.mean(da ** 2)) / pH)
    bias = float(np.mean(da) / pH)
    sel_ids = np.nonzero(full)[0][interior]

    # instantaneous: each snapshot, the same particles at their positions then
    inst = []
    for d in snaps:
        order = np.full(nid, -1, int)
        order[d["id"].astype(int)] = np.arange(d["id"].size)
        k = order[sel_ids]
        y = d["position"][k, 1]
        di = d["pressure"][k] - rho * g * (y_bed + H - y)
        inst.append(float(np.sqrt(np.mean(di ** 2)) / pH))

    # (b) time mean of the bottom probe
    y_probe = M.option_vec(opts, "probes_0_at")[1]
    t, dt, pb = ser["t"], ser["dt"], ser["bottom_p"]
    w = (t > t0 + tol) & (t <= t1 + tol)
    pb_mean = float(np.sum(pb[w] * dt[w]) / np.sum(dt[w]))
    pb_std = float(np.sqrt(np.sum((pb[w] - pb_mean) ** 2 * dt[w]) / np.sum(dt[w])))
    pb_ref = rho * g * (y_bed + H - y_probe)
    # the same spread early on, before the noise grows (see the plot)
    we = (t > 0.1 + tol) & (t <= 0.3 + tol)
    pb_std_early = float(np.sqrt(np.sum((pb[we] - np.sum(pb[we] * dt[we]) / np.sum(dt[we])) ** 2 * dt[we])
                                 / np.sum(dt[we]))) if we.any() else np.nan
    level = ser.get("level_eta")
    level_mean = float(np.sum(level[w] * dt[w]) / np.sum(dt[w])) if level is not None else np.nan
    return {"spacing": spacing, "summary": s, "H": H, "pH": pH, "rho": rho, "g": g,
            "nsnap": len(snaps), "ninterior": int(interior.sum()), "e_avg": e_avg, "bias": bias,
            "e_inst_last": inst[-1], "e_inst_mean": float(np.mean(inst)), "t_last": snaps[-1]["time"],
            "pb_mean": pb_mean, "pb_std": pb_std, "pb_std_early": pb_std_early, "pb_ref": pb_ref, "y_probe": y_probe,
            "e_probe": (pb_mean - pb_ref) / pb_ref, "level_mean": level_mean, "vmax": vmax, "vrms": float(np.sqrt(np.mean(v2))),
            "profile": (ym[interior], pm[interior]), "series": (t, pb), "y_bed": y_bed, "out": out}


# ------------------------------------------------------------------- plots
def plot_front(dam, path):
    fig, ax = plt.subplots(figsize=(7, 5))
    for c in dam:
        ax.plot(c["T"], c["Z"], lw=1.4, label=f"mpsfloat l0 = {c['spacing'] * 1000:g} mm "
                f"({c['summary']['particles']} particles)")
    _, mm = M.read_reference(REF_MM)
    _, ko = M.read_reference(REF_KO)
    _, kom = M.read_reference(REF_KO_MPS)
    ax.plot(mm["T"], mm["Z"], "ks", mfc="none", label="Martin & Moyce 1952, experiment (n²=2, table)")
    ax.plot(ko["T"], ko["Z"], "r^", mfc="none", label="Koshizuka & Oka 1996, experiment (digitised)")
    ax.plot(kom["T"], kom["Z"], "--", color="gray", label="Koshizuka & Oka 1996, MPS computation (digitised)")
    ax.axhline(Z_CUT, color="k", lw=0.6, ls=":")
    ax.text(0.02, Z_CUT - 0.12, f"Z = {Z_CUT}: end of comparison (far wall at Z = 4)",
            fontsize=8, transform=ax.get_yaxis_transform())
    ax.set_xlabel("T = t √(2g/L)")
    ax.set_ylabel("Z = x_front / L")
    ax.set_xlim(0, max(c["T"][-1] for c in dam))
    ax.set_ylim(0.9, 4.2)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    ax.set_title("2D dam break, surge front (L = 0.146 m, no time shift)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_column(dam, path):
    fig, ax = plt.subplots(figsize=(7, 5))
    for c in dam:
        ax.plot(c["tau"], c["eta"], lw=1.4, label=f"mpsfloat l0 = {c['spacing'] * 1000:g} mm")
    _, ref = M.read_reference(REF_COL)
    ax.plot(ref["tau"], ref["eta"], "ks", mfc="none", label="Martin & Moyce 1952, experiment (n²=2, table)")
    ax.set_xlabel("τ = t √(g/L)")
    ax.set_ylabel("η = h / (2L), column height at the back wall")
    ax.set_xlim(0, max(c["tau"][-1] for c in dam) + 0.2)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("2D dam break, residual column (no time shift)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_error_walltime(dam, hyd, path):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.5))
    w = [c["summary"]["wall_time_s"] for c in dam]
    a1.loglog(w, [c["mm"]["rms"] for c in dam], "ko-", label="RMS vs Martin & Moyce")
    a1.loglog(w, [c["ko"]["rms"] for c in dam], "r^-", label="RMS vs K&O experiment")
    a1.loglog(w, [c["mm"]["rms_shift"] for c in dam], "ks:", mfc="none", label="RMS vs M&M, best time shift")
    a1.loglog(w, [c["col"]["rms"] for c in dam], "mD-", label="residual column: RMS of η vs M&M")
    for c, x in zip(dam, w):
        a1.annotate(f"{c['spacing'] * 1000:g} mm", (x, c["mm"]["rms"]), fontsize=8,
                    textcoords="offset points", xytext=(4, 4))
    a1.set_xlabel("wall-clock time [s]")
    a1.set_ylabel("front error in Z = x/L; column error in η = h/(2L)")
    a1.set_title("dam break")
    a1.grid(alpha=0.3, which="both")
    a1.legend(fontsize=8)
    w = [c["summary"]["wall_time_s"] for c in hyd]
    a2.loglog(w, [c["e_avg"] for c in hyd], "bo-", label="(a) interior, time-averaged p: RMS/(ρgH)")
    a2.loglog(w, [c["e_inst_last"] for c in hyd], "bs:", mfc="none", label="(a) same, one snapshot")
    a2.loglog(w, [abs(c["e_probe"]) for c in hyd], "g^-", label="(b) |bottom probe mean error| / ρg(H-y)")
    for c, x in zip(hyd, w):
        a2.annotate(f"{c['spacing'] * 1000:g} mm", (x, c["e_avg"]), fontsize=8,
                    textcoords="offset points", xytext=(4, 4))
    M.finish_axes(a2, "wall-clock time [s]", "relative pressure error", "hydrostatic tank", log=True)
    M.save_figure(fig, path, 120)


def plot_hydro(hyd, args, path):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.5))
    for c in hyd:
        y, p = c["profile"]
        a1.plot(p / c["pH"], (y - c["y_bed"]) / c["H"], ".", ms=3, label=f"l0 = {c['spacing'] * 1000:g} mm")
    yy = np.linspace(0, 1, 10)
    a1.plot(1 - yy, yy, "k-", lw=1, label="ρg(H - y)")
    a1.set_xlabel("time-averaged p / (ρgH)")
    a1.set_ylabel("y / H")
    a1.set_title(f"interior fluid, mean over t ∈ [{args.window[0]:g}, {args.window[1]:g}] s")
    a1.grid(alpha=0.3)
    a1.legend(fontsize=8)
    for c in hyd:
        t, pb = c["series"]
        a2.plot(t, pb / c["pb_ref"], lw=0.6, label=f"l0 = {c['spacing'] * 1000:g} mm")
    a2.axhline(1, color="k", lw=1)
    a2.axvspan(args.window[0], args.window[1], color="gray", alpha=0.1)
    a2.set_xlabel("t [s]")
    a2.set_ylabel("bottom_p / ρg(H - y_probe)")
    a2.set_title("bottom probe (shaded: averaging window)")
    a2.set_ylim(0, 2)
    a2.grid(alpha=0.3)
    a2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def front_difference(a, b):
    """The 3D front minus the 2D one (Z) at the 2D run's samples up to both runs' T_cut: (RMS, mean)."""
    T_end = min(a["T_cut"], b["T_cut"])
    sel = b["T"] <= T_end
    d = np.interp(b["T"][sel], a["T"], a["Z"]) - b["Z"][sel]
    return float(np.sqrt(np.mean(d ** 2))), float(np.mean(d))


def plot_3d(dam3, twin, path):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.8))
    for k, (c, d) in enumerate(zip(dam3, twin)):
        col = f"C{k}"
        a1.plot(c["T"], c["Z"], "-", color=col, lw=1.4, label=f"3D, l0 = {c['spacing'] * 1000:g} mm")
        a1.plot(d["T"], d["Z"], "--", color=col, lw=1.0, label=f"2D, l0 = {d['spacing'] * 1000:g} mm")
    _, mm = M.read_reference(REF_MM)
    _, ko = M.read_reference(REF_KO)
    a1.plot(mm["T"], mm["Z"], "ks", mfc="none", label="Martin & Moyce 1952, experiment")
    a1.plot(ko["T"], ko["Z"], "r^", mfc="none", label="Koshizuka & Oka 1996, experiment")
    a1.axhline(Z_CUT, color="k", lw=0.6, ls=":")
    a1.set_xlim(0, max(c["T"][-1] for c in dam3))
    a1.set_ylim(0.9, 4.2)
    M.finish_axes(a1, "T = t √(2g/L)", "Z = x_front / L", "surge front, 3D (solid) and 2D (dashed), no time shift", 0)
    a1.legend(fontsize=7, loc="lower right")
    for cases, mark, lab in ((dam3, "o-", "3D"), (twin, "s--", "2D")):
        w = [c["summary"]["wall_time_s"] for c in cases]
        a2.loglog(w, [c["mm"]["rms"] for c in cases], "k" + mark, mfc="none" if lab == "2D" else None,
                  label=f"{lab}: front RMS vs Martin & Moyce")
        a2.loglog(w, [c["col"]["rms"] for c in cases], "m" + mark, mfc="none" if lab == "2D" else None,
                  label=f"{lab}: residual column RMS of η")
        for c, x in zip(cases, w):
            a2.annotate(f"{c['spacing'] * 1000:g} mm", (x, c["mm"]["rms"]), fontsize=7,
                        textcoords="offset points", xytext=(4, 4))
    M.finish_axes(a2, "wall-clock time [s]", "error (Z = x/L; η = h/(2L))", "error against run time", 7, log=True)
    M.save_figure(fig, path, 120)


# ------------------------------------------------------------------ report
def spacings(cases):
    return ", ".join(f"{c['spacing']:g}" for c in cases)


def order(e_coarse, e_fine, h_coarse, h_fine):
    if not (e_coarse > 0 and e_fine > 0):
        return "n/a"
    return f"{np.log(e_coarse / e_fine) / np.log(h_coarse / h_fine):.2f}"


def report(args, dam, hyd, dam3, twin, twinw, mach, path, imgrel):
    F = M.fmt
    L = []
    P = L.append
    P("# Validation\n")
    P("Generated by `scripts/validate` (" + ("`--quick`, reduced cases" if args.quick else "full cases")
      + "); every number below comes from the runs it made. Do not edit by hand: rerun the script.\n")
    P(M.md_table(["machine", "value"], [
        ["CPU (`lscpu`)", mach["cpu"]], ["cores (`nproc`)", mach["nproc"]], ["date", mach["date"]],
        ["ranks", args.ranks], ["git revision", f"`{mach['git']}`"], ["MPI", mach["mpi"]],
        ["PETSc", dam[0]["summary"].get("petsc_version", "?").strip()],
        ["solver revision in summary.json", f"`{dam[0]['summary'].get('git_revision', '?')}`"]]))
    runs = dam + hyd + dam3 + twin + twinw
    P("\n" + M.revisions_note([c["summary"] for c in runs]))
    oc = [c["summary"].get("_other_cores", np.nan) for c in runs]
    P("\nThe machine is shared (2 cores, other jobs run at the same time), so wall times are indicative. "
      "CPU used by other jobs during each run (busy CPU of the machine minus our run's, per second of wall "
      "time), in the order of the tables: " + ", ".join(F(x, ".2f") for x in oc) + " cores.\n")

    # dam break
    _, mm = M.read_reference(REF_MM)
    P("## 1. Dam break, surge front\n")
    P(f"Scene `{DAM_SCENE}`: the Koshizuka & Oka (1996) column, L = {dam[0]['L']:g} m wide and 2L high, "
      f"in a tank 4L wide, inviscid, collision model on, runs to t = {args.dam_end:g} s with "
      f"`-spacing` {spacings(dam)} on {args.ranks} ranks. "
      "The probe `front_x` is the leading edge of the connected fluid (particles with n ≥ 0.5 n0, plus l0/2). "
      "Normalisation as in both references: T = t √(2g/L), Z = x/L with L the column width.\n")
    P(f"References (`{os.path.relpath(M.REFERENCE, M.ROOT)}/`, copies of the project's shared reference data), "
      "their own header lines quoted:\n")
    for name in (REF_MM, REF_KO, REF_KO_MPS):
        com, _ = M.read_reference(name)
        P(f"* `{name}`:")
        for line in com:
            P(f"  > {line}")
    P("")
    P(f"Error = Z_sim(T) − Z_ref(T), Z_sim linearly interpolated at each reference time, over the reference "
      f"points with T ≤ T_cut, the time at which the simulated front reaches Z = {Z_CUT} (before it meets the "
      "far wall at Z = 4). **No time shift** is applied in the RMS and max columns. Martin & Moyce's times carry "
      "a gate-opening offset, so the column *RMS, best shift* gives, separately, the RMS after moving the "
      f"simulated curve by the constant ΔT (searched in [−{SHIFT_RANGE}, {SHIFT_RANGE}], positive = simulation "
      "later) that minimises it on the same points; it is not used anywhere else.\n")
    rows = []
    for c in dam:
        s = c["summary"]
        rows.append([f"{c['spacing']:g}", s["particles"], s["steps"], F(s["wall_time_s"]),
                     F(c["Z0"], ".3f"), F(c["T_cut"], ".3f") + ("" if c["reached"] else " (not reached)"),
                     f"{F(c['mm']['rms'], '.3f')} ({c['mm']['n']})", F(c["mm"]["max"], "+.3f"),
                     f"{F(c['mm']['rms_shift'], '.3f')} (ΔT = {c['mm']['shift']:+.2f})",
                     f"{F(c['ko']['rms'], '.3f')} ({c['ko']['n']})", F(c["ko"]["max"], "+.3f"),
                     f"{F(c['ko']['rms_shift'], '.3f')} (ΔT = {c['ko']['shift']:+.2f})", s["status"]])
    # the paper's own MPS curve through the same measure, for context
    _, kom = M.read_reference(REF_KO_MPS)
    Tk, Zk = kom["T"], kom["Z"]
    ia = np.nonzero(Zk >= Z_CUT)[0]
    Tk_cut = float(Tk[ia[0] - 1] + (Z_CUT - Zk[ia[0] - 1]) * (Tk[ia[0]] - Tk[ia[0] - 1]) / (Zk[ia[0]] - Zk[ia[0] - 1])) \
        if ia.size and ia[0] > 0 else float(Tk[-1])
    km = {k: front_errors(Tk, Zk, M.read_reference(n)[1]["T"], M.read_reference(n)[1]["Z"], Tk_cut)
          for k, n in (("mm", REF_MM), ("ko", REF_KO))}
    rows.append(["K&O 1996 MPS curve (digitised computation)", "", "", "", F(float(Zk[0]), ".3f"), F(Tk_cut, ".3f"),
                 f"{F(km['mm']['rms'], '.3f')} ({km['mm']['n']})", F(km["mm"]["max"], "+.3f"),
                 f"{F(km['mm']['rms_shift'], '.3f')} (ΔT = {km['mm']['shift']:+.2f})",
                 f"{F(km['ko']['rms'], '.3f')} ({km['ko']['n']})", F(km["ko"]["max"], "+.3f"),
                 f"{F(km['ko']['rms_shift'], '.3f')} (ΔT = {km['ko']['shift']:+.2f})", ""])
    P(M.md_table(["spacing [m]", "particles", "steps", "wall time [s]", "Z_sim(0)", "T_cut",
                  "RMS vs M&M (points)", "max err vs M&M", "RMS vs M&M, best shift",
                  "RMS vs K&O exp (points)", "max err vs K&O exp", "RMS vs K&O, best shift", "status"], rows))
    P("\n*max err* is the signed error of largest magnitude (positive: the simulated front is ahead). The last "
      "row puts K&O's own digitised MPS curve through the same measure (its T_cut where it reaches Z = 3.9). Z_sim(0) is the initial front: the lattice "
      "places the last particle column within l0/2 of x = L, so Z_sim(0) differs from 1 by O(l0/L).\n")
    if len(dam) > 1:
        o = [f"{dam[i]['spacing']:g} → {dam[i + 1]['spacing']:g} m: "
             f"{order(dam[i]['mm']['rms'], dam[i + 1]['mm']['rms'], dam[i]['spacing'], dam[i + 1]['spacing'])} (M&M), "
             f"{order(dam[i]['ko']['rms'], dam[i + 1]['ko']['rms'], dam[i]['spacing'], dam[i + 1]['spacing'])} (K&O)"
             for i in range(len(dam) - 1)]
        P("Observed order of the RMS error between successive resolutions, log(e1/e2)/log(h1/h2): "
          + "; ".join(o) + ". The references are experiments (and carry their own scatter, gate "
          "opening, ~0.02–0.05 in Z), so the error is not expected to vanish with l0.\n")
    P(f"![front position](img/{imgrel['front']})\n")

    P("### Residual column at the back wall\n")
    com, _ = M.read_reference(REF_COL)
    P("The probe `column_eta`: the highest fluid particle (plus l0/2) within l0/2 of x = 6 mm from the back "
      "wall (the first column of particles at 16 and 8 mm, the second at 4 mm, the third and fourth at 2 mm). "
      "Normalised as the "
      "reference: τ = t √(g/L), η = h/(2L). "
      f"Reference `{REF_COL}`:\n")
    for line in com:
        P(f"  > {line}")
    P("")
    P("Error = η_sim(τ) − η_ref(τ) at the reference points up to the end of the run, no time shift (the last "
      "point stands at the run's end, so a shifted curve cannot be compared on the same points).\n")
    rows = [[f"{c['spacing']:g}", F(c["summary"]["wall_time_s"]), F(float(c["eta"][0]), ".3f"),
             f"{F(c['col']['rms'], '.3f')} ({c['col']['n']}, τ ≤ {c['col']['T_last']:.2f})", F(c["col"]["max"], "+.3f"),
             F(c["col"]["bias"], "+.3f")] for c in dam]
    P(M.md_table(["spacing [m]", "wall time [s]", "η_sim(0)", "RMS vs M&M (points)", "max err", "mean err"], rows))
    P("\n*max err* is the signed error of largest magnitude (positive: the simulated column stands higher).\n")
    P(f"![residual column](img/{imgrel['column']})\n")

    # hydrostatic
    h0 = hyd[0]
    P("## 2. Hydrostatic tank\n")
    P(f"Scene `{HYD_SCENE}`: water H = {h0['H']:g} m deep at rest in a tank, ν = 1e-6 m²/s, runs to "
      f"t = {args.hyd_end:g} s with snapshots every {args.hyd_interval:g} s (every step while dt is the scene's "
      "dt_max: the whole tank's pressure swings by 10 % of hydrostatic and more (the std/ref column below), and until session 33 a mean over "
      "the snapshots of every tenth step moved (a) by up to 2 % of ρgH between runs of the same physics), `-spacing` "
      f"{spacings(hyd)}, {args.ranks} ranks. Standard MPS pressure is noisy, "
      f"so the errors use time averages over the settled window t ∈ [{args.window[0]:g}, {args.window[1]:g}] s:\n")
    P(f"* **(a)** per-particle time average of the pressure (and of the position) of each fluid particle over "
      f"the snapshots in the window; *interior* particles are those whose mean position is more than "
      f"{MARGIN} l0 below the initial surface y = H and more than {MARGIN} l0 from both side walls (the bed is "
      "included). Error = RMS over them of p̄ − ρg(H − ȳ), divided by ρgH. *bias* is the mean of the same "
      "difference over ρgH. The *one snapshot* columns are the same RMS with instantaneous values (last "
      "snapshot of the window, and the mean of the per-snapshot RMS over the window), to show the noise.\n"
      f"* **(b)** the time mean (dt-weighted, every step in the window) of the probe `bottom_p` (kernel average "
      f"of fluid and wall pressure at (0.15, {h0['y_probe']:g}) m) against ρg(H − y_probe), y_probe = "
      f"{h0['y_probe']:g} m: relative error (mean − ref)/ref, and the standard deviation of the probe over "
      "the window divided by ref.\n")
    P("(a), interior pressure:\n")
    rows = []
    for c in hyd:
        s = c["summary"]
        rows.append([f"{c['spacing']:g}", s["particles"], s["steps"], F(s["wall_time_s"]), c["nsnap"],
                     c["ninterior"], F(100 * c["e_avg"], ".2f") + " %", F(100 * c["bias"], "+.2f") + " %",
                     F(100 * c["e_inst_last"], ".1f") + " %", F(100 * c["e_inst_mean"], ".1f") + " %",
                     s["status"]])
    P(M.md_table(["spacing [m]", "particles", "steps", "wall time [s]", "snapshots in window",
                  "interior particles", "(a) RMS, time-averaged", "(a) bias, time-averaged",
                  "(a) RMS one snapshot (last)", "(a) RMS one snapshot (mean over window)",
                  "status"], rows))
    P("\n(b), bottom probe, and how settled the tank is:\n")
    rows = []
    for c in hyd:
        rows.append([f"{c['spacing']:g}", F(c["pb_mean"], ".1f"), F(c["pb_ref"], ".1f"),
                     F(100 * c["e_probe"], "+.2f") + " %", F(100 * c["pb_std"] / c["pb_ref"], ".1f") + " %",
                     F(100 * c["pb_std_early"] / c["pb_ref"], ".1f") + " %", F(c["level_mean"], ".4f"), F(c["vrms"], ".3f"), F(c["vmax"], ".3f")])
    P(M.md_table(["spacing [m]", "(b) bottom_p time mean [Pa]", "ρg(H−y_probe) [Pa]", "(b) error",
                  "(b) std/ref", "std/ref for t ∈ [0.1, 0.3] s", "level_eta mean [m]", "RMS fluid speed [m/s]", "max fluid speed [m/s]"], rows))
    P(f"\n*level_eta* is the free-surface gauge at x = 0.155 m (initial surface H = {h0['H']:g} m); the RMS and "
      "largest fluid speed over the snapshots of the window show how settled the tank is (at rest both are 0; "
      "for scale, √(g l0) is 0.22–0.44 m/s at these spacings).\n")
    P("The spread of `bottom_p` grows from " + ", ".join(
        f"{100 * c['pb_std_early'] / c['pb_ref']:.1f} %" for c in hyd) + " of the reference in t ∈ [0.1, 0.3] s to "
      + ", ".join(f"{100 * c['pb_std'] / c['pb_ref']:.1f} %" for c in hyd)
      + f" in the averaging window (l0 = {spacings(hyd)} m): the tank does not stay quiet; the right panel of the "
      "figure shows when the noise sets in.\n")
    if len(hyd) > 1:
        o = [f"{hyd[i]['spacing']:g} → {hyd[i + 1]['spacing']:g} m: "
             f"{order(hyd[i]['e_avg'], hyd[i + 1]['e_avg'], hyd[i]['spacing'], hyd[i + 1]['spacing'])} (a), "
             f"{order(abs(hyd[i]['e_probe']), abs(hyd[i + 1]['e_probe']), hyd[i]['spacing'], hyd[i + 1]['spacing'])} (b)"
             for i in range(len(hyd) - 1)]
        P("Observed order between successive resolutions: " + "; ".join(o) + ".\n")
    P(f"![hydrostatic pressure](img/{imgrel['hydro']})\n")

    P("## 3. Dam break in 3D\n")
    P(f"Scene `{DAM3_SCENE}`: the same column (L = {dam3[0]['L']:g} m, 2L high) extruded across a tank "
      "0.1 m wide, with the 2D scene's numerics (inviscid, collision model, Courant 0.2, dt_max 1 ms, the same "
      "radii) but its own walls: 2 wall and 2 dummy layers on every side (the 2D scene: 1 and 3), and the wall "
      "clamp, which `wall_clamp: auto` turns on in 3D and leaves off in this 2D scene. The flow is "
      "two-dimensional, so the experiment's front and column are the reference as in 2D; the side walls are "
      "frictionless, as MPS walls are without viscosity. Runs to "
      f"t = {args.dam_end:g} s with `-spacing` {spacings(dam3)} on {args.ranks} ranks, the column's gauge "
      "(`column`) placed on the tank's mid-span. Beside each, two 2D runs at the same spacing: the 2D scene as "
      "it is (section 1's), and the same with the 3D scene's walls (`"
      + " ".join(f"-{k} {v}" for k, v in WALLS_3D.items()) + "`). Errors as in "
      "section 1 (front: no time shift, up to T_cut; column: up to the run's end). *3D − 2D* is the RMS "
      "difference of the 3D front and a 2D one in Z at the 2D run's samples up to the earlier T_cut, and in "
      "brackets its mean (positive: 3D ahead); against the 2D run with the same walls it is what the third "
      "dimension's operators (kernel sums over a sphere, walls on four sides) change.\n")
    rows = []
    for c, d, e in zip(dam3, twin, twinw):
        s3, s2 = c["summary"], d["summary"]
        dd, de = front_difference(c, d), front_difference(c, e)
        rows.append([f"{c['spacing']:g}", s3["particles"], s3["steps"], F(s3["wall_time_s"]), F(c["T_cut"], ".3f"),
                     f"{F(c['mm']['rms'], '.3f')} ({c['mm']['n']})",
                     f"{F(c['mm']['rms_shift'], '.3f')} (ΔT = {c['mm']['shift']:+.2f})",
                     f"{F(c['ko']['rms'], '.3f')} ({c['ko']['n']})", F(c["col"]["rms"], ".3f"),
                     s2["particles"], F(s2["wall_time_s"]), f"{F(d['mm']['rms'], '.3f')} ({d['mm']['n']})",
                     f"{F(d['mm']['rms_shift'], '.3f')} (ΔT = {d['mm']['shift']:+.2f})", F(d["col"]["rms"], ".3f"),
                     f"{F(e['mm']['rms'], '.3f')} ({e['mm']['n']})", F(e["col"]["rms"], ".3f"),
                     f"{dd[0]:.3f} ({dd[1]:+.3f})", f"{de[0]:.3f} ({de[1]:+.3f})",
                     " / ".join(x["summary"]["status"] for x in (c, d, e))])
    P(M.md_table(["spacing [m]", "3D: particles", "steps", "wall time [s]", "T_cut", "RMS vs M&M (points)",
                  "RMS vs M&M, best shift", "RMS vs K&O exp (points)", "column RMS vs M&M",
                  "2D: particles", "wall time [s]", "RMS vs M&M", "RMS vs M&M, best shift", "column RMS vs M&M",
                  "2D, 3D's walls: RMS vs M&M", "column RMS vs M&M",
                  "3D − 2D front RMS (mean)", "3D − 2D with 3D's walls", "status 3D / 2D / 2D, 3D's walls"], rows))
    P("\nK&O's own MPS curve reads " + F(km["mm"]["rms"], ".3f") + " against Martin & Moyce and "
      + F(km["ko"]["rms"], ".3f") + " against their experiment over its window (section 1's last row).\n")
    if len(dam3) > 1:
        o = [f"{dam3[i]['spacing']:g} → {dam3[i + 1]['spacing']:g} m: "
             f"{order(dam3[i]['mm']['rms'], dam3[i + 1]['mm']['rms'], dam3[i]['spacing'], dam3[i + 1]['spacing'])}"
             for i in range(len(dam3) - 1)]
        P("Observed order of the 3D front's RMS error against Martin & Moyce: " + "; ".join(o) + ". As in 2D "
          "the unshifted error is mostly a time offset (the best shift leaves "
          f"{min(c['mm']['rms_shift'] for c in dam3):.3f}-{max(c['mm']['rms_shift'] for c in dam3):.3f}), so "
          "these orders say little.\n")
    P(f"![3D dam break](img/{imgrel['dam3d']})\n")

    P("## 4. Error against cost\n")
    P(f"![error vs wall time](img/{imgrel['cost']})\n")
    P("Wall time is `wall_time_s` of summary.json (time loop only, set-up excluded), on "
      f"{args.ranks} ranks of the machine above.\n")
    P("## Reproduce\n")
    P("```\nscripts/validate            # full cases (about 12 minutes on a quiet machine; the 5 mm 3D dam break is the longest)\n"
      "scripts/validate --quick    # small cases, report under out/validate_quick/docs\n"
      "scripts/validate --reuse    # rebuild the report from finished runs in out/validate\n```\n")
    P("Runs made:\n")
    P("```")
    for c in runs:
        P(c["summary"].get("_command") or open(os.path.join(c["out"], "command.txt")).read().strip())
    P("```\n")
    with open(path, "w") as f:
        f.write("\n".join(L))


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="small cases (minutes), report outside docs/")
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--workdir", help="run directories (default out/validate[_quick])")
    ap.add_argument("--docs", help="where validation.md and img/ go (default docs/, or WORKDIR/docs with --quick)")
    ap.add_argument("--reuse", action="store_true", help="reuse finished runs made with the same command")
    args = ap.parse_args()
    if args.quick:
        dam_sp, hyd_sp, dam3_sp = [0.016, 0.008], [0.03, 0.02], [0.02, 0.014]
        args.dam_end, args.hyd_end, args.hyd_interval, args.window = 0.3, 1.0, 0.02, (0.5, 1.0)
    else:
        dam_sp, hyd_sp, dam3_sp = [0.008, 0.004, 0.002], [0.02, 0.01, 0.005], [0.01, 0.007, 0.005]
        # a snapshot every step (the scene's dt_max): the tank's pressure swings by 10 % of hydrostatic
        # and more, and a mean of every tenth step moved by up to 2 % of rho g H between runs
        args.dam_end, args.hyd_end, args.hyd_interval, args.window = 0.3, 2.0, 0.002, (1.0, 2.0)
    args.workdir = os.path.abspath(args.workdir or os.path.join(M.ROOT, "out", "validate_quick" if args.quick else "validate"))
    docs = os.path.abspath(args.docs or (os.path.join(args.workdir, "docs") if args.quick else os.path.join(M.ROOT, "docs")))
    os.makedirs(os.path.join(docs, "img"), exist_ok=True)
    os.makedirs(args.workdir, exist_ok=True)
    mach = M.machine()

    dam = [dam_case(args, s) for s in dam_sp]
    hyd = [hydro_case(args, s) for s in hyd_sp]
    dam3 = [dam_case(args, s, COLUMN_3D, DAM3_SCENE, "dam3d") for s in dam3_sp]
    twin = [dam_case(args, s, name="dam2d") for s in dam3_sp]
    twinw = [dam_case(args, s, WALLS_3D, name="dam2d_walls3d") for s in dam3_sp]
    imgs = {"front": "validation_front.png", "column": "validation_column.png", "hydro": "validation_hydrostatic.png",
            "cost": "validation_error_vs_walltime.png", "dam3d": "validation_dam_break_3d.png"}
    plot_front(dam, os.path.join(docs, "img", imgs["front"]))
    plot_column(dam, os.path.join(docs, "img", imgs["column"]))
    plot_hydro(hyd, args, os.path.join(docs, "img", imgs["hydro"]))
    plot_error_walltime(dam, hyd, os.path.join(docs, "img", imgs["cost"]))
    plot_3d(dam3, twin, os.path.join(docs, "img", imgs["dam3d"]))
    report(args, dam, hyd, dam3, twin, twinw, mach, os.path.join(docs, "validation.md"), imgs)
    M.log(f"wrote {os.path.join(docs, 'validation.md')} and {len(imgs)} images in {os.path.join(docs, 'img')}")
    for c in dam:
        M.log(f"dam {c['spacing']:g}: RMS vs M&M {c['mm']['rms']:.3f}, vs K&O {c['ko']['rms']:.3f}, "
              f"column {c['col']['rms']:.3f}, wall {c['summary']['wall_time_s']:.1f} s")
    for c, d, e in zip(dam3, twin, twinw):
        M.log(f"dam 3D {c['spacing']:g}: RMS vs M&M {c['mm']['rms']:.3f} (2D {d['mm']['rms']:.3f}), column "
              f"{c['col']['rms']:.3f} (2D {d['col']['rms']:.3f}), 3D - 2D {front_difference(c, d)[0]:.3f}, "
              f"with the 3D walls {front_difference(c, e)[0]:.3f}, wall {c['summary']['wall_time_s']:.1f} s")
    for c in hyd:
        M.log(f"hydro {c['spacing']:g}: (a) {100 * c['e_avg']:.2f} % (one snapshot {100 * c['e_inst_last']:.1f} %), "
              f"(b) {100 * c['e_probe']:+.2f} %, wall {c['summary']['wall_time_s']:.1f} s")
    bad = [c for c in dam + hyd + dam3 + twin + twinw if c["summary"]["status"] != "ok"]
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
