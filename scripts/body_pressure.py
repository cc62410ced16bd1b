#!/usr/bin/env python3
"""Which pressure the body force is made of (scene key body_pressure): the
wall particles' own PPE pressure (wall, the paper's eq. 10 as printed) or
the pressure of the fluid next to each surface particle moved
hydrostatically to the body's surface (fluid, the default). Runs the same
cases with both and writes DOCS/body_pressure.md: the held 2D box (force
against the weight and against the hydrostatic force of the level the water
actually stands at), the free 2D box (draft), the box held at 5 deg of heel
(restoring moment), the roll decay (period, damping), the held and free 3D
box. Every number comes from the runs this script makes (reused with
--reuse when the command line is unchanged)."""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402
import validate_bodies as VB  # noqa: E402

MODES = ("wall", "fluid")
BOX2, ROLL2, BOX3 = "input/floating_box_2d.yaml", "input/roll_decay_2d.yaml", "input/floating_box_3d.yaml"
# the 3D box of tests/physics/test_body_3d.py: 0.16 x 0.16 x 0.08 m, density 500, in a 0.4 x 0.4 m tank
SMALL3 = {"walls_0_max": "0.4,0.4,0.25", "fluid_0_max": "0.4,0.4,0.16", "bodies_0_min": "0.12,0.12,0.12",
          "bodies_0_max": "0.28,0.28,0.2", "probes_0_at": "0.05,0.05"}
W3, KEEL3 = 500 * 0.16 * 0.16 * 0.08 * VB.G, 0.12


def cases(quick):
    """(key, scene, options, t0 of the averaging window)"""
    sp2 = (0.02,) if quick else (0.01, 0.005)
    sp3 = (0.02,) if quick else (0.02, 0.01)
    end = (lambda x: 0.3) if quick else (lambda x: x)
    out = []
    for m in MODES:
        for sp in sp2:
            b = {"spacing": sp, "body_pressure": m, "output_interval": 0.5}
            out.append((f"held2_{m}_{sp:g}", BOX2, dict(b, end_time=end(1.0), bodies_0_fix="x,z,roll"), 0.4))
            out.append((f"free2_{m}_{sp:g}", BOX2, dict(b, end_time=end(3.0)), 1.0))
            out.append((f"heel2_{m}_{sp:g}", BOX2, dict(b, end_time=end(1.0), bodies_0_fix="x,z,roll", bodies_0_heel=5), 0.4))
            out.append((f"roll2_{m}_{sp:g}", ROLL2, dict(b, end_time=end(3.0)), 0.0))
        for sp in sp3:
            b = dict(SMALL3, spacing=sp, body_pressure=m, output_interval=0.5)
            out.append((f"held3_{m}_{sp:g}", BOX3, dict(b, end_time=end(0.5), bodies_0_fix="x,y,z,rotation"), 0.2))
            if sp == sp3[0] or m == "fluid":   # the fine free 3D box (16 min here) for the default only
                out.append((f"free3_{m}_{sp:g}", BOX3, dict(b, end_time=end(1.5), bodies_0_fix="x,y,rotation"), 0.5))
    return out


def mean_after(ser, key, t0):
    sel = ser["t"] >= t0
    return float(ser[key][sel].mean()), float(ser[key][sel].std())


