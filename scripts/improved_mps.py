#!/usr/bin/env python3
"""Improved-MPS remedies measured against standard MPS on the same cases
(issue 4, DESIGN.md section 4): the hydrostatic tank (pressure noise at the
bottom probe after settling, how far from rest), the 2D dam break (front
against Martin & Moyce, peak impact pressure on the far wall and its timing,
the wall pressure's step-to-step noise, mechanical energy against time) and
the held floating box (vertical fluid force against its weight). Writes
DOCS/improved_mps.md and DOCS/img/improved_*.png; every number comes from
the runs this script makes (or reuses with --reuse)."""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402
import validate as V  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# name -> (options, what it is)
VARIANTS = {
    "standard": ({}, "K&O 1996: number-density source (relaxation 0.2), gradient with P_min, standard Laplacian"),
    "mixed": ({"source": "mixed"}, "mixed source, gamma = 0.01 (Tanaka & Masunaga 2010)"),
    "hs": ({"source": "hs"}, "higher-order source Dn/Dt (Khayyer & Gotoh 2009)"),
    "ecs": ({"source": "ecs"}, "hs + error-compensating terms (Khayyer & Gotoh 2011)"),
    "sym": ({"gradient": "symmetric"}, "momentum-conserving gradient (P_i + P_j), in place of CMPS (Khayyer & Gotoh 2008)"),
    "hl": ({"laplacian": "hl"}, "higher-order Laplacian (Khayyer & Gotoh 2010), lattice-normalised"),
    "shift": ({"shifting": 0.05}, "particle shifting, C = 0.05 (Xu et al. 2009)"),
    "mixed+sym": ({"source": "mixed", "gradient": "symmetric"}, "mixed source and symmetric gradient"),
    "shift+sym": ({"shifting": 0.05, "gradient": "symmetric"}, "shifting and symmetric gradient"),
    "ecs+sym+hl": ({"source": "ecs", "gradient": "symmetric", "laplacian": "hl"}, "the K&G set: ecs, symmetric gradient, hl"),
    "ecs+sym+hl+shift": ({"source": "ecs", "gradient": "symmetric", "laplacian": "hl", "shifting": 0.05},
                         "the K&G set with shifting"),
}
QUICK = ["standard", "shift", "sym"]
HYD_SCENE, DAM_SCENE, BOX_SCENE = "input/hydrostatic_2d.yaml", "input/dam_break_2d.yaml", "input/floating_box_2d.yaml"


def run(args, scene, tag, variant, opts):
    out = os.path.join(args.workdir, f"{tag}_{variant}")
    o = dict(M.STANDARD, **VARIANTS[variant][0])  # each variant against standard MPS, whatever the scene sets
    o.update(opts)
    s = M.run_mps(scene, out, args.ranks, o, reuse=args.reuse, logfile=out + ".log")
    return out, s


def hydro(args, variant, spacing):
    out, s = run(args, HYD_SCENE, f"hydro_{spacing:g}", variant, {"spacing": spacing, "end_time": args.hyd_end})
    ser = M.read_series(out)
    H, pH = 0.3, 1000 * 9.81 * 0.3
    t = ser["t"]
    m = t >= args.hyd_end / 2
    pb = ser["bottom_p"][m] / pH
    exact = (H - 0.005) / H  # the probe sits l0/2 above the bed at 10 mm; kernel-averaged there
    return {"status": s["status"], "wall": s["wall_time_s"], "its": s["mean_ksp_its"],
            "p_mean": float(pb.mean()), "p_std": float(pb.std()), "p_exact": exact,
            "ke": float(ser["fluid_kinetic"][m].mean()), "t": t, "pb": ser["bottom_p"] / pH, "summary": s}


