#!/usr/bin/env python3
"""The collision model's distance (scene key collision_distance, in l0; the
scenes' 0.5) against the scenes it serves: the wave maker's height and its
damping along the tank (docs/wave_resolution.md's tank and gauge array at
10 mm, T = 1.0 and 1.6 s), the dam break's front (docs/validation.md, 4 mm),
the hydrostatic tank's pressure (10 mm), the free box's draft and the roll
decay (docs/bodies.md, 10 mm), and the stress cases that a weaker collision
model could break (violent impact, heavy body on the bed, flooding,
capsizing, thin wall, a light box); for 0.4 and 0.5 l0 also the still-water
cases at 5 mm and Naito Cases A, B, C and E at 5 mm. With --part 3d, instead,
for 0.4 and 0.5 l0: the 3D dam break (input/dam_break_3d.yaml, the column
extruded across its tank, 10 mm) against Martin & Moyce, and the 3D floating
box free and held at 20 mm (docs/archimedes_3d.md's runs); it writes
docs/collision_study_3d.md. Beside the scenes' own
(collision_distance_wall: auto, the same), 0.3 and 0.4 l0 run with the
fluid-wall pairs kept at 0.5. Each variant runs the same set with the same
build, 1 rank per run. Writes docs/collision_study.md and
docs/img/collision_study.png; every number comes from the runs made here."""
import concurrent.futures as cf
import os
import sys
import types

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import archimedes_3d as A3  # noqa: E402
import mpslib as M  # noqa: E402
import naito_cases as NC  # noqa: E402
import stress as S  # noqa: E402
import validate as V  # noqa: E402
import validate_bodies as VB  # noqa: E402
import wave_resolution as WR  # noqa: E402


# (collision_distance, collision_distance_wall or None: the same), in l0
VARIANTS = ((0.3, None), (0.4, None), (0.5, None), (0.3, 0.5), (0.4, 0.5))
SCENES = (0.5, None)   # what the scenes use (src/scene.c's defaults)
FINE = ((0.4, None), SCENES)   # also at 5 mm


def label(v):
    return f"d = {v[0]:g} l0" + ("" if v[1] is None else f", wall {v[1]:g} l0")


def variant_opts(v):
    return {"collision_distance": v[0], **({} if v[1] is None else {"collision_distance_wall": v[1]})}