def analyse(key, out, t0):
    c = VB.box_consts()
    ser = M.read_series(out)
    kind = key.split("_")[0]
    r = {}
    if kind in ("held2", "free2", "heel2", "held3", "free3"):
        r["level"] = mean_after(ser, "level_eta", t0)[0]
    if kind == "held2":
        fz, sd = mean_after(ser, "box_fz", t0)
        W = c["m"] * VB.G
        Fh = VB.RHO * VB.G * c["B"] * (r["level"] - 0.15)
        r.update(err_nominal=fz / W - 1, err_level=fz / Fh - 1, noise=sd / W)
    elif kind == "free2":
        z, sd = mean_after(ser, "box_z", t0)
        keel = z - c["D"] / 2
        r.update(err_nominal=(0.2 - keel) / c["d"] - 1, err_level=(r["level"] - keel) / c["d"] - 1, noise=sd / c["d"])
    elif kind == "heel2":
        m, sd = mean_after(ser, "box_m", t0)
        ref = -c["m"] * VB.G * c["GM"] * math.sin(math.radians(5))
        r.update(err=m / ref - 1, noise=sd / abs(ref))
    elif kind == "roll2":
        a = VB.roll_analysis(out)
        r.update(T=a["T"], T_err=a["T"] / c["T_est"] - 1, zeta=a["zeta"], amps=a["amps"][:6])
    elif kind == "held3":
        fz, sd = mean_after(ser, "box_fz", t0)
        Fh = VB.RHO * VB.G * 0.16 * 0.16 * (r["level"] - KEEL3)
        r.update(err_nominal=fz / W3 - 1, err_level=fz / Fh - 1, noise=sd / W3)
    elif kind == "free3":
        z, sd = mean_after(ser, "box_z", t0)
        keel, d = z - 0.04, 0.04
        r.update(err_nominal=(0.16 - keel) / d - 1, err_level=(r["level"] - keel) / d - 1, noise=sd / d)
    return r


def pct(x):
    return "–" if x is None or not np.isfinite(x) else f"{100 * x:+.2f} %"