def dam(args, variant, spacing):
    out, s = run(args, DAM_SCENE, f"dam_{spacing:g}", variant,
                 {"spacing": spacing, "end_time": args.dam_end, "output_interval": 0.05})
    ser = M.read_series(out)
    L, g, H = 0.146, 9.81, 0.292
    t, x = ser["t"], ser["front_x"]
    ok = np.isfinite(x)
    T, Z = t[ok] * np.sqrt(2 * g / L), x[ok] / L
    above = np.nonzero(Z >= V.Z_CUT)[0]
    T_cut = float(T[above[0]]) if above.size else float(T[-1])
    _, ref = M.read_reference(V.REF_MM)
    fe = V.front_errors(T, Z, ref["T"], ref["Z"], T_cut)
    p = ser["wall_p"] / (1000 * g * H)
    ps = M.moving_average(t, ser["wall_p"], 0.005) / (1000 * g * H)
    k = int(np.argmax(ps))
    w = (t > 0.3) & (t < min(0.6, t[-1]))
    noise = float(np.std((p - ps)[w])) if w.any() else np.nan
    E = ser["fluid_energy"]
    E_rest = 1000 * g * (L * H) * (L * H / 0.584) / 2  # column spread over the tank at rest
    avail = E[0] - E_rest
    rise = float(np.max(np.maximum.accumulate(E) - E[0]) / avail)
    inc = float(np.max(np.diff(E)) / avail)
    return {"status": s["status"], "message": s.get("message", ""), "wall": s["wall_time_s"], "its": s["mean_ksp_its"],
            "front_rms": fe["rms"], "pmax": float(ps[k]), "t_pmax": float(t[k]), "pmax_raw": float(p.max()),
            "noise": noise, "E_loss": float((E[0] - E[-1]) / avail), "E_rise": rise, "E_step": inc,
            "t": t, "E": (E - E_rest) / avail, "p": p, "ps": ps, "T": T, "Z": Z, "summary": s}


def held_box(args, variant, spacing):
    out, s = run(args, BOX_SCENE, f"box_{spacing:g}", variant,
                 {"spacing": spacing, "end_time": args.box_end, "bodies_0_fix": "x,z,roll"})
    ser = M.read_series(out)
    mg = 500 * 0.2 * 0.1 * 9.81
    t = ser["t"]
    m = t >= args.box_end / 2
    f = ser["box_fz"] / mg
    return {"status": s["status"], "wall": s["wall_time_s"], "f_mean": float(f[m].mean()), "f_std": float(f[m].std()),
            "t": t, "f": f, "summary": s}