def plan(args, v):
    """The jobs of one distance: (name, callable returning a dict of metrics)."""
    q = args.quick
    work = os.path.join(args.workdir, f"d{v[0]:g}" + ("" if v[1] is None else f"_w{v[1]:g}"))
    extra = variant_opts(v)
    wave_sp = 0.02 if q else 0.01

    def wave(T):
        def job():
            out = os.path.join(work, f"wave_T{T:g}")
            s = M.run_mps(VB.WAVE, out, 1, dict(WR.array_opts(wave_sp, T, q), **extra), reuse=args.reuse,
                          reuse_stopped=True)
            r = dict(s=s)
            if s["status"] == "ok" and not q:
                a, f = VB.wave_analysis(out, T, "v"), WR.array_fit(out, T)
                r.update(H0=f["H0"] / VB.WAVE_H - 1, delta=f["delta"], Hconst=f["Hconst"] / VB.WAVE_H - 1,
                         pair=a["HI"] / VB.WAVE_H - 1, resid=f["resid"], fit=f)
            return r
        return (f"wave_T{T:g}", job)

    ns = types.SimpleNamespace(workdir=work, ranks=1, reuse=args.reuse, dam_end=0.3,
                               hyd_end=1.0 if q else 2.0, hyd_interval=0.02, window=(0.5, 1.0) if q else (1.0, 2.0))

    def dam(sp=0.016 if q else 0.004, scene=V.DAM_SCENE, name="dam"):
        c = V.dam_case(ns, sp, extra, scene, name)
        return dict(s=c["summary"], mm=c["mm"]["rms"], ko=c["ko"]["rms"], mm_shift=c["mm"]["rms_shift"])

    def box3(variant):
        def job():
            sp, (end, t0) = 0.02, A3.RUNS[0.02]
            out = os.path.join(work, f"box3_{variant}_{1000 * sp:g}mm")
            s = M.run_mps(A3.SCENE, out, 1, dict(A3.options(sp, end, variant, q), **extra), reuse=args.reuse,
                          reuse_stopped=True)
            return dict(s=s, **(A3.measure(out, variant, 0.05 if q else t0) if s["status"] == "ok" else {}))
        return job

    if args.part == "3d":
        return [("box3_free", box3("free")), ("box3_held", box3("held")),
                ("dam3d", lambda: dam(0.02 if q else 0.01, "input/dam_break_3d.yaml", "dam3d"))]

    def hydro(sp):
        def job():
            c = V.hydro_case(ns, sp, extra)
            return dict(s=c["summary"], e_avg=c["e_avg"], e_probe=c["e_probe"], vrms=c["vrms"])
        return job

    def free_box(sp):
        def job():
            key = f"free_{sp:g}"
            out = os.path.join(work, key)
            opts = {"spacing": sp, "end_time": 0.3 if q else 3.0, "output_interval": 0.5, **extra}
            s = M.run_mps(VB.BOX, out, 1, opts, reuse=args.reuse)
            r = VB.archimedes(None, [(key, VB.BOX, out, opts)], {key: s})[0]
            return dict(s=s, draft=r["err"], draft_level=r["err_level"])
        return job

    def roll(sp, end):
        def job():
            out = os.path.join(work, f"roll_{sp:g}")
            s = M.run_mps(VB.ROLL, out, 1, {"spacing": sp, "end_time": 0.3 if q else end, "output_interval": 0.5,
                                            **extra}, reuse=args.reuse)
            r = VB.roll_analysis(out) if s["status"] == "ok" else {}
            return dict(s=s, T=r.get("T", np.nan) / VB.box_consts()["T_est"] - 1, zeta=r.get("zeta", np.nan))
        return job

    sa = types.SimpleNamespace(workdir=work, ranks=1, reuse=args.reuse, numerics="standard", extra=extra,
                               sp=(lambda full: 2 * full) if q else (lambda full: full),
                               short=(lambda key, full: {key: full / 2}) if q else (lambda key, full: {}))

    def stress(fn, *a):
        def job():
            c = fn(sa, *a)
            return dict(s=c.s, passed=c.passed, why="; ".join(c.fail), notes="; ".join(c.notes))
        return job

    sp10 = 0.02 if q else 0.01
    jobs = [wave(1.0), wave(1.6), ("dam", dam), ("hydro", hydro(0.03 if q else 0.01)), ("free_box", free_box(sp10)),
            ("roll", roll(sp10, 4.0)),
            ("impact", stress(S.case_impact)), ("light_300", stress(S.case_light, 300, 0.0)),
            ("thin_wall", stress(S.case_thin_wall)), ("capsize", stress(S.case_capsize))]
    if not q:
        jobs += [("heavy", stress(S.case_heavy)), ("flooding", stress(S.case_flooding))]
    def naito(c):
        def job():
            scene = NC.NAITO.format(c)
            out = os.path.join(work, f"naito{c}_0.005")
            s = M.run_mps(scene, out, 1, {"spacing": 0.005, "end_time": 6.0, "output_interval": 0.1, **extra},
                          reuse=args.reuse, reuse_stopped=True)
            ser = M.read_series(out)
            t, th, eta = ser["t"], ser["hull_roll"], ser["up_eta"]
            late = t > t[-1] / 2
            Z, _ = VB.first_harmonic(t, eta - np.mean(eta[t > 2.0]), NC.scene_period(scene), 2.0, t[-1])
            return dict(s=s, maxroll=float(np.max(np.abs(th))), heel=float(np.mean(th[late])),
                        half=float(np.ptp(th[late]) / 2), H=2 * abs(Z))
        return job

    if not q and v in FINE:  # the still-water metrics at a second spacing, where they decide between these
        jobs += [("hydro_5mm", hydro(0.005)), ("free_box_5mm", free_box(0.005)), ("roll_5mm", roll(0.005, 3.0))]
        jobs += [(f"naito{c}", naito(c)) for c in "ABCE"]
    return jobs


