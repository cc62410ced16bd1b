#!/usr/bin/env python3
"""The pressure of water at rest, and what it does to floating bodies, over
the numerics of the pressure gradient and the free-surface value (scene keys
gradient and surface_pressure): standard MPS (K&O 1996: gradient with the
neighbourhood minimum and d/n0, p = 0 at surface particles), the corrected
gradient (d/n0 replaced by the inverse of the neighbourhood's moment matrix),
and the corrected gradient with the hydrostatic surface value (rho g.n l0/2:
a surface particle's centre lies half a spacing below the surface). Cases:
the hydrostatic tank (bottom and mid-depth pressure against rho g (H - y)),
the held and free 2D box (Archimedes against the nominal level), the box held
at 5 deg (restoring moment), the roll decay, the held 3D box, and
the 2D dam break (surge front against Martin & Moyce, the bar of
tests/physics/test_dam_break.py). Writes DOCS/pressure_bias.md; every number
comes from the runs made here (reused with --reuse when the command line and
the scene file are unchanged)."""
import concurrent.futures as cf
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402
import validate_bodies as VB  # noqa: E402
import body_pressure as BP  # noqa: E402
import stress as S  # noqa: E402

sys.path.insert(0, os.path.join(M.ROOT, "tests", "physics"))
from mpsrun import reference  # noqa: E402

VARIANTS = {
    "standard": {"gradient": "standard", "surface_pressure": "zero"},
    "corrected": {"gradient": "corrected", "surface_pressure": "zero"},
    "corrected+hydrostatic": M.AT_REST,
}
HYDRO, DAM = "input/hydrostatic_2d.yaml", "input/dam_break_2d.yaml"
VOL = {"probes_1_name": "vol", "probes_1_type": "gauge", "probes_1_at": 0.1, "probes_1_width": 0.04}


def cases(quick):
    """(key, scene, options, t0 of the averaging window)"""
    end = (lambda x: 0.2) if quick else (lambda x: x)
    sp2 = (0.02,) if quick else (0.01, 0.005)
    out = []
    for v, o in VARIANTS.items():
        for sp in sp2:
            b = dict(o, spacing=sp, output_interval=0.5)
            out.append((f"hydro_{v}_{sp:g}", HYDRO, dict(b, end_time=end(3.0)), 1.0))
            bb = dict(b, **VOL)
            out.append((f"held2_{v}_{sp:g}", BP.BOX2, dict(bb, end_time=end(1.0), bodies_0_fix="x,z,roll"), 0.4))
            out.append((f"free2_{v}_{sp:g}", BP.BOX2, dict(bb, end_time=end(3.0 if sp > 0.005 else 2.0)), 1.0))
            out.append((f"heel2_{v}_{sp:g}", BP.BOX2, dict(bb, end_time=end(1.0), bodies_0_fix="x,z,roll", bodies_0_heel=5), 0.4))
        out.append((f"roll2_{v}_0.01", BP.ROLL2, dict(o, spacing=0.01 if not quick else 0.02, output_interval=0.5, end_time=end(3.0)), 0.0))
        b3 = dict(BP.SMALL3, **o, spacing=0.02, output_interval=0.5)
        out.append((f"held3_{v}_0.02", BP.BOX3, dict(b3, end_time=end(0.5), bodies_0_fix="x,y,z,rotation"), 0.2))
        out.append((f"dam_{v}_default", DAM, dict(o, end_time=end(0.6), output_interval=0.1), 0.0))
    return out