def plots(args, hyd, dm, box, names):
    fig, ax = plt.subplots(2, 2, figsize=(12, 8))
    for n in names:
        d = dm[n]
        ax[0, 0].plot(d["t"], d["E"], label=n)
        ax[0, 1].plot(d["t"], d["ps"], label=n)
        h = hyd[n]
        ax[1, 0].plot(h["t"], h["pb"], lw=0.6, label=n)
        b = box[n]
        ax[1, 1].plot(b["t"], b["f"], lw=0.6, label=n)
    ax[0, 0].set(xlabel="t [s]", ylabel="(E - E_rest) / (E0 - E_rest)", title=f"dam break, l0 = {args.dam_spacing[-1] * 1e3:g} mm: mechanical energy")
    ax[0, 1].set(xlabel="t [s]", ylabel="p / (rho g H), 5 ms average", title="far-wall pressure near the bed")
    ax[1, 0].set(xlabel="t [s]", ylabel="p / (rho g H)", title=f"hydrostatic tank, l0 = {args.hyd_spacing * 1e3:g} mm: bottom probe")
    ax[1, 1].set(xlabel="t [s]", ylabel="F_z / (m g)", title=f"held floating box, l0 = {args.box_spacing * 1e3:g} mm")
    ax[1, 0].set_ylim(0.5, 1.5)
    ax[1, 1].set_ylim(0, 2)
    for a in ax.flat:
        a.grid(alpha=0.3)
    ax[0, 0].legend(fontsize=7)
    fig.tight_layout()
    path = os.path.join(args.docs, "img", "improved_mps.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return os.path.relpath(path, args.docs)


def report(args, hyd, dm, box, names):
    mach = M.machine()
    img = plots(args, hyd, dm, box, names)
    fine, coarse = args.dam_spacing[-1], args.dam_spacing[0]
    rows = []
    for n in names:
        h, b = hyd[n], box[n]
        dc, df = dm[(n, coarse)], dm[(n, fine)]
        st = "" if all(x["status"] == "ok" for x in (h, b, dc, df)) else " (" + ", ".join(
            f"{k}: {x['status']}" for k, x in (("hydro", h), ("box", b), ("dam", df), ("dam coarse", dc)) if x["status"] != "ok") + ")"
        rows.append([f"`{n}`{st}", M.fmt(h["p_std"], ".4f"), M.fmt(h["p_mean"] - h["p_exact"], "+.3f"), M.fmt(h["ke"], ".3g"),
                     f"{M.fmt(dc['front_rms'], '.3f')} / {M.fmt(df['front_rms'], '.3f')}",
                     f"{M.fmt(df['pmax'], '.2f')} at {M.fmt(df['t_pmax'], '.3f')} s", M.fmt(df["noise"], ".3f"),
                     M.fmt(df["E_loss"], ".3f"), M.fmt(df["E_rise"], ".3f"),
                     f"{M.fmt(b['f_mean'] - 1, '+.3f')} ± {M.fmt(b['f_std'], '.3f')}",
                     f"{h['wall']:.1f} / {df['wall']:.1f} / {b['wall']:.1f}"])
    heads = ["variant", "hydro p std", "hydro p bias", "hydro KE [J/m]", f"front RMS {coarse * 1e3:g} / {fine * 1e3:g} mm",
             "impact p_max / rho g H", "wall p noise", "energy lost", "energy rise", "held box F/mg - 1", "wall s (hydro/dam/box)"]
    summaries = [x["summary"] for d in (hyd, box) for x in d.values()] + [x["summary"] for x in dm.values()]
    lines = [
        "# Improved MPS: the remedies measured against standard MPS",
        "",
        "Written by `scripts/improved_mps` from the runs it made; do not edit by hand.",
        f"Machine: {mach['cpu']}, {mach['nproc']} cores; {args.ranks} ranks; {mach['date']}; solver `{mach['git']}`. "
        + M.revisions_note(summaries),
        "",
        "Variants (scene keys `source`, `gradient`, `laplacian`, `shifting`):",
        "",
    ]
    lines += [f"- `{n}`: {VARIANTS[n][1]}" for n in names]
    lines += [
        "",
        "Columns:",
        f"- hydrostatic tank (`{HYD_SCENE}`, l0 = {args.hyd_spacing * 1e3:g} mm, {args.hyd_end:g} s): standard deviation and"
        " bias of the bottom probe's p / (rho g H) over the second half of the run (the exact value is the depth of the"
        " probe), and the mean kinetic energy of the water there (0 at rest);",
        f"- dam break (`{DAM_SCENE}`, {args.dam_end:g} s): RMS of the front Z = x/L against Martin & Moyce (n^2 = 2) up to"
        f" Z = {V.Z_CUT}, at two resolutions; the largest 5 ms average of the far-wall pressure near the bed and when;"
        " its step-to-step noise (standard deviation of p minus its 5 ms average over 0.3-0.6 s, in rho g H);"
        " mechanical energy lost by the end and the largest rise above the initial value, both as fractions of the"
        " energy available (E0 - E_rest, the column spread flat);",
        f"- held floating box (`{BOX_SCENE}` with x, z and roll held, l0 = {args.box_spacing * 1e3:g} mm, {args.box_end:g} s):"
        " vertical fluid force over the second half against the weight, mean and standard deviation;",
        "- wall-clock seconds of the three runs.",
        "",
        M.md_table(heads, rows),
        "",
        f"![energy, wall pressure, hydrostatic probe and held-box force of every variant]({img})",
        "",
    ]
    lines += args.conclusion
    path = os.path.join(args.docs, "improved_mps.md")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    M.log(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help=f"three variants ({', '.join(QUICK)}) at small resolutions")
    ap.add_argument("--variants", nargs="*", help="variants to run (default: all)")
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--workdir", default=os.path.join(M.ROOT, "out", "improved_mps"))
    ap.add_argument("--docs", default=os.path.join(M.ROOT, "docs"))
    ap.add_argument("--reuse", action="store_true", help="reuse earlier runs made with the same command line")
    args = ap.parse_args()
    names = args.variants or (QUICK if args.quick else list(VARIANTS))
    for n in names:
        if n not in VARIANTS:
            ap.error(f"unknown variant '{n}' (known: {', '.join(VARIANTS)})")
    args.hyd_spacing, args.hyd_end = (0.02, 1.0) if args.quick else (0.01, 2.0)
    args.dam_spacing, args.dam_end = ([0.008] if args.quick else [0.008, 0.004]), 0.6
    args.box_spacing, args.box_end = (0.02, 1.0) if args.quick else (0.01, 2.0)
    hyd, dm, box = {}, {}, {}
    for n in names:
        hyd[n] = hydro(args, n, args.hyd_spacing)
        for sp in args.dam_spacing:
            dm[(n, sp)] = dam(args, n, sp)
        dm[n] = dm[(n, args.dam_spacing[-1])]
        box[n] = held_box(args, n, args.box_spacing)
    args.conclusion = []
    concl = os.path.join(args.docs, "improved_mps_conclusion.md")
    if os.path.exists(concl):  # the reading of the numbers, kept by hand beside the generated table
        with open(concl) as f:
            args.conclusion = f.read().splitlines()
    os.makedirs(os.path.join(args.docs, "img"), exist_ok=True)
    report(args, hyd, dm, box, names)


if __name__ == "__main__":
    main()