def pc(x):
    return M.fmt(100 * x, "+.1f") + " %" if np.isfinite(x) else "n/a"


# (row label, job, metric, format)
METRICS = [
    ("wave T = 1.0 s: H at the paddle (array fit) vs target", "wave_T1", "H0", pc),
    ("wave T = 1.0 s: delta, loss of height [1/m]", "wave_T1", "delta", lambda x: M.fmt(x, ".2f")),
    ("wave T = 1.0 s: constant-height fit vs target", "wave_T1", "Hconst", pc),
    ("wave T = 1.0 s: pair (Goda & Suzuki) vs target", "wave_T1", "pair", pc),
    ("wave T = 1.6 s: H at the paddle (array fit) vs target", "wave_T1.6", "H0", pc),
    ("wave T = 1.6 s: delta [1/m]", "wave_T1.6", "delta", lambda x: M.fmt(x, ".2f")),
    ("wave T = 1.6 s: constant-height fit vs target", "wave_T1.6", "Hconst", pc),
    ("wave T = 1.6 s: pair vs target", "wave_T1.6", "pair", pc),
    ("dam break 4 mm: front RMS vs Martin & Moyce (Z)", "dam", "mm", lambda x: M.fmt(x, ".3f")),
    ("dam break 4 mm: the same, best time shift", "dam", "mm_shift", lambda x: M.fmt(x, ".3f")),
    ("dam break 4 mm: front RMS vs K&O experiment", "dam", "ko", lambda x: M.fmt(x, ".3f")),
    ("hydrostatic 10 mm: (a) RMS of time-mean p / rho g H", "hydro", "e_avg", lambda x: M.fmt(100 * x, ".2f") + " %"),
    ("hydrostatic 10 mm: (b) bottom probe vs rho g (H - y)", "hydro", "e_probe", pc),
    ("hydrostatic 10 mm: RMS speed of the water at rest [m/s]", "hydro", "vrms", lambda x: M.fmt(x, ".4f")),
    ("hydrostatic 5 mm: (a)", "hydro_5mm", "e_avg", lambda x: M.fmt(100 * x, ".2f") + " %"),
    ("hydrostatic 5 mm: (b)", "hydro_5mm", "e_probe", pc),
    ("hydrostatic 5 mm: RMS speed [m/s]", "hydro_5mm", "vrms", lambda x: M.fmt(x, ".4f")),
    ("free box 10 mm: draft vs m / (rho B)", "free_box", "draft", pc),
    ("free box 10 mm: draft vs the measured level", "free_box", "draft_level", pc),
    ("free box 5 mm: draft vs m / (rho B)", "free_box_5mm", "draft", pc),
    ("free box 5 mm: draft vs the measured level", "free_box_5mm", "draft_level", pc),
    ("roll decay 10 mm: period vs linear estimate", "roll", "T", pc),
    ("roll decay 10 mm: damping ratio", "roll", "zeta", lambda x: M.fmt(x, ".3f")),
    ("roll decay 5 mm: period vs linear estimate", "roll_5mm", "T", pc),
    ("roll decay 5 mm: damping ratio", "roll_5mm", "zeta", lambda x: M.fmt(x, ".3f")),
] + [row for c in "ABCE" for row in (
    (f"Naito Case {c} 5 mm, 6 s: largest roll [deg]", f"naito{c}", "maxroll", lambda x: M.fmt(x, ".1f")),
    (f"Naito Case {c}: mean roll, 2nd half [deg]", f"naito{c}", "heel", lambda x: M.fmt(x, "+.1f")),
    (f"Naito Case {c}: half range of roll, 2nd half [deg]", f"naito{c}", "half", lambda x: M.fmt(x, ".1f")),
    (f"Naito Case {c}: up-wave gauge, first-harmonic height [mm]", f"naito{c}", "H", lambda x: M.fmt(1000 * x, ".1f")))]