def report(path, rows, quick):
    c = VB.box_consts()
    mach = M.machine()
    L = ["# Body force: the wall particles' pressure or the fluid's\n",
         "Written by `scripts/body_pressure`" + (" --quick (coarse, short: not a measurement)" if quick else "")
         + f"; every number comes from the runs it made (2 ranks; {mach['cpu']}, {mach['nproc']} cores, {mach['date']}).\n",
         "The force on a body is the sum of p n dS over its surface particles (seed eq. 10). *wall*: p is the "
         "surface particle's own PPE pressure, as printed. *fluid* (`body_pressure: fluid`, the default): p is "
         "taken from the fluid particles within r_e on the wet side of the surface particle, each moved "
         "hydrostatically to the body's surface l0/2 outside the particle, p_s = Σ w (p_f − ρ g·(x_f − x_s)) / Σ w "
         "(the way Adami et al. 2012 give SPH walls a pressure). Why: a wall particle lies l0/2 inside the solid "
         "and, where the fluid stands off the wall, its number density is below n0, so its PPE pressure reads low "
         "(3D box at 20 mm: 234 Pa where the fluid next to it gives 343, docs/contact_and_3d.md). The fluid's "
         "dynamics are the same with both; only the force on the body changes.\n",
         "The Archimedes errors are given twice: against the nominal level (0.2 m in 2D, 0.16 m in 3D) and "
         "against the level the gauge `level` measures over the same window (the hydrostatic force "
         "ρ g B (level − keel), the draft level − keel). That gauge is the highest fluid particle, which the "
         "rough surface of standard MPS raises by 2–3 mm in 2D; there the water's volume itself stays at the filled "
         "level to 0.1–0.3 % (a volume gauge, docs/pressure_bias.md), and what reads high is standard MPS's "
         "pressure at rest. So the errors against the nominal level are the ones that count; "
         "docs/pressure_bias.md measures the remedy.\n"]
    by = {r["key"]: r for r in rows if r["s"].get("status") == "ok"}   # failed runs: in the last table only

    def cell(k, f):
        return f(by[k]) if k in by else "–"

    sps = sorted({r["sp"] for r in by.values() if r["kind"].endswith("2")}, reverse=True)
    sps3 = sorted({r["sp"] for r in by.values() if r["kind"].endswith("3")}, reverse=True)
    tab = []
    for kind, what, spacings in (("held2", "2D held box: force", sps), ("free2", "2D free box: draft", sps),
                                 ("held3", "3D held box: force", sps3), ("free3", "3D free box: draft", sps3)):
        for sp in spacings:
            row = [what, f"{sp:g}"]
            for m in MODES:
                k = f"{kind}_{m}_{sp:g}"
                row += [cell(k, lambda r: pct(r["err_nominal"])), cell(k, lambda r: pct(r["err_level"])),
                        cell(k, lambda r: f"{r['level']:.4f}"), cell(k, lambda r: f"{r['noise']:.3f}")]
            tab.append(row)
    hdr = ["case", "l0 [m]"] + [f"{m}: {h}" for m in MODES for h in ("vs nominal", "vs level", "level [m]", "noise")]
    L.append("## Archimedes\n")
    L.append("Time means over the window after the start-up (2D held: t ≥ 0.4 s of 1 s; free: t ≥ 1 s of 3 s; "
             "3D held: t ≥ 0.2 s of 0.5 s; 3D free: t ≥ 0.5 s of 1.5 s). Noise: step-to-step standard deviation "
             "of the force (in weights) or of the heave (in drafts). Target (issues 3 and 5): 1 % in 2D, 2 % in 3D.\n")
    L.append(M.md_table(hdr, tab) + "\n")
    tab = []
    for sp in sps:
        row = [f"{sp:g}"]
        for m in MODES:
            k = f"heel2_{m}_{sp:g}"
            row += [cell(k, lambda r: pct(r["err"])), cell(k, lambda r: f"{r['noise']:.2f}")]
        tab.append(row)
    L.append("## Heeling moment\n")
    L.append(f"The 2D box held at 5° of heel: time-mean moment about G (t ≥ 0.4 s of 1 s) against −m g GM sin θ "
             f"(GM = {c['GM']:.4f} m, a small difference of KB + BM and KG); noise: step-to-step standard deviation "
             "in units of the reference moment (so the time mean of ~600 steps carries a few per cent of "
             "uncertainty).\n")
    L.append(M.md_table(["l0 [m]"] + [f"{m}: {h}" for m in MODES for h in ("error", "noise")], tab) + "\n")
    tab = []
    for sp in sps:
        for m in MODES:
            k = f"roll2_{m}_{sp:g}"
            if k in by:
                r = by[k]
                tab.append([f"{sp:g}", m, f"{r['T']:.3f}", pct(r["T_err"]), f"{r['zeta']:.3f}",
                            ", ".join(f"{a:.2f}" for a in r["amps"])])
    L.append("## Roll decay\n")
    L.append(f"`{ROLL2}` (10° heel, 3 s): period from the first two cycles against the estimate with a flat "
             f"plate's added inertia, {c['T_est']:.3f} s (docs/bodies.md); damping ratio from the first four "
             "half-cycle decrements; the first extremes.\n")
    L.append(M.md_table(["l0 [m]", "mode", "T [s]", "vs estimate", "ζ", "|θ| extremes [deg]"], tab) + "\n")
    L.append("## Runs\n")
    L.append(M.runs_table(rows))
    L.append(M.revisions_note([r["s"] for r in rows]) + "\n")
    M.write_doc(path, L)


def main():
    ap = M.study_parser(__doc__, "body_pressure")
    args = ap.parse_args()
    rows = []
    for key, scene, opts, t0 in cases(args.quick):
        t0 = min(t0, 0.5 * opts["end_time"])
        out = os.path.join(args.workdir + ("_quick" if args.quick else ""), key)
        s = M.run_mps(scene, out, 2, opts, reuse=args.reuse)
        r = dict(key=key, kind=key.split("_")[0], sp=float(opts["spacing"]), s=s)
        if s.get("status") == "ok":
            r.update(analyse(key, out, t0))
        rows.append(r)
    name = "body_pressure_quick.md" if args.quick else "body_pressure.md"
    report(os.path.join(args.docs if not args.quick else args.workdir + "_quick", name), rows, args.quick)


if __name__ == "__main__":
    main()