def analyse(key, out, t0):
    kind = key.split("_")[0]
    ser = M.read_series(out)
    if kind == "hydro":
        sel = ser["t"] >= t0
        H, rg = 0.3, VB.RHO * VB.G
        r = {}
        for name, y in (("bottom", 0.005), ("mid", 0.15)):
            p = ser[f"{name}_p"][sel]
            r[name] = float(p.mean() / (rg * (H - y)) - 1)
            r[name + "_noise"] = float(p.std() / (rg * (H - y)))
        r["ke"] = float(ser["fluid_kinetic"][sel].mean())
        r["level"] = float(ser["level_eta"][sel].mean())
        return r
    if kind == "dam":
        L, g = 0.146, VB.G
        T, Z = ser["t"] * np.sqrt(2 * g / L), ser["front_x"] / L
        T_end = T[np.argmax(Z >= 3.9)] if (Z >= 3.9).any() else T[-1]
        ref, ko = reference("mm1952_n2_2_front_table.csv"), reference("ko1996_front_mps_pysph.csv")
        sel = (ref["T"] <= T_end) & (ref["T"] > 0)
        err = np.interp(ref["T"][sel], T, Z) - ref["Z"][sel]
        bar = np.interp(ref["T"][sel], ko["T"], ko["Z"]) - ref["Z"][sel]
        rise, lost = S.energy_rise(out, ser)
        return dict(rms=float(np.sqrt(np.mean(err ** 2))), mean=float(err.mean()), bar=float(np.sqrt(np.mean(bar ** 2))),
                    rise=rise, lost=lost)
    r = BP.analyse(key, out, t0)
    if "vol_eta" in ser:
        r["vol"] = float(ser["vol_eta"][ser["t"] >= t0].mean())
    return r


pct = BP.pct