METRICS_3D = [
    ("3D dam break 10 mm: front RMS vs Martin & Moyce (Z)", "dam3d", "mm", lambda x: M.fmt(x, ".3f")),
    ("3D dam break 10 mm: the same, best time shift", "dam3d", "mm_shift", lambda x: M.fmt(x, ".3f")),
    ("3D dam break 10 mm: front RMS vs K&O experiment", "dam3d", "ko", lambda x: M.fmt(x, ".3f")),
    ("3D free box 20 mm: draft vs m / (rho A)", "box3_free", "nominal", pc),
    ("3D free box 20 mm: draft vs the measured level", "box3_free", "against_level", pc),
    ("3D free box 20 mm: spread of its height [mm]", "box3_free", "spread", lambda x: M.fmt(1000 * x, ".2f")),
    ("3D held box 20 mm: force vs m g", "box3_held", "nominal", pc),
    ("3D held box 20 mm: force vs rho g A (level - keel)", "box3_held", "against_level", pc),
    ("3D held box 20 mm: spread of the force [W]", "box3_held", "spread", lambda x: M.fmt(x, ".3f")),
    ("3D: the level the gauges measure - 0.2 m [mm] (free box)", "box3_free", "level",
     lambda x: M.fmt(1000 * (x - A3.LEVEL0), "+.2f"))]
STRESS = ["impact", "light_300", "thin_wall", "capsize", "heavy", "flooding"]


def main():
    ap = M.study_parser(__doc__, "collision_study")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--part", choices=("2d", "3d"), default="2d", help="the 2D set (default) or the 3D one")
    args = ap.parse_args()
    three = args.part == "3d"
    dists = (((0.4, None),) if three else ((0.4, None), (0.4, 0.5))) if args.quick else (FINE if three else VARIANTS)
    todo = [(d, name, job) for d in dists for name, job in plan(args, d)]
    todo.sort(key=lambda x: not x[1].startswith("wave"))  # the long runs first keep both workers busy

    def one(item):
        d, name, job = item
        try:
            return d, name, job()
        except Exception as e:  # keep going: the report says which run failed
            M.log(f"collision_study: {name} at {label(d)} failed: {e}")
            return d, name, None

    with cf.ThreadPoolExecutor(max_workers=args.jobs) as ex:
        res = {(d, n): r for d, n, r in ex.map(one, todo)}

    def cell(d, job, key, f):
        if (d, job) not in res:
            return "—"
        r = res[(d, job)]
        if r is None:
            return "failed"
        if r["s"]["status"] != "ok":
            return f"stopped at t = {r['s'].get('sim_time', float('nan')):.2f} s"
        return f(r.get(key, np.nan))

    rows = [[what] + [cell(d, job, key, f) for d in dists] for what, job, key, f in (METRICS_3D if three else METRICS)]
    for name in STRESS:
        if not any((d, name) in res for d in dists):
            continue
        cells = []
        for d in dists:
            r = res.get((d, name))
            cells.append("failed" if r is None else
                         ("pass" if r["passed"] else "**FAIL**: " + r["why"]) + f" ({r['notes']})")
        rows.append([f"stress `{name}`"] + cells)
    rows += [] if three else [["stress cases passed"] + [
        f"{sum(1 for n in STRESS if res.get((d, n)) and res[(d, n)]['passed'])} of "
        f"{sum(1 for n in STRESS if (d, n) in res)}" for d in dists]]
    walls = [[f"wall [s], {name}"] + [M.fmt(res[(d, name)]["s"]["wall_time_s"], ".0f") if res.get((d, name)) else "—"
                                      for d in dists]
             for name in dict.fromkeys(n for _, n, _ in todo)]
    summ = [r["s"] for r in res.values() if r]
    mach = M.machine()
    head = ("Written by `scripts/collision_study" + (" --part 3d" if three else "") + "` (`scripts/collision_study.py`); "
            f"every number comes from the runs it made. Machine: {mach['cpu']}, {mach['nproc']} cores; {mach['mpi']}; "
            f"date {mach['date']}; repository revision `{mach['git']}`. {M.revisions_note(summ)} Runs: {args.jobs} at a "
            "time, 1 rank each.\n")
    model = ("The collision model (K&O 1996: a pair of fluid particles closer than `collision_distance` l0 that "
             "approach each other loses the approach velocity's share (1 + e)/2, e = `collision_restitution` = 0.2; "
             "against a wall or body particle the fluid one takes all of 1 + e) "
             "keeps particles apart where the pressure does not; `collision_distance_wall` is the distance for a "
             "fluid particle against a wall or body particle (auto: the same). The scenes use 0.5 l0 for both. ")
    if three:
        title = "# The collision model's distance in 3D\n"
        why = ("docs/collision_study.md found 0.4 l0 as robust as 0.5 in 2D and the wave keeping much more of its height; "
               "this part runs the 3D scenes that have a reference at ")
        what = (", their other settings unchanged: the 3D dam break (`input/dam_break_3d.yaml`, the K&O column extruded "
                "across its 0.1 m tank, l0 = 10 mm, 0.3 s; front RMS in Z = x/a against Martin & Moyce and the K&O "
                "experiment, as docs/validation.md does in 2D) and the 3D floating box at l0 = 20 mm, free and held "
                "(docs/archimedes_3d.md's runs and metrics: the draft against the analytic 0.05 m and against the level "
                "the gauges measure; the held box's force against its weight).\n")
    else:
        title = "# The collision model's distance against the scenes\n"
        why = ("docs/wave_resolution.md found the wave losing 6-20 % of its height per metre along the tank, and manual "
               "runs (session 18) found much less loss at 0.3-0.4 l0. This study runs the same set of scenes at ")
        what = (", the scenes' other settings unchanged, so a change of the default can be judged on all of them at once. "
                "The metrics are those of the studies named: docs/wave_resolution.md (the array fit and the pair), "
                "docs/validation.md (front RMS in Z = x/a without a shift; hydrostatic (a) and (b)), docs/bodies.md "
                "(draft; roll period against the linear estimate with a flat plate's added inertia, damping ratio from "
                "the first two cycles), docs/stress.md (each case's pass criteria, at 1 rank). The same distances in 3D: "
                "[collision_study_3d.md](collision_study_3d.md).\n")
    L = [title, head, model + why + "; ".join(label(d) for d in dists) + what]
    L.append(M.md_table(["case / metric"] + [label(d) + (" (scenes)" if d == SCENES else "") for d in dists],
                        rows + walls) + "\n")
    fits = {(d, T): res[(d, f"wave_T{T:g}")]["fit"] for d in dists for T in WR.PERIODS
            if res.get((d, f"wave_T{T:g}")) and "fit" in res[(d, f"wave_T{T:g}")]}
    if fits:
        same, curves = set(), []   # a variant whose array reads exactly as another's is not drawn again
        for (d, T), f in fits.items():
            twin = next((e for e in dists if e != d and dists.index(e) < dists.index(d) and (e, T) in fits
                         and np.array_equal(fits[(e, T)]["H"], f["H"])), None)
            if twin:
                same.add(f"{label(d)} as {label(twin)}")
            else:
                curves.append((T, label(d), f, f"C{dists.index(d)}"))
        WR.array_plot(os.path.join(args.docs, "img", "collision_study.png"), curves, ", l0 = 10 mm")
        L.append("The gauge array's first-harmonic heights (points) and the fit (lines) at each distance; dashed: "
                 "the target" + ("; not drawn, because their arrays read exactly the same: " + ", ".join(sorted(same))
                                 if same else "") + ".\n\n![the array at each distance](img/collision_study.png)\n")
    M.write_doc(os.path.join(args.docs if not args.quick else args.workdir,
                             "collision_study_3d.md" if three else "collision_study.md"), L)
    return 0 if all(r and r["s"]["status"] == "ok" for r in res.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