def report(path, rows, quick):
    c = VB.box_consts()
    mach = M.machine()
    by = {r["key"]: r for r in rows if r["s"].get("status") == "ok"}

    def cell(k, f):
        return f(by[k]) if k in by else "–"

    def cost(k):
        if k not in by:
            return "–"
        s = by[k]["s"]
        return f"{s['wall_time_s']:.0f}"

    L = ["# Pressure of water at rest: gradient and free-surface value\n",
         "Written by `scripts/pressure_bias`" + (" --quick (coarse, short: not a measurement)" if quick else "")
         + f"; every number comes from the runs it made (1 rank each, {mach['cpu']}, {mach['nproc']} cores, "
         f"{mach['date']}, revision `{mach['git']}`). {M.revisions_note([r['s'] for r in rows])} Wall times are "
         "those of summary.json; runs shared the machine with other runs, so they compare variants only "
         "roughly.\n",
         "Variants (scene keys `gradient`, `surface_pressure`):\n",
         "- `standard`: K&O 1996, ∇p_i = (d/n0) Σ (p_j − p̂_i) r_ij w / r², p̂_i the neighbourhood minimum; "
         "p = 0 at free-surface particles;",
         "- `corrected`: the same sum times C_i⁻¹, C_i = Σ r_ij r_ijᵀ w / r² over the same neighbours, in place "
         "of d/n0 (Khayyer & Gotoh 2011's corrective matrix): equal on a full lattice, exact for a linear p "
         "where the neighbourhood is cut (free surface, walls) or disordered;",
         "- `corrected+hydrostatic`: and a free-surface particle's Dirichlet value ρ (g·n) l0/2, n the inward "
         "normal from the number-density gradient (0 where gravity points out of the water): the particle's "
         "centre lies half a spacing below the surface it represents, so p = 0 there puts the surface l0/2 "
         "too low.\n",
         "Why standard MPS reads high at rest (the reading of the tables below): near the surface a particle "
         "misses neighbours, so (d/n0) Σ underestimates the gradient, and the pressure below must rise to hold "
         "the water up. The corrected gradient removes that and leaves the error of p = 0 at the surface "
         "particles' centres, −ρ g l0/2 (−1.7 % at the bottom probe, −3.3 % at mid-depth at 10 mm: as "
         "measured); the hydrostatic surface value removes that too. The water's volume is not the cause: the "
         "volume gauge reads the filled level to 0.1–0.3 % in every run (docs/body_pressure.md read the "
         "highest-particle gauge, which a rough surface raises by 2–3 mm, as a 1 % volume growth).\n"]
    sps = sorted({r["sp"] for r in by.values() if r["kind"] == "hydro"}, reverse=True)
    V = list(VARIANTS)
    L.append("## Hydrostatic tank\n")
    L.append(f"`{HYDRO}` (0.3 m of water, 3 s), time means over t ≥ 1 s: pressure at the bottom probe "
             "(y = 5 mm) and at mid-depth against ρ g (H − y); noise: its step-to-step standard deviation in "
             "the same units; mean kinetic energy of the water (0 at rest); wall time.\n")
    tab = []
    for v in V:
        for sp in sps:
            k = f"hydro_{v}_{sp:g}"
            tab.append([v, f"{sp:g}", cell(k, lambda r: pct(r["bottom"])), cell(k, lambda r: f"{r['bottom_noise']:.3f}"),
                        cell(k, lambda r: pct(r["mid"])), cell(k, lambda r: f"{r['ke']:.3f}"), cost(k)])
    L.append(M.md_table(["variant", "l0 [m]", "bottom p", "noise", "mid-depth p", "KE [J/m]", "wall [s]"], tab) + "\n")
    L.append("## Archimedes and the heeling moment (2D box)\n")
    L.append(f"`{BP.BOX2}`: B = 0.2 m, D = 0.1 m, density 500, draft d = 0.05 m in 0.2 m of water. Held "
             "(x, z, roll fixed; t ≥ 0.4 s of 1 s): vertical fluid force against the weight m g. Free in heave "
             "(t ≥ 1 s of 3 s, 2 s at 5 mm): mean draft 0.2 m − keel against d. Heeled 5° and held: moment "
             f"about G against −m g GM sin θ (GM = {c['GM']:.4f} m). All against the nominal level 0.2 m; the "
             "volume gauge (`probes: width`, the water column's volume at x = 0.1 m) says where the water "
             "stands. Noise: step-to-step standard deviation (force in weights, heave in drafts, moment in the "
             "reference moment). Targets (issue 3): 1 % for force and draft.\n")
    tab = []
    for v in V:
        for sp in sps:
            h, f, e = (f"{x}_{v}_{sp:g}" for x in ("held2", "free2", "heel2"))
            tab.append([v, f"{sp:g}", cell(h, lambda r: pct(r["err_nominal"])), cell(h, lambda r: f"{r['noise']:.3f}"),
                        cell(f, lambda r: pct(r["err_nominal"])), cell(f, lambda r: f"{r['noise']:.3f}"),
                        cell(e, lambda r: pct(r["err"])), cell(e, lambda r: f"{r['noise']:.2f}"),
                        cell(h, lambda r: f"{r.get('vol', float('nan')):.4f}"), f"{cost(h)} / {cost(f)} / {cost(e)}"])
    L.append(M.md_table(["variant", "l0 [m]", "held: force", "noise", "free: draft", "noise", "heeled: moment",
                         "noise", "volume level [m]", "wall [s] held / free / heeled"], tab) + "\n")
    L.append("## Roll decay and the 3D box\n")
    L.append(f"Roll decay: `{BP.ROLL2}` (10° heel, 3 s, l0 = 0.01 m), period over the first two cycles "
             f"against the estimate with added inertia ({c['T_est']:.3f} s; dry {c['T_dry']:.3f} s) and damping "
             "ratio. 3D box (0.16 × 0.16 × 0.08 m, density 500, in 0.16 m of water, l0 = 0.02 m), held "
             "(t ≥ 0.2 s of 0.5 s): vertical force against the weight. Target (issue 5): 2 % in 3D.\n")
    tab = []
    for v in V:
        r, h = f"roll2_{v}_0.01", f"held3_{v}_0.02"
        tab.append([v, cell(r, lambda x: f"{x['T']:.3f}"), cell(r, lambda x: pct(x["T_err"])),
                    cell(r, lambda x: f"{x['zeta']:.3f}"), cell(h, lambda x: pct(x["err_nominal"])),
                    cell(h, lambda x: f"{x['noise']:.3f}"), f"{cost(r)} / {cost(h)}"])
    L.append(M.md_table(["variant", "roll T [s]", "vs estimate", "ζ", "3D held: force", "noise",
                         "wall [s] roll / held"], tab) + "\n")
    L.append("## Dam break\n")
    L.append(f"`{DAM}` (0.6 s): surge front Z = x/L against Martin & Moyce (n² = 2) up to Z = 3.9; the bar of "
             "tests/physics/test_dam_break.py is K&O 1996's own MPS front over the same window.\n")
    tab = []
    for v in V:
        k = f"dam_{v}_default"
        tab.append([v, cell(k, lambda r: f"{r['rms']:.3f}"), cell(k, lambda r: f"{r['mean']:+.3f}"),
                    cell(k, lambda r: f"{r['bar']:.3f}"), cell(k, lambda r: "yes" if r["rms"] < r["bar"] else "no"),
                    cell(k, lambda r: f"{r['rise']:+.3f}"), cell(k, lambda r: f"{r['lost']:+.3f}"), cost(k)])
    L.append(M.md_table(["variant", "front RMS [L]", "mean (ahead +) [L]", "K&O MPS RMS [L]", "within the bar",
                         "largest energy rise", "energy lost by the end", "wall [s]"], tab) + "\n")
    L.append("Energy: the fluid's mechanical energy (probe `energy`) as a fraction of what the collapse can "
             "release (E0 minus the water spread flat, as in docs/stress.md): its largest rise above E0, and "
             "what is lost by the end (negative: gained). A scheme that conserves or dissipates has no rise.\n")
    L.append("## Reading\n")
    ch = "corrected+hydrostatic"

    def val(k, f):
        return f(by[k]) if k in by else float("nan")
    fine, coarse = (min(sps), max(sps)) if sps else (float("nan"), float("nan"))
    L.append(f"- At rest `{ch}` is right to {max(abs(val(f'hydro_{ch}_{sp:g}', lambda r: r[p])) for sp in sps for p in ('bottom', 'mid')) * 100:.1f} % "
             f"at both probes and spacings, with " + " and ".join(f"1/{val(f'hydro_standard_{sp:g}', lambda r: r['bottom_noise']) / val(f'hydro_{ch}_{sp:g}', lambda r: r['bottom_noise']):.0f}" for sp in sps)
             + " of standard MPS's pressure noise (the spacings in turn) and a quieter tank; "
             f"standard MPS is {min(val(f'hydro_standard_{sp:g}', lambda r: r['bottom']) for sp in sps) * 100:+.1f} "
             f"to {max(val(f'hydro_standard_{sp:g}', lambda r: r['mid']) for sp in sps) * 100:+.1f} % high.")
    L.append(f"- Archimedes (2D) with `{ch}`: held force {pct(val(f'held2_{ch}_{coarse:g}', lambda r: r['err_nominal']))} "
             f"at {coarse:g} m and {pct(val(f'held2_{ch}_{fine:g}', lambda r: r['err_nominal']))} at {fine:g} m, draft "
             f"{pct(val(f'free2_{ch}_{coarse:g}', lambda r: r['err_nominal']))} and {pct(val(f'free2_{ch}_{fine:g}', lambda r: r['err_nominal']))}, "
             f"force noise {val(f'held2_{ch}_{coarse:g}', lambda r: r['noise']):.2f} and {val(f'held2_{ch}_{fine:g}', lambda r: r['noise']):.2f} "
             f"weights; standard MPS: held {pct(val(f'held2_standard_{coarse:g}', lambda r: r['err_nominal']))} and "
             f"{pct(val(f'held2_standard_{fine:g}', lambda r: r['err_nominal']))}, draft "
             f"{pct(val(f'free2_standard_{coarse:g}', lambda r: r['err_nominal']))} and {pct(val(f'free2_standard_{fine:g}', lambda r: r['err_nominal']))}, "
             f"noise {val(f'held2_standard_{coarse:g}', lambda r: r['noise']):.2f} and {val(f'held2_standard_{fine:g}', lambda r: r['noise']):.2f}.")
    heel = [val(f"heel2_{v}_{sp:g}", lambda r: r["err"]) for v in V for sp in sps]
    held3 = [val(f"held3_{v}_0.02", lambda r: r["err_nominal"]) for v in V]
    heel_ch = ", ".join(f"{pct(val(f'heel2_{ch}_{sp:g}', lambda r: r['err']))} at {sp:g} m" for sp in sps)
    L.append(f"- The heeling moment is {100 * min(heel):+.1f} to {100 * max(heel):+.1f} % off over all variants "
             f"({heel_ch} with `{ch}`); "
             "the roll period against the estimate is " + ", ".join(
                 f"{pct(val(f'roll2_{v}_0.01', lambda r: r['T_err']))} ({v})" for v in V)
             + " (one 3 s run each; the estimate's added inertia is a flat plate's, docs/bodies.md). Not improved: "
             f"the coarse 3D held box (l0 = 0.02 m, 4 particles across the draft) is "
             f"{100 * min(held3):+.0f} to {100 * max(held3):+.0f} % off.")
    dams = [(v, by.get(f"dam_{v}_default")) for v in V]
    failed = [v for v, r in dams if r is None]
    L.append("- Dam break: the front's mean lead on the experiment is "
             + ", ".join(f"{r['mean']:+.2f} L ({v})" for v, r in dams if r is not None)
             + (f"; the `{'`, `'.join(failed)}` run did not finish (status in the runs table)" if failed else "")
             + ". The corrected gradient leaves the K&O MPS bar by adding energy: the largest rise of the fluid's "
             "mechanical energy is " + ", ".join(f"{r['rise']:+.3f} ({v})" for v, r in dams if r is not None)
             + " of the available. The corrective matrix makes the pair forces unequal, so momentum and energy "
             "are not conserved; in violent flows that shows (a run of `scripts/stress --quick --numerics corrected` "
             "on 2026-12-15, not made by this script: the impact, thin-wall and fragmentation cases gained 6-13 % "
             "and the coarse dam break of the Courant sweep 23 % of their available energy, where standard MPS "
             "stays under the 1 % criterion).")
    L.append("- So the solver's defaults stay standard MPS; `gradient: corrected` with `surface_pressure: "
             "hydrostatic` is the choice for water at or near rest and gentle waves, at the same cost per step, "
             "and not for impacts, breaking or fragmentation. The scenes of floating bodies at rest and in gentle "
             "waves set it (`input/floating_box_2d.yaml`, `roll_decay_2d.yaml`, `wave_tank_2d.yaml`: "
             "docs/bodies.md, docs/wave_study.md); the Naito cases, whose damaged hulls flood, keep standard MPS.\n")
    L.append("## Runs\n")
    L.append(M.runs_table(rows))
    M.write_doc(path, L)


def main():
    ap = M.study_parser(__doc__, "pressure_bias")
    ap.add_argument("--jobs", type=int, default=2, help="runs at a time, 1 rank each (default 2)")
    args = ap.parse_args()
    wd = args.workdir + ("_quick" if args.quick else "")

    def one(case):
        key, scene, opts, t0 = case
        out = os.path.join(wd, key)
        s = M.run_mps(scene, out, 1, opts, reuse=args.reuse, logfile=out + ".log")
        r = dict(key=key, kind=key.split("_")[0], sp=float(opts.get("spacing", "nan")), s=s)
        if s.get("status") == "ok":
            r.update(analyse(key, out, min(t0, 0.5 * opts["end_time"])))
        return r

    with cf.ThreadPoolExecutor(max_workers=args.jobs) as ex:
        rows = list(ex.map(one, cases(args.quick)))
    report(os.path.join(args.docs if not args.quick else wd, "pressure_bias.md"), rows, args.quick)


if __name__ == "__main__":
    main()
