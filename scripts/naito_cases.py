#!/usr/bin/env python3
"""Naito & Sueyoshi (2002), Cases A-E (input/naito2002_case?.yaml, the
reconstruction of docs/naito2002_reconstruction.md). Writes docs/naito2002.md
and docs/img/naito_*.png; every number in the report comes from the runs made
(or reused, when the same command line and scene already ran to the end) by
this script, and from scripts/naito_hydrostatics.py.

  - initial particle counts of the scenes at the paper's l0 = 2.5 mm;
  - the intact hull's natural roll period: free decay from 10 degrees in open
    water (input/naito2002_roll_decay.yaml) against the linear estimate and
    Case C's wave period;
  - roll against time for all cases (cf. the paper's Fig. 3);
  - the damaged hulls (B, E): the water in the compartment against time and
    the heel they settle at against the flooded hydrostatics;
  - snapshots of Case B every 1.0 s coloured by pressure (cf. Fig. 4).

The damaged hull's walls between sea and compartment are 1.5 cm, three
particles at l0 = 5 mm: Cases B and E run at 5 mm only. The five cases at
the paper's 2.5 mm are `--paper` (docs/naito2002_paper.md, at the scenes'
collision distance; session 30 ran it with `--cases CEABD --taller ABCDE`).
"""
import argparse
import functools
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402
import naito_hydrostatics as NH  # noqa: E402
import validate_bodies as V  # noqa: E402  (roll analysis, run execution)

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RHO = 1000.0
NAITO = "input/naito2002_case{}.yaml"
DECAY = "input/naito2002_roll_decay.yaml"
CASES = "ABCDE"
DAMAGED = "BE"
PAPER = {"A": 29655, "B": 29886, "C": 29655, "D": 29655, "E": 29886}
_INTACT = NH.intact_hydrostatics()   # the intact round-bilge hull of A, C, D (scene headers), KG its centroid
INERTIA, MASS, GM, BM, BREADTH = (_INTACT[k] for k in ("inertia", "mass", "gm", "bm", "breadth"))
# the damaged hull of B and E with its compartment dry: the box outline, KG = 0.05 m (Case E)
BOX_INERTIA, BOX_MASS, BOX_GM = 0.020672, 7.5, 0.0125
BOX_DECAY = {"bodies_0_type": "box", "bodies_0_min": "0.725,0.15", "bodies_0_max": "0.875,0.25",
             "bodies_0_mass": BOX_MASS, "bodies_0_inertia": BOX_INERTIA}
DOCS = os.path.join(M.ROOT, "docs")
IMG = "naito"   # prefix of the report's images; naito_paper for --paper
HEEL = 10.0   # deg, the decays' initial heel and the held case's
DEPTH = 0.2   # the cases' water depth [m]
FLOOD_HEEL = -20.0   # deg, initial heel of the flooded decay: the opening (right side) under water
# the same hull held in roll at a larger heel while it floods, let go at the time given: its free roll about the
# flooded heel (about -21 deg) starts some 14 deg away, where the one let go at FLOOD_HEEL rolls 1-2 deg about it
FLOOD_HOLD, FLOOD_RELEASE = -35.0, 2.0   # deg, s
REALISATIONS = 3     # more runs of the dry and flooded decays, their heel moved by 0.01 deg each: other particle paths
REALISED = re.compile(r"_r\d+$")   # such a run's key ends in _r1, _r2, ...
MOORING = 20.0   # N/m per m: sway period 2 pi sqrt(m / k) about 4 s with the added mass, four wave periods
MOORED = f"moored ({MOORING:g} N/m per m)"   # its label in the sway section
PAPER_SP = 0.0025   # the paper's spacing [m]
# the tank's walls raised from 0.34 to 0.5 m (the piston keeps its 0.34 m): at 2.5 mm the run-up on the
# beach went over the 0.34 m left wall in Cases A and E (naito2002_reconstruction.md, sessions 14-15)
TALL_TANK = 0.5
TALLER_TANK = 0.8   # Case B's: at 0.5 m a jet of its run-up went over the left wall at 4.66 s (session 16)


def plan(args):
    """(key, scene, outdir, options) of every run, longest first (two run at a time)."""
    q = args.quick

    def shell(sp):   # box shells: the 1 cm shell where the lattice allows, at least 2 layers
        return {"bodies_0_shell": max(2, int(round(0.01 / sp)))} if sp > 0.0025 else {}

    def decay(sp):
        return (f"decay_{sp:g}", DECAY, {"spacing": sp, "end_time": 0.2 if q else 3.0, "output_interval": 0.5})

    def decay_box(sp):   # Case E's hull dry (its outline, mass, KG and inertia): the period flooding shifts
        return (f"decaybox_{sp:g}", DECAY, {"spacing": sp, "end_time": 0.2 if q else 3.0, "output_interval": 0.5,
                                            **BOX_DECAY, **shell(sp)})

    def heel(sp):   # Case C's hull held at 10 deg in the still tank (wave maker off)
        return (f"heel_{sp:g}", NAITO.format("C"), {"spacing": sp, "end_time": 0.2 if q else 1.0, "output_interval": 0.5,
                                                   "bodies_0_fix": "x,z,roll", "bodies_0_heel": HEEL, "walls_4_motion": "none"})

    def old_step(sp, per_time=False):   # Case E with the step bound the scenes had until session 9 (signal_speed 4),
        # with the relaxation per step they had then, or per unit time as now (source_relaxation_dt)
        return (f"caseE_{sp:g}_signal4" + ("_per_time" if per_time else ""), NAITO.format("E"),
                {"spacing": sp, "end_time": 0.2 if q else 1.0, "output_interval": 0.1, "signal_speed": 4,
                 **({} if per_time else {"source_relaxation_dt": 0})})

    def case(c, sp, end=None):   # end: a longer run (the resonant roll of Case C still grows at 6 s)
        o = {"spacing": sp, "end_time": 0.2 if q else end or args.end, "output_interval": 0.1}
        return (f"case{c}_{sp:g}" + (f"_{end:g}s" if end else ""), NAITO.format(c), o)

    def flooded(sp):   # Case E's damaged hull let go at a heel in still water: it floods, then rolls freely
        return (f"flooded_E_{sp:g}", NAITO.format("E"), {"spacing": sp, "end_time": 0.2 if q else 8.0, "output_interval": 0.25,
                                                          "walls_4_motion": "none", "bodies_0_heel": FLOOD_HEEL})

    def flooded_held(sp):   # the same, held in roll at a larger heel while it floods, then let go
        _key, scene, o = flooded(sp)
        return (f"flooded_E_held_{sp:g}", scene, {**o, "bodies_0_heel": FLOOD_HOLD, "bodies_0_fix": "roll",
                                                   "bodies_0_release": 0.1 if q else FLOOD_RELEASE})

    def sway_held(c, sp):   # the intact hull with its sway held (heave and roll free): no drift, no sway
        return (f"swayheld_{c}_{sp:g}", NAITO.format(c), {"spacing": sp, "end_time": 0.2 if q else args.end, "output_interval": 0.5,
                                                          "bodies_0_fix": "x"})

    def moored(sp):   # Case C's free hull on a soft mooring: the drift held back, the sway at the wave period free
        return (f"moored_C_{sp:g}", NAITO.format("C"), {"spacing": sp, "end_time": 0.2 if q else args.end, "output_interval": 0.5,
                                                        "bodies_0_mooring": MOORING})

    def realisation(run, i):   # the same run, its initial heel 0.01 i deg larger: physically the same, another particle path
        key, scene, o = run
        return (f"{key}_r{i}", scene, {**o, "bodies_0_heel": round(o.get("bodies_0_heel", HEEL) + 0.01 * i, 2)})

    counts = [(f"count_{c}", NAITO.format(c), {"end_time": 0.001, "output_interval": 0.001}) for c in CASES]
    if args.paper:   # the five cases at the paper's 2.5 mm, in the tall tank, with their particle counts there
        def tall(c):
            return {"walls_0_max": f"1.08,{TALLER_TANK if c in args.taller else TALL_TANK:g}"}
        runs = [r for c in "AB" for r in (counts[CASES.index(c)], (f"count_{c}_tall", NAITO.format(c),
                                                                     {"end_time": 0.001, "output_interval": 0.001, **tall(c)}))]
        cd = {"collision_distance": args.collision_distance} if args.collision_distance is not None else {}
        runs += [(f"case{c}_{PAPER_SP:g}_tall", NAITO.format(c), {"spacing": PAPER_SP, "end_time": 0.2 if q else args.end,
                                                                 "output_interval": 0.1, **tall(c), **cd}) for c in args.cases]
    elif q:
        runs = [case("E", 0.01), decay(0.02)] + counts[:2]
    else:
        runs = [decay(0.005), decay_box(0.005)] + [case(c, 0.005) for c in "CEB"] + counts + [heel(0.005)] + [case(c, 0.01) for c in "ACD"] + \
            [old_step(0.005), old_step(0.005, True), case("C", 0.005, 10.0), flooded(0.005), flooded_held(0.005)] + \
            [sway_held(c, 0.005) for c in "CA"] + [moored(0.005)] + \
            [realisation(r(0.005), i) for r in (decay_box, flooded, flooded_held) for i in range(1, REALISATIONS + 1)]
        if args.all_fine:
            runs += [case(c, 0.005) for c in "AD"]
    return [(k, s, os.path.join(args.workdir, k), o) for k, s, o in runs]


def cases_text(cases):
    return "Case " + cases[0] if len(cases) == 1 else "Cases " + ", ".join(cases[:-1]) + " and " + cases[-1]


def img(name):
    return os.path.join(DOCS, "img", f"{IMG}_{name}.png")


def tank_height(opts):
    """The height of a run's tank walls [m]: the scenes' 0.34 m unless the run raised them."""
    return float(opts.get("walls_0_max", "0,0.34").split(",")[1])


def added_inertia():
    """Flat plate of breadth B rolling on the free surface, pi rho (B/2)^4 / 16."""
    return math.pi * RHO * (BREADTH / 2) ** 4 / 16


@functools.lru_cache(maxsize=None)   # the tables and texts ask for the same few values many times
def scene_number(path, key):
    """The first value of `key:` in a Naito scene (the wave maker's `period`, the `collision_distance`)."""
    with open(os.path.join(M.ROOT, path)) as f:
        return float(re.search(r"^\s*" + key + r":\s*([0-9.eE+-]+)", f.read(), re.M).group(1))


def scene_period(path):
    return scene_number(path, "period")


def wave_height(c):
    """The wave height Case c's scene asks for [m]."""
    return scene_number(NAITO.format(c), "wave_height")


def bed_swing(c):
    """Linear theory's pressure swing at the bed under Case c's waves, over the bed's hydrostatic pressure."""
    return 0.5 * wave_height(c) / DEPTH / math.cosh(V.wavenumber(scene_period(NAITO.format(c)), DEPTH) * DEPTH)


def l0_range(sp):
    """The cases' wave heights in spacings of sp: '12' or '8-12'."""
    lo, hi = (f(map(wave_height, CASES)) / sp for f in (min, max))
    return f"{lo:g}" if lo == hi else f"{lo:g}-{hi:g}"


def heights_text():
    """The cases' wave heights, grouped: 'H = 0.06 m in Cases A, B, C, D and E'."""
    by = {}
    for c in CASES:
        by.setdefault(wave_height(c), []).append(c)
    return "H = " + ", ".join(f"{h:g} m in {cases_text(cs)}" for h, cs in sorted(by.items(), reverse=True))


def flood_water(out, case, sp):
    """Mass of fluid inside the damaged hull's compartment [kg/m] at each
    snapshot: particles mapped to the body frame with the hull's x, z, roll
    of series.csv, tested against scripts/naito_hydrostatics.py's compartment."""
    from matplotlib.path import Path
    ser = M.read_series(out)
    comp = Path(NH.shape(NH.COMPARTMENT))
    g0 = NH.COG[case]
    ts, ms = [], []
    for p in M.snapshots(out):
        d = M.read_snapshot(p, ("position", "kind"))
        i = int(np.argmin(np.abs(ser["t"] - d["time"])))
        th = math.radians(ser["hull_roll"][i])
        r = d["position"][d["kind"] == 0, :2] - [ser["hull_x"][i], ser["hull_z"][i]]
        c, sn = math.cos(th), math.sin(th)
        xb = np.column_stack([c * r[:, 0] + sn * r[:, 1], -sn * r[:, 0] + c * r[:, 1]]) + g0
        ts.append(d["time"])
        ms.append(RHO * sp * sp * np.count_nonzero(comp.contains_points(xb)))
    o = np.argsort(ts)
    return np.array(ts)[o], np.array(ms)[o]


def line_figure(name, curves, ylabel, hline=None):
    """A figure of [(label, x, y)] against t, saved as docs/img/naito_<name>.png."""
    fig, ax = plt.subplots(figsize=(8, 2.6))
    for label, x, y in curves:
        ax.plot(x, y, label=label)
    if hline:
        ax.axhline(hline[0], color="0.5", ls="--", lw=0.8, label=hline[1])
    ax.set_xlabel("t [s]")
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(img(name), dpi=110)
    plt.close(fig)


@functools.lru_cache(maxsize=None)   # read once per run: the cases' table and the time-step section share it
def bottom_pressure(out):
    """The pressure field's health: per snapshot from t = 0.2 s, the median over the fluid within 5 cm of
    the bottom of p / (rho g (h - z)), and the fraction of all fluid at zero pressure (negative pressures
    are clamped to zero); returns the median's mean, rms spread over the snapshots and lowest value, and
    the largest zero-pressure fraction (the median is about 1 and steady, and the fraction a few per cent,
    where the pressure holds the water up)."""
    vals, zero = [], []
    for p in M.snapshots(out):
        d = M.read_snapshot(p, ("position", "pressure", "kind"))
        x = d["position"]
        fl = d["kind"] == 0
        sel = fl & (x[:, 1] < 0.05)
        if d["time"] >= 0.2 and np.any(sel):
            vals.append(float(np.median(d["pressure"][sel] / (RHO * 9.81 * (DEPTH - x[sel, 1])))))
            zero.append(float(np.mean(d["pressure"][fl] <= 0)))
    if not vals:
        return (float("nan"),) * 4
    return float(np.mean(vals)), float(np.std(vals)), float(np.min(vals)), float(np.max(zero))


@functools.lru_cache(maxsize=None)   # health() asks for it in every table a run appears in
def pressure_noise(out):
    """The solver's pressure noise (series p_noise, rho g l0): mean over t >= 0.2 s and the largest value."""
    ser = M.read_series(out)
    sel = ser["t"] >= 0.2
    return (float(np.mean(ser["p_noise"][sel])), float(np.max(ser["p_noise"][sel]))) if np.any(sel) else (float("nan"),) * 2


def health(out):
    """Table cell and verdict of bottom_pressure, with the solver's pressure noise."""
    m, sd, _, z = bottom_pressure(out)
    ok = abs(m - 1) < 0.15 and sd < 0.15
    pn = pressure_noise(out)[0]
    return f"{m:.2f} ± {sd:.2f}" + ("" if ok else " **unsteady**") + f"; zero p ≤ {100 * z:.0f} %; noise {pn:.2f}", ok


def force_noise(out, c):
    """The hull's vertical fluid force over t >= 0.5 s against its weight: the spread of its step values
    and their step-to-step jump (rms of successive differences / sqrt 2: equal to the spread for noise
    uncorrelated from step to step, far below it for a force that swings with the waves)."""
    ser = M.read_series(out)
    f = ser["hull_fz"][ser["t"] >= 0.5] / ((BOX_MASS if c in DAMAGED else MASS) * 9.81)
    if f.size < 3:
        return float("nan"), float("nan")
    return float(np.std(f)), float(np.sqrt(np.mean(np.diff(f) ** 2) / 2))


def step_ms(out):
    """The median time step of a run [ms]."""
    return 1e3 * float(np.median(M.read_series(out)["dt"][1:]))


def counts_section(runs, res, A):
    tab = []
    for key, scene, out, opts in runs:
        if key.startswith("count_") and res.get(key):
            c = key.split("_")[1]
            n = res[key]["particles"]
            tab.append([c, "damaged" if c in DAMAGED else "intact", tank_height(opts), n, PAPER[c], f"{100 * (n / PAPER[c] - 1):+.2f} %"])
    if tab:
        A("## Particle counts\n")
        A("Initial particle counts at l0 = 2.5 mm (`summary.json` \"particles\" of a one-step run) against the "
          "paper's, with the scenes' 0.34 m tank walls" + (" and in the tall tank" if any(tank_height(o) != 0.34 for *_, o in runs) else "") + ":\n")
        A(M.md_table(["case", "hull", "tank walls [m]", "particles", "paper", "difference"], tab) + "\n")


def decay_section(runs, res, A, S):
    t_est = NH.roll_period(INERTIA, added_inertia(), MASS, GM)
    t_c = scene_period(NAITO.format("C"))
    tab, curves = [], []
    for key, scene, out, opts in runs:
        if key.startswith("decay_") and res.get(key):
            a = V.roll_analysis(out, "hull")
            sp = float(opts["spacing"])
            step = f"{step_ms(out):.2g} ms"
            curves.append((f"l0 = {sp:g} m", a["t"], a["th"]))
            tab.append([f"{sp:g}", step, health(out)[0], res[key]["particles"], f"{a['T']:.3f}", f"{a['T_all']:.3f}",
                        f"{100 * (a['T'] / t_est - 1):+.1f} %", f"{100 * (t_c / a['T'] - 1):+.1f} %", f"{a['zeta']:.3f}",
                        f"{res[key]['wall_time_s']:.0f}"])
            S.append(f"Intact hull, free roll decay at l0 = {sp:g} m: period {a['T']:.3f} s (linear estimate "
                     f"{t_est:.3f} s, Case C's waves {t_c:g} s), ζ = {a['zeta']:.3f}.")
    if not tab:
        return
    A("## The intact hull's natural roll period\n")
    A(f"Free decay of the intact hull of Cases A, C and D (round bilges, KG {_INTACT['kg']:.4f} m, GM {GM:.4f} m) "
      f"from 10° of heel in water 0.2 m deep, the Naito tank's "
      f"depth, with damping zones at both ends so that no reflected wave returns (`{DECAY}`, standard MPS as the "
      "cases). Period from the zero crossings of the first two cycles "
      "(and of all), damping ratio ζ from the mean decrement of the first four half cycles, as in bodies.md (b). "
      f"Linear estimate with the flat-plate added inertia π ρ (B/2)⁴/16 = {added_inertia():.5f} kg m²/m: "
      f"**{t_est:.3f} s**; Case C's wave period: **{t_c:g} s**, where the hull rolls most in the tank's waves "
      "(docs/roll_response.md, which also releases this decay from 30° and 40°, where the hull rolls a little faster, "
      "as its wall-sided righting arm predicts; until session 28 Case C had 0.96 s, a first run of this decay). Four realisations of this decay at 5 mm and collision distance 0.5, 1 and 2 "
      "ranks with and without the wall clamp gave 0.913-0.960 s and ζ 0.042-0.099 (naito2002_reconstruction.md, "
      "session 14). *Bottom pressure / hydrostatic*: the pressure field's health, the median "
      "of p / (ρ g (h − z)) over the fluid within 5 cm of the bottom, mean ± rms spread over the snapshots from "
      "t = 0.2 s (**unsteady** where it is off by more than 15 %), and the solver's pressure noise (series `p_noise`: "
      "the rms over inner fluid of P_i less its neighbours' weighted mean, in ρ g l0; mean over t ≥ 0.2 s; the scenes "
      "stop at 3, docs/numerics.md).\n")
    A(M.md_table(["l0 [m]", "time step", "bottom pressure / hydrostatic", "particles", "T (2 cycles) [s]", "T (all) [s]", "T vs estimate",
                  "Case C period vs T", "ζ", "wall [s]"], tab) + "\n")
    A(f"The hull's metacentric height ({1000 * GM:.1f} mm) is a small difference of KB + BM and KG "
      f"({_INTACT['kb'] + BM:.4f} and {_INTACT['kg']:.4f} m), "
      "1.4 spacings at l0 = 1 cm and 3 at 5 mm, so the restoring moment, and with it the period, is sensitive to "
      "the pressure's noise and to the step.\n")
    box = [(k, out) for k, _s, out, _o in runs if k.startswith("decaybox_") and not REALISED.search(k) and res.get(k)]
    for k, out in box:
        a = V.roll_analysis(out, "hull")
        A(f"Case E's damaged hull with its compartment dry is the box outline without the round bilges "
          f"(mass {BOX_MASS} kg/m, KG 0.05 m, GM {BOX_GM} m, I_G {BOX_INERTIA} kg m²/m, a 1 cm box shell); the same "
          f"decay with that hull (`{k}`, {', '.join(f'{o} {v}' for o, v in BOX_DECAY.items())}, a shell of 2 layers): "
          f"period {a['T']:.3f} s over the first two cycles, ζ = {a['zeta']:.3f} (the round-bilge hull above: less "
          "damping and a shorter period). The flooded hull's period below is compared with this one.\n")
        S.append(f"Box hull (Case E's, dry), free roll decay at l0 = {float(k.split('_')[1]):g} m: period {a['T']:.3f} s, "
                 f"ζ = {a['zeta']:.3f}.")
    for key, scene, out, opts in runs:
        if key.startswith("heel_") and res.get(key):
            ser = M.read_series(out)
            phi = math.radians(HEEL)
            ref = -MASS * 9.81 * math.sin(phi) * (GM + BM / 2 * math.tan(phi) ** 2)   # wall-sided at 10 deg
            win = ser["t"] >= 0.4
            mom = float(np.mean(ser["hull_m"][win]))
            se = V.block_se(ser["t"], ser["hull_m"], 0.4)
            A(f"Held at {HEEL:g}° in the still tank of Case C (l0 = {float(opts['spacing']):g} m, the cases' step, "
              f"mean over t ≥ 0.4 s): moment {mom:.4f} N m/m against the wall-sided −m g sin θ (GM + BM tan²θ / 2) = "
              f"{ref:.4f}: {100 * (mom / ref - 1):+.1f} % (± {100 * se / abs(ref):.1f} % block standard error: the moment "
              "is noisy, the decays' periods over two cycles are the steadier measure).\n")
    line_figure("decay", curves, "roll [deg]", (0, None))
    A("![roll decay](img/naito_decay.png)\n")


def case_runs(runs, res):
    """{case: [(spacing, t, roll, out, opts, summary)]}, finest first."""
    got = {}
    for key, scene, out, opts in runs:
        if key.startswith("case") and "_signal4" not in key and res.get(key):
            ser = M.read_series(out)
            got.setdefault(key[4], []).append((float(opts["spacing"]), ser["t"], ser["hull_roll"], out, opts, res[key]))
    for c in got:
        got[c].sort(key=lambda r: r[0])
    return got


def step_section(runs, res, A, S):
    tab = []
    for key, scene, out, opts in runs:
        if key in ("caseE_0.005_signal4", "caseE_0.005_signal4_per_time", "caseE_0.005") and res.get(key):
            s = res[key]
            old, per_time = key.endswith("_signal4"), key.endswith("_per_time")
            pn = s["pressure_noise"]
            cell = health(out)[0] if s["sim_time"] > 0.2 else f"n/a (stopped at {s['sim_time']:.3g} s, before 0.2 s)"
            bound = ("signal_speed 4, relaxation per step (until session 9)" if old else
                     "signal_speed 4, relaxation per unit time" if per_time else "dt_max, Courant (now)")
            tab.append([key, bound, f"{step_ms(out):.2g}",
                        cell, f"{pn['max_mean']:.2f} at t = {pn['t_max_mean']:.3g} s", s["status"],
                        s["message"] or "ran to the end"])
            if old:
                S.append(f"The time-step bound the Naito scenes had until session 9 (signal_speed 4, {step_ms(out):.2g} ms "
                         f"at l0 = 5 mm) in Case E: status {s['status']} at t = {s['sim_time']:.3g} s, pressure noise "
                         f"{pn['max_mean']:.2f} ρ g l0 (limit {pn['limit']:g}); the scenes now use dt_max.")
            elif per_time:
                S.append(f"The same bound with the source's relaxation per unit time (the scenes' source_relaxation_dt): "
                         f"status {s['status']} at t = {s['sim_time']:.3g} s, pressure noise {pn['max_mean']:.2f} ρ g l0.")
    if not tab:
        return
    A("## The time step\n")
    A("Until session 9 the Naito scenes bounded the step by courant l0 / signal_speed with `signal_speed: 4` "
      "(added for the waves at 1 cm, where dt = 1 ms had made them 17-24 % low). At l0 = 5 mm that is 0.25 ms, "
      "and the pressure field does not hold the water up: it swings between zero and several times hydrostatic "
      "from one snapshot to the next, most fluid particles are flagged free surface, and within a second the water "
      "turns to spray, with nothing lost; until this session the run then ended with status ok. The solver now "
      "measures the noise (series `p_noise`, docs/numerics.md) and the Naito scenes set `pressure_noise_limit: 3`, "
      "so the same run now stops itself with a diagnosis. The rows below are Case E at 5 mm with that bound "
      "(asked for 1 s), once with the source's relaxation per step as then and once per unit time as the scenes "
      "have it now (`source_relaxation_dt: 1.0e-3`: at 0.25 ms the relaxation is a quarter of 0.2), and with the "
      "scenes' step now (dt_max 1 ms and the Courant bound); the health column is as "
      "in the tables above (for a stopped run over the snapshots it wrote). The session-8 runs at 5 mm (Case C "
      "12.5°, Case E capsized; bodies.md at 1e01501) were made with the old bound and are void.\n")
    A(M.md_table(["run", "step bound", "dt [ms]", "bottom pressure / hydrostatic; noise", "largest noise (0.02 s mean) [ρ g l0]",
                  "status", "message"], tab) + "\n")


def harmonics_section(got, A, t0=2.5):
    """First harmonics at the wave period over whole periods from t0 (after the paddle's ramp) to the
    end: the gauges' elevation and the roll of the intact cases, and the roll per unit wave slope."""
    tab = []
    for c in CASES:
        if c in DAMAGED:
            continue
        T = scene_period(NAITO.format(c))
        k = V.wavenumber(T, DEPTH)
        for sp, t, th, out, opts, s in got.get(c, []):
            ser = M.read_series(out)
            up, down, roll = (abs(V.first_harmonic(ser["t"], ser[g] - (DEPTH if g != "hull_roll" else 0), T, t0, ser["t"][-1])[0])
                              for g in ("up_eta", "down_eta", "hull_roll"))
            tab.append([c, f"{sp:g}", f"{t[-1]:.3g}", f"{T:g}", f"{wave_height(c):g}", f"{k * wave_height(c) / 2:.3f}", f"{up:.4f}", f"{down:.4f}", f"{roll:.1f}",
                        f"{math.radians(roll) / (k * up):.2f}"])
    if not tab:
        return
    A(f"\nFirst harmonics at the wave period from t = {t0:g} s to each run's end (the intact cases): the wave "
      "asked for has amplitude H/2; the gauges see incident and reflected waves together "
      "(`up` between hull and paddle, `down` between blocks and hull); the roll per unit wave slope at `up`, "
      "roll / (k a_up), is 1/(2ζ) at a linear resonance, "
      "and about 1 well below it.\n")
    A(M.md_table(["case", "l0 [m]", "t_end [s]", "period [s]", "H asked [m]", "k H/2", "a_up [m]", "a_down [m]", "roll, 1st harmonic [deg]",
                  "roll / (k a_up)"], tab) + "\n")
    up = {(r[0], r[1]): float(r[6]) for r in tab}
    if ("A", "0.005") in up and ("C", "0.005") in up:
        A(f"At l0 = 5 mm the wave at `up` is {up[('C', '0.005')] / up[('A', '0.005')]:.2f} of Case A's in Case C: in this "
          "short tank (the paddle 0.17 m from the hull, the beach's and the hull's reflections coming back) the wave "
          "the hull meets depends on the period as well as on the height asked for; docs/roll_response.md measures "
          "the wave at the hull's place in the tank without it.\n")


def cases_section(runs, res, A, S):
    got = case_runs(runs, res)
    if not got:
        return
    A("## Roll in regular waves (cf. the paper's Fig. 3)\n")
    if IMG == "naito":
        A("The scenes are written for l0 = 2.5 mm (the paper's resolution; about 30k particles, hours for a few "
          "seconds on this machine's 2 cores); the runs here are at 5 mm (all cases; the damaged hull's 1.5 cm walls "
          f"are 3 particles) and 1 cm (A, C, D; the intact hull's 3 cm bilge radius is then 3 particles). The waves: {heights_text()}; "
          f"at 1 cm they are {l0_range(0.01)} l0 high, at 5 mm {l0_range(0.005)} l0. The paper's 2.5 mm, in a tank with taller walls: docs/naito2002_paper.md.\n")
    else:
        taller = [c for c in sorted(got) if got[c][0][4].get("walls_0_max") == f"1.08,{TALLER_TANK:g}"]
        A(f"The scenes at the paper's l0 = 2.5 mm (waves {heights_text()}, up to {max(map(wave_height, CASES)) / PAPER_SP:g} l0 high; "
          "the hull's breadth 60 l0), in the "
          + (f"tank with {TALLER_TANK:g} m walls.\n" if len(taller) == len(got) else
             f"tank with {TALL_TANK:g} m walls" + (f" ({TALLER_TANK:g} m for {cases_text(taller)})" if taller else "") + ".\n"))
    tab = []
    for c in CASES:
        for sp, t, th, out, opts, s in got.get(c, []):
            late = t > 0.5 * t[-1]
            tab.append([c, f"{sp:g}", "damaged" if c in DAMAGED else "intact",
                        f"{scene_period(NAITO.format(c)):g}", f"{step_ms(out):.2g}", health(out)[0],
                        "{:.2f} / {:.2f} W".format(*force_noise(out, c)), s["particles"], f"{t[-1]:.3g}", f"{np.max(np.abs(th)):.1f}",
                        f"{np.mean(th[late]):+.1f}", f"{0.5 * (np.max(th[late]) - np.min(th[late])):.1f}",
                        f"{s['wall_time_s']:.0f}", s["status"]])
    A(M.md_table(["case", "l0 [m]", "hull", "wave period [s]", "dt [ms]", "bottom pressure / hydrostatic",
                  "hull force from t = 0.5 s: spread / step-to-step jump", "particles", "t_end [s]", "max |roll| [deg]",
                  "mean roll, 2nd half [deg]", "half range, 2nd half [deg]", "wall [s]", "status"], tab) + "\n")
    swing = [f"{r[0]} at {r[1]}" for r in tab if "unsteady" in r[5]]
    bad = [bottom_pressure(out) for c in CASES for *_, out, _o, _s in got.get(c, []) if not health(out)[1]]
    allp = [bottom_pressure(out) for c in CASES for *_, out, _o, _s in got.get(c, [])]
    if swing:
        A(f"Bottom pressure off hydrostatic by more than 15 % over the snapshots ({', '.join(swing)}), while the "
          "particle-scale noise stays near 1 ρ g l0 in the same runs. Under the waves' own pressure (at most "
          f"± {100 * max(bed_swing(c) for c in CASES):.0f} % of the bed's hydrostatic, linear theory for each case's "
          "height and period) the median should stay within a few per cent. At the low snapshots "
          f"(medians down to {min(b[2] for b in bad):.2f}) up to {100 * max(b[3] for b in bad):.0f} % of the fluid "
          "sits at zero pressure (negative, clamped), against a few per cent in a calm tank. The hull's force column "
          "shows what the snapshots catch: where the step-to-step jump of the force comes near its spread, the pressure "
          "field jumps from one step to the next about a mean that holds the hull up (the relaxed source's noise in "
          "time), and each snapshot is one step of it. **Open.**\n")
    elif allp:
        A(f"Every run's bottom pressure holds within 15 % of hydrostatic over its snapshots (medians "
          f"{min(b[0] for b in allp):.2f}-{max(b[0] for b in allp):.2f}, spread at most ± {max(b[1] for b in allp):.2f}, "
          f"lowest single snapshot {min(b[2] for b in allp):.2f}), and at most {100 * max(b[3] for b in allp):.0f} % of "
          "the fluid is at zero pressure at any snapshot. Until session 11 the same scenes' snapshots at 5 mm caught "
          "up to 80 % of the water at zero pressure: the solver halved the step that landed on each output time, and "
          "the standard source (∝ 1/dt²) overshot at that very step, which the hull felt as a force spike "
          "(naito2002_reconstruction.md, 'Manual runs, session 11'). The step no longer shortens for output.\n")
    A("Against the behaviour the paper describes (computed from the runs above; 'second half' = the second half "
      "of each run):\n")
    for sp, t, th, out, opts, s in got.get("C", []):
        late = t > 0.5 * t[-1]
        others = [(o, float(np.max(np.abs(r[2]))), r[5]) for o in "AD" for r in got.get(o, []) if r[0] == sp]
        mx = float(np.max(np.abs(th)))
        A(f"- **Case C** (wave period {scene_period(NAITO.format('C')):g} s, where the hull rolls most in these waves, "
          "docs/roll_response.md; paper: "
          f"roll over 30°), l0 = {sp:g} m, {t[-1]:.3g} s: max |roll| {mx:.1f}°, half range in the second half "
          f"{0.5 * (np.max(th[late]) - np.min(th[late])):.1f}°"
          + (" (" + ", ".join(f"Case {o} {v:.1f}°" + ("" if so["status"] == "ok" else f" until it stopped ({so['status']}) at "
                                                          f"{so['sim_time']:.2f} s") for o, v, so in others)
             + " at the same spacing, off resonance)" if others else "")
          + f"; the wall clamp put {s.get('wall_clamps', 0)} fluid particles back out of the hull or the walls"
          + (". Over 30°: **reproduced**." if mx > 30 else ". **Not** over 30°."))
        dec = [r for r in runs if r[0] == f"decay_{sp:g}" and res.get(r[0])]
        if dec:
            zeta = V.roll_analysis(dec[0][2], "hull")["zeta"]
            tc = scene_period(NAITO.format("C"))
            k = V.wavenumber(tc, DEPTH)
            lin = math.degrees(k * wave_height("C") / 2 / (2 * zeta))
            ser = M.read_series(out)
            win = ser["t"] > 0.5 * ser["t"][-1]
            per = max(1, int(round(tc / np.median(np.diff(ser["t"][win])))))   # samples per wave period
            up = ser["up_eta"][win]
            h_up = float(np.mean([np.ptp(up[i:i + per]) for i in range(0, up.size - per + 1, per)]))
            A(f"  An upper bound, a linear resonance at this period with the wave slope as the excitation, "
              f"φ = (k H/2) / (2ζ) with ζ = {zeta:.3f} from the decay at the same spacing and H = {wave_height('C'):g} m: "
              f"{lin:.0f}°; the run reached {mx / lin:.2f} of that (gauge `up`, between hull and paddle, incident and "
              f"reflected together: crest to trough {h_up:.4f} m per period over the second half).")
        S.append(f"Case C at l0 = {sp:g} m, {t[-1]:.3g} s: max |roll| {mx:.1f}° (paper: over 30°).")
    for c in "AD":   # an intact case that stopped itself: how far it got, and why
        for sp, t, th, out, opts, s in got.get(c, []):
            if s["status"] != "ok":
                S.append(f"Case {c} at l0 = {sp:g} m stopped itself ({s['status']}) at {t[-1]:.2f} s: {s['message']}; "
                         f"max |roll| until then {np.max(np.abs(th)):.1f}°.")
            else:
                late = t > 0.5 * t[-1]
                S.append(f"Case {c} at l0 = {sp:g} m, {t[-1]:.3g} s: max |roll| {np.max(np.abs(th)):.1f}°, half range in the "
                         f"second half {0.5 * (np.max(th[late]) - np.min(th[late])):.1f}°.")
    harmonics_section(got, A)
    flood = damaged_section(got, A, S)
    fig, axs = plt.subplots(len(CASES), 1, figsize=(8, 1.7 * len(CASES)), sharex=True)
    for ax, c in zip(axs, CASES):
        for sp, t, th, out, opts, s in got.get(c, []):
            ax.plot(t, th, lw=0.9, label=f"l0 = {sp:g} m, {t[-1]:.3g} s")
        ax.axhline(0, color="0.6", lw=0.5)
        ax.set_ylabel(f"Case {c}\nroll [deg]")
        if got.get(c):
            ax.legend(fontsize=6, loc="upper left")
    axs[-1].set_xlabel("t [s]")
    fig.suptitle("Roll of the hull in regular waves (cf. Naito & Sueyoshi Fig. 3)", fontsize=10)
    fig.tight_layout()
    fig.savefig(img("fig3"), dpi=110)
    plt.close(fig)
    A(f"![Fig. 3](img/{IMG}_fig3.png)\n")
    if flood:
        line_figure("flooding", [(f"Case {c}, l0 = {sp:g} m", fw["t"], fw["m"]) for (c, sp), fw in flood.items()],
                    "water in the\ncompartment [kg/m]", (next(iter(flood.values()))["cap"], "compartment full"))
        A(f"![flooding](img/{IMG}_flooding.png)\n")
    fig4(got, A)


def damaged_section(got, A, S):
    cap = NH.area_centroid(NH.shape(NH.COMPARTMENT))[0] * RHO
    pred = {c: flooded_equilibrium(c) for c in DAMAGED}
    flood = {}
    for c, desc in (("E", "damaged, normal KG; paper: heels over as water floods in, settles at a new equilibrium soon"),
                    ("B", "damaged, low KG; paper: the equilibrium hardly moves")):
        for sp, t, th, out, opts, s in got.get(c, []):
            tf, mf = flood_water(out, c, sp)
            last = t > t[-1] - 1.5
            fw = dict(t=tf, m=mf, cap=cap, end=float(np.mean(mf[tf > tf[-1] - 1.0])), settled=float(np.mean(th[last])),
                      spread=float(np.std(th[last])), maxabs=float(np.max(np.abs(th))))
            first = tf[np.argmax(mf > 0.05 * cap)] if np.any(mf > 0.05 * cap) else float("nan")
            flood[(c, sp)] = fw
            verdict = ("the hull **capsized** (past 90°)" if fw["maxabs"] > 90 else
                       "it heeled to a new equilibrium" if abs(fw["settled"]) > 3 else
                       "the equilibrium hardly moved (|mean heel| ≤ 3°)")
            ok = (c == "E" and abs(fw["settled"]) > 3 and fw["maxabs"] <= 90) or (c == "B" and abs(fw["settled"]) <= 3)
            A(f"- **Case {c}** ({desc}), l0 = {sp:g} m, {t[-1]:.3g} s: water in the compartment "
              + (f"passes 5 % of full at t = {first:.1f} s, " if np.isfinite(first) else "stays below 5 % of full, ")
              + f"{fw['end']:.2f} kg/m over the last second ({cap:.2f} when full); mean roll over the last 1.5 s "
              f"{fw['settled']:+.1f}° (± {fw['spread']:.1f}° rms), max |roll| {fw['maxabs']:.1f}°; the flooded "
              f"hydrostatics (compartment open to the sea, scripts/naito_hydrostatics.py) settle at {pred[c][0]:+.1f}°. "
              f"{verdict[0].upper() + verdict[1:]}: " + ("**consistent** with the paper." if ok else "**not** what the paper describes."))
            S.append(f"Case {c} at l0 = {sp:g} m: mean roll over the last 1.5 s {fw['settled']:+.1f}°, "
                     f"max |roll| {fw['maxabs']:.1f}°, compartment water {fw['end']:.2f} of {cap:.2f} kg/m "
                     f"(flooded hydrostatics: {pred[c][0]:+.1f}°).")
    est, t_int, jw, jc = flooded_estimates()
    A(f"- Case E's resonance after flooding: the flooded hydrostatics give a restoring slope of {pred['E'][1]:.4f} m "
      f"per unit hull weight at {pred['E'][0]:+.1f}° (dry GM {BOX_GM} m). The linear roll period against "
      f"{t_int:.3f} s dry (same flat-plate added inertia) depends on how much of the compartment's water turns with "
      f"the hull: as a rigid mass ({jw:.4f} kg m²/m about G, an upper bound of its inertia) {est['rigid'][0]:.3f} s "
      f"({100 * est['rigid'][1]:+.1f} %); carried with the compartment but not turning about its own centroid (its "
      f"{jc:.4f} kg m²/m about G from the centroid's offset alone, as water that does not spin with its tank) "
      f"{est['carried'][0]:.3f} s ({100 * est['carried'][1]:+.1f} %); with no inertia at all {est['none'][0]:.3f} s "
      f"({100 * est['none'][1]:+.1f} %). Every one is a shift to a higher frequency, as the paper says. "
      + ("Measured below (Flooded hull in still water).\n" if IMG == "naito" else "Measured at 5 mm in naito2002.md (Flooded hull in still water).\n"))
    return flood


@functools.lru_cache(maxsize=None)
def flooded_equilibrium(case):
    """The damaged hull's flooded equilibrium nearest upright: (heel [deg], restoring slope [m], level)."""
    return min(NH.flooded(case), key=lambda e: abs(e[0]))


@functools.lru_cache(maxsize=None)
def flooded_estimates():
    """Case E's flooded linear roll period, by how much of the compartment's water turns with the hull: name ->
    (period [s], shift against the dry hull's); the dry period; the water's inertia about G as a rigid mass and
    from its centroid's offset alone."""
    comp, g = NH.shape(NH.COMPARTMENT), NH.COG["E"]
    a, cx, cz = NH.area_centroid(comp)
    jw = RHO * NH.polar_moment(comp, g)
    jc = RHO * abs(a) * ((cx - g[0]) ** 2 + (cz - g[1]) ** 2)
    slope = flooded_equilibrium("E")[1]
    t_int = NH.roll_period(BOX_INERTIA, added_inertia(), BOX_MASS, BOX_GM)
    est = {}
    for name, j in (("rigid", jw), ("carried", jc), ("none", 0.0)):
        t = NH.roll_period(BOX_INERTIA, added_inertia(), BOX_MASS, slope, j)
        est[name] = (t, t / t_int - 1)
    return est, t_int, jw, jc


def sway_section(runs, res, A, S):
    """The intact hull with its sway held against the free hull of the same case and spacing."""
    held = [(k, out, o) for k, _s, out, o in runs if k.startswith(("swayheld_", "moored_")) and res.get(k)]
    if not held:
        return
    got = case_runs(runs, res)
    A("## Sway held\n")
    A("The free intact hull drifts towards the beach with the waves (the mean drift force) and sways with the water. "
      "The same cases with the hull's sway held (`bodies_0_fix: x`; heave and roll free), and Case C on a soft mooring "
      f"(`bodies_0_mooring: {MOORING:g}`, a horizontal spring to the initial position: the drift held back, the sway at "
      "the wave period nearly free), against the free runs at the same spacing; the paper says its bodies move "
      "freely, so the scenes keep sway free and these runs are a diagnosis, not the reconstruction. The fluid force "
      "column is the fluid's alone (the mooring's pull is not in it):\n")
    tab = []
    for key, out, o in held:
        c, sp = key.split("_")[1], float(o["spacing"])
        ser = M.read_series(out)
        t, th = ser["t"], ser["hull_roll"]
        late = t > 0.5 * t[-1]
        way = "held" if key.startswith("swayheld_") else MOORED
        tab.append([c, f"{sp:g}", way, f"{t[-1]:.3g}", f"{np.max(np.abs(th)):.1f}", f"{0.5 * (np.max(th[late]) - np.min(th[late])):.1f}",
                    "–" if way == "held" else f"{ser['hull_x'][-1] - ser['hull_x'][0]:+.3f}",
                    f"{np.mean(ser['hull_fx'][late]):+.2f}", f"{res[key]['wall_time_s']:.0f}", res[key]["status"]])
        S.append(f"Case {c} with sway {way} at l0 = {sp:g} m: max |roll| {np.max(np.abs(th)):.1f}°" +
                 (" (paper, Case C: over 30°)." if c == "C" else "."))
        if way != "held":
            continue
        for fsp, ft, fth, fout, fo, fs in got.get(c, []):
            if fsp == sp and fo["end_time"] == o["end_time"]:
                fser = M.read_series(fout)
                fl = ft > 0.5 * ft[-1]
                tab.append([c, f"{sp:g}", "free", f"{ft[-1]:.3g}", f"{np.max(np.abs(fth)):.1f}", f"{0.5 * (np.max(fth[fl]) - np.min(fth[fl])):.1f}",
                            f"{fser['hull_x'][-1] - fser['hull_x'][0]:+.3f}", "–", f"{fs['wall_time_s']:.0f}", fs["status"]])
    A(M.md_table(["case", "l0 [m]", "sway", "t_end [s]", "max |roll| [deg]", "half range, 2nd half [deg]", "drift of the hull by the end [m]",
                  "mean horizontal fluid force, 2nd half [N/m]", "wall [s]", "status"], tab) + "\n")
    roll = {(r[0], r[2]): float(r[4]) for r in tab}
    if ("C", "held") in roll and ("A", "held") in roll:
        free = roll.get(("C", "free"), float("nan")) / roll.get(("A", "free"), float("nan"))
        A(f"Held in sway, the hull rolls {roll[('C', 'held')] / roll[('A', 'held')]:.1f} times as much at C's period "
          f"(the roll resonance) as in Case A's {scene_period(NAITO.format('A')):g} s waves; free, {free:.1f} times"
          + (": the drift and the sway, not the resonance, set the free hull's roll in this short tank" if free < 1 else "")
          + (f"; on the mooring, its drift held back, Case C rolls {roll[('C', MOORED)]:.1f}°, no more than free: the sway, "
             "not the drift.\n" if ("C", MOORED) in roll and roll[("C", MOORED)] <= roll.get(("C", "free"), 0) else ".\n"))


SPEC_F = np.linspace(1 / 1.5, 1 / 0.5, 601)   # [Hz] the band of the flooded roll's spectrum


def spectrum_peaks(p, ratio=0.8):
    """Periods [s] of the local maxima of a spectrum on SPEC_F at least `ratio` of its highest, highest first."""
    i = [j for j in range(1, p.size - 1) if p[j] >= p[j - 1] and p[j] >= p[j + 1] and p[j] >= ratio * p.max()]
    return [float(1 / SPEC_F[j]) for j in sorted(i, key=lambda j: -p[j])]


def half_power(p):
    """Periods [s] between which a spectrum on SPEC_F stays above half its peak, around the peak."""
    j = int(np.argmax(p))
    lo, hi = j, j
    while lo > 0 and p[lo - 1] >= p[j] / 2:
        lo -= 1
    while hi < p.size - 1 and p[hi + 1] >= p[j] / 2:
        hi += 1
    return float(1 / SPEC_F[hi]), float(1 / SPEC_F[lo])


def flooded_period(t, th, t0):
    """Free roll of the flooded hull from t0: the mean heel, and the period from the zero crossings of the roll
    less a quadratic trend (its first two cycles, as the decays', and all of them: the roll decays into
    the particle noise, whose crossings shorten the latter) and from its spectrum's peak (zero-padded, 0.5-1.5 s)."""
    sel = t >= t0
    tt = np.linspace(t0, t[-1], 4096)
    r = np.interp(tt, t[sel], th[sel])
    r = r - np.polyval(np.polyfit(tt, r, 2), tt)
    zc = V.zero_crossings(tt, r)
    f = np.fft.rfftfreq(16 * tt.size, tt[1] - tt[0])
    amp = np.abs(np.fft.rfft(r * np.hanning(r.size), 16 * tt.size))
    band = (f > 1 / 1.5) & (f < 1 / 0.5)
    p = np.interp(SPEC_F, f, amp ** 2)
    return dict(mean=float(np.mean(th[sel])), rms=float(np.std(r)), n=int(zc.size), spec=p / p.sum(),
                T_2c=float(2 * np.mean(np.diff(zc)[:V.NHALF])) if zc.size > V.NHALF else float("nan"),
                T_zc=float(2 * np.mean(np.diff(zc))) if zc.size > 2 else float("nan"),
                T_peak=float(1 / f[band][np.argmax(amp[band])]), df=1 / (t[-1] - t0))


@functools.lru_cache(maxsize=None)   # the flooded section's table and the realisations' both ask for run 0
def flooded_measure(out, sp, release=0.0):
    """The water the flooded hull holds (mean over the last second), the time it holds 90 % of that (or the
    time its roll is let go, if later), and its roll's period from then on (flooded_period)."""
    ser = M.read_series(out)
    tf, mf = flood_water(out, "E", sp)
    full = float(np.mean(mf[tf > tf[-1] - 1.0]))
    t0 = max(float(tf[np.argmax(mf >= 0.9 * full)]), release)
    return full, t0, flooded_period(ser["t"], ser["hull_roll"], t0)


def realisations(runs, res, A, S, sp=0.005, key="flooded_E"):
    """The dry and the flooded decays (key: the flooded run's) over their realisations: each period's mean and
    spread, and the flooded shift with the standard errors of the two means."""
    rows, dry, wet, specs = [], [], [], []
    for i in range(REALISATIONS + 1):
        tag = f"_{sp:g}" + (f"_r{i}" if i else "")
        d = [(out, o) for k, _s, out, o in runs if k == "decaybox" + tag and res.get(k)]
        f = [(out, o) for k, _s, out, o in runs if k == key + tag and res.get(k)]
        if not (d and f):
            continue
        a = V.roll_analysis(d[0][0], "hull")
        full, t0, fp = flooded_measure(f[0][0], sp, float(f[0][1].get("bodies_0_release", 0.0)))
        dry.append(a["T"])
        wet.append((fp["T_2c"], fp["T_zc"], fp["T_peak"]))
        specs.append(fp["spec"])
        other = spectrum_peaks(fp["spec"])[1:]
        rows.append([str(i), f"{d[0][1].get('bodies_0_heel', HEEL):g} / {f[0][1]['bodies_0_heel']:g}", f"{a['T']:.3f}",
                     f"{a['zeta']:.3f}", f"{full:.2f}", f"{fp['mean']:+.1f}", f"{fp['T_2c']:.3f}", f"{fp['T_zc']:.3f}",
                     f"{fp['T_peak']:.3f}", ", ".join(f"{x:.3f}" for x in other) or "–"])
    if len(rows) < 2:
        return
    dry, wet = np.array(dry), np.array(wet)
    n = len(dry)

    def ms(x):
        return f"{np.mean(x):.3f} ± {np.std(x, ddof=1):.3f}"
    rows.append(["mean ± sd", "", ms(dry), "", "", "", *(ms(wet[:, j]) for j in range(3)), ""])
    A(f"*Realisations.* A run's particles follow one path of many: the dry decay (`decaybox_{sp:g}`) and the "
      f"flooded one (`{key}_{sp:g}`) once more {REALISATIONS} times each, their initial heel 0.01°, 0.02°, ... "
      "larger (by at most 0.3 % of it: the same physics; realisation 0 is the run above). The dry hull's period "
      "over its first two cycles and the flooded hull's three estimates; *other peaks*: the flooded spectrum's "
      "other local maxima at least 0.8 of its highest, where the peak's pick is fragile:\n")
    A(M.md_table(["realisation", "initial heel, dry / flooded [deg]", "dry: T, first two cycles [s]", "dry: ζ",
                  "flooded: water inside [kg/m]", "flooded: mean heel [deg]", "flooded: T, first two cycles [s]",
                  "flooded: T, all zero crossings [s]", "flooded: T, spectrum peak [s]", "flooded: other peaks [s]"],
                 rows) + "\n")
    P = np.mean(specs, axis=0)   # each run's spectrum normalised over the band, then averaged
    tp, (t_lo, t_hi) = 1 / SPEC_F[np.argmax(P)], half_power(P)
    rp, rlo, rhi = (100 * (x / np.mean(dry) - 1) for x in (tp, t_hi, t_lo))
    shifts = []
    for j, name in enumerate(("first two cycles", "all zero crossings", "spectrum peak")):
        r = np.mean(wet[:, j]) / np.mean(dry)
        se = r * math.sqrt((np.std(wet[:, j], ddof=1) / np.mean(wet[:, j])) ** 2 / n + (np.std(dry, ddof=1) / np.mean(dry)) ** 2 / n)
        shifts.append(f"{name} {100 * (r - 1):+.1f} ± {100 * se:.1f} %")
    est = flooded_estimates()[0]
    A(f"The flooded period against the dry one, mean over mean (± the standard errors of the {n} realisations' means, "
      "which leave out each estimator's bias: the wobble's extra crossings shorten the all-crossings one, a "
      "fragile pick moves the peak): " + ", ".join(shifts) + f". The {n} flooded spectra averaged (each normalised "
      f"over 0.5-1.5 s) peak at **{tp:.3f} s**, half power between {t_lo:.3f} and {t_hi:.3f} s: **{rp:+.1f} %** "
      f"against the dry decays' mean ({rhi:+.1f} to {rlo:+.1f} % over the half-power band). The linear estimates "
      f"(above): {100 * est['rigid'][1]:+.1f} % with the water turning as a rigid mass, {100 * est['carried'][1]:+.1f} % "
      f"with it carried but not spinning, {100 * est['none'][1]:+.1f} % with no water inertia.\n")
    S.append(f"Case E's hull flooded (`{key}`) against dry, {n} realisations each (l0 = {sp:g} m): the averaged flooded spectrum "
             f"peaks at {tp:.3f} s (half power {t_lo:.3f}-{t_hi:.3f} s), {rp:+.1f} % against the dry decays' "
             f"{ms(dry)} s; by each run's estimates, mean over mean: " + ", ".join(shifts) + ".")


def flooded_section(runs, res, A, S):
    """Case E's hull flooded in still water: the roll period about its new equilibrium against its dry decay."""
    fl = [(k, out, o) for k, _s, out, o in runs if k.startswith("flooded_") and not REALISED.search(k) and res.get(k)]
    dec = [out for k, _s, out, o in runs if k == "decaybox_0.005" and res.get(k)]
    if not fl:
        return
    A("## Flooded hull in still water\n")
    A(f"The paper says Case E's resonance shifts to a higher frequency as water floods in. Case E's damaged hull is "
      f"let go at {FLOOD_HEEL:g}° in the still tank (wave maker off), the opening under water: it floods, then rolls "
      "about its new equilibrium. From the time the compartment holds 90 % of its water of the last second on, the "
      "roll less a quadratic trend gives the period three ways: from the zero crossings of its first two cycles "
      "(as the decays' periods above), from all its zero crossings and from its spectrum's peak (the record's "
      "length sets the spectrum's resolution, Δf below). The hull settles near its flooded heel, so its roll about "
      "the trend is small and decays within a few cycles into the particle-scale wobble of a degree or less: the "
      "first two cycles are as loose as that wobble, its extra crossings shorten the all-crossings estimate, and the "
      "spectrum's peak, averaged over realisations (below), is the measure it hurts least. The dry hull's "
      "decay (decaybox above) is a clean one, measured over its first two cycles. "
      f"So the same hull is also held in roll at {FLOOD_HOLD:g}° (sway and heave free) while it floods and let go at "
      f"{FLOOD_RELEASE:g} s (`bodies_0_release`), {abs(FLOOD_HOLD - FLOOD_HEEL):.0f}° further over than the "
      f"{FLOOD_HEEL:g}° the other run is let go at: its free roll starts further from the flooded heel, and is "
      "measured from its release.\n")
    t_dec = V.roll_analysis(dec[0], "hull")["T"] if dec else float("nan")
    heel = flooded_equilibrium("E")[0]
    tab = []
    for key, out, o in fl:
        sp = float(o["spacing"])
        rel = float(o.get("bodies_0_release", 0.0))
        full, t0, fp = flooded_measure(out, sp, rel)
        Tm = min(fp["T_2c"], fp["T_zc"], fp["T_peak"]), max(fp["T_2c"], fp["T_zc"], fp["T_peak"])
        start = (f"held at {o['bodies_0_heel']:g}° (roll only) to {rel:g} s" if rel else f"let go at {o['bodies_0_heel']:g}°")
        tab.append([f"{sp:g}", start, f"{full:.2f}", f"{t0:.2f}", f"{fp['mean']:+.1f} ({heel:+.1f})", f"{fp['rms']:.1f}", fp["n"],
                    f"{fp['T_2c']:.3f}", f"{fp['T_zc']:.3f}", f"{fp['T_peak']:.3f} (Δf = {fp['df']:.2f} Hz)", f"{t_dec:.3f}",
                    f"{100 * (Tm[0] / t_dec - 1):+.0f} to {100 * (Tm[1] / t_dec - 1):+.0f} %", f"{res[key]['wall_time_s']:.0f}"])
        S.append(f"Case E's hull flooded in still water, {start} ({full:.2f} kg/m inside), rolls about {fp['mean']:+.1f}° with a "
                 f"period of {fp['T_2c']:.3f} s (first two cycles; all zero crossings {fp['T_zc']:.3f} s, spectrum peak "
                 f"{fp['T_peak']:.3f} s) against the dry hull's decay, {t_dec:.3f} s (first two cycles): " +
                 ("a higher frequency, as the paper says." if Tm[1] < 0.97 * t_dec else
                  "shorter by every estimate, as the paper says, but by the first two cycles within a few per cent." if Tm[1] < t_dec else
                  "**not** clearly a higher frequency."))
    A(M.md_table(["l0 [m]", "start", "water inside [kg/m]", "from t [s]", "mean heel (flooded hydrostatics) [deg]", "roll rms about the trend [deg]",
                  "zero crossings", "T, first two cycles [s]", "T, all zero crossings [s]", "T, spectrum peak [s]", "dry hull's decay T (two cycles) [s]",
                  "shift of T", "wall [s]"], tab) + "\n")
    realisations(runs, res, A, S)
    realisations(runs, res, A, S, key="flooded_E_held")


def fig4(got, A):
    b = got.get("B", [])
    if not b:
        return
    sp, t, th, out, opts, s = b[0]
    pick = []
    snaps = [(M.read_snapshot(p, ())["time"], p) for p in M.snapshots(out)]   # times only: fields for the picked ones
    for tt in np.arange(0.0, t[-1] + 1e-9, 1.0):   # snapshots fall on the first step at or past their time
        ts, p = min(snaps, key=lambda q: abs(q[0] - tt))
        if abs(ts - tt) < 0.5 * opts["output_interval"]:
            pick.append(M.read_snapshot(p, ("position", "pressure", "kind")))
    if not pick:
        return
    cols, n = 2, len(pick)
    rows = (n + cols - 1) // cols
    fig, axs = plt.subplots(rows, cols, figsize=(11, 1.9 * rows + 0.6), squeeze=False)
    pmax = max(float(np.percentile(d["pressure"][d["kind"] == 0], 99.5)) for d in pick)
    sz = (sp / 0.005) ** 2 * 1.2
    for i, d in enumerate(pick):
        ax = axs[i // cols][i % cols]
        x, fl = d["position"], d["kind"] == 0
        sc = ax.scatter(x[fl, 0], x[fl, 1], c=d["pressure"][fl], s=sz, cmap="jet", vmin=0, vmax=pmax, linewidths=0)
        ax.scatter(x[~fl, 0], x[~fl, 1], c="0.35", s=sz, linewidths=0)
        ax.set_aspect("equal")
        ax.set_xlim(-0.04, 1.1)
        ax.set_ylim(-0.04, min(tank_height(opts), 0.45) + 0.02)   # the water and its run-up, not the tall walls' tops
        ax.set_title(f"t = {d['time']:.1f} s", fontsize=8)
        ax.tick_params(labelsize=6)
    for j in range(n, rows * cols):
        axs[j // cols][j % cols].axis("off")
    fig.colorbar(sc, ax=axs.ravel().tolist(), shrink=0.6, label="pressure [Pa]")
    fig.suptitle("Case B (damaged hull), every 1.0 s, fluid coloured by pressure (cf. Fig. 4)", fontsize=10)
    fig.savefig(img("fig4"), dpi=110)
    plt.close(fig)
    A(f"![Fig. 4](img/{IMG}_fig4.png)\n\nFig. 4-like snapshots from the Case B run at l0 = {sp:g} m.\n")


def report(args, runs, res):
    mach = M.machine()
    L = []
    A = L.append
    summaries = [s for s in res.values() if s]
    A("# Naito & Sueyoshi (2002), Cases A–E" + (" at the paper's l0 = 2.5 mm\n" if args.paper else "\n"))
    A("Written by `scripts/naito_cases" + (" --paper" if args.paper else "") + "` (`scripts/naito_cases.py`); every number "
      "below comes from the runs listed in the last section, made by that script, and from `scripts/naito_hydrostatics.py`. "
      "What the paper gives and what was reconstructed: [naito2002_reconstruction.md](naito2002_reconstruction.md)"
      + ("; the same cases at 5 mm and 1 cm, with the decays and the other studies: [naito2002.md](naito2002.md).\n" if args.paper else ".\n"))
    if args.paper:
        top = TALLER_TANK if set(args.cases) <= set(args.taller) else TALL_TANK   # every case in the taller tank
        A(f"The tank's walls are raised from the scenes' 0.34 m to {top:g} m (`-walls_0_max 1.08,{top:g}`; the piston "
          "keeps its 0.34 m): at 2.5 mm the run-up on the beach went over the 0.34 m left wall in Cases A and E, and a "
          "particle that leaves the domain stops the run (naito2002_reconstruction.md, 'Manual runs, session 15'). Case B's "
          f"walls are {TALLER_TANK:g} m: at 0.5 m a thin jet of its run-up climbed the left wall past 0.51 m and left the "
          "domain at 4.66 s (session 16)." + (f" Here {cases_text(args.taller)} get the {TALLER_TANK:g} m walls." if
                                               args.taller != "B" else "") +
          " The taller walls add wall and dummy particles only (Particle counts; each run's own count is in the roll "
          "table).\n")
    if args.collision_distance is not None:
        A(f"**The cases run with `collision_distance: {args.collision_distance:g}`** (l0; the scenes' own "
          f"{scene_number(NAITO.format('A'), 'collision_distance'):g}); [naito2002_paper.md](naito2002_paper.md) "
          "is the doc without the option, last made in session 20, when the scenes set 0.5.\n")
    A(f"Machine: {mach['cpu']}, {mach['nproc']} cores; {mach['mpi']}; date {mach['date']}; repository revision "
      f"`{mach['git']}`. {M.revisions_note(summaries)} Runs: {args.jobs} at a time, {args.ranks} MPI rank(s) each; "
      "wall times include the slowdown of sharing the machine.\n")
    S = []
    at_summary = len(L)
    counts_section(runs, res, A)
    decay_section(runs, res, A, S)
    cases_section(runs, res, A, S)
    step_section(runs, res, A, S)
    sway_section(runs, res, A, S)
    flooded_section(runs, res, A, S)
    L[at_summary:at_summary] = ["## Summary\n", "\n".join(f"- {x}" for x in S) + "\n"]
    A("## Runs\n")
    A(M.plan_runs_table(runs, res) + "\n")
    A("Command lines: `command.txt` in each run directory under `" + os.path.relpath(args.workdir, M.ROOT) +
      "/` (the options are those of the plan in `scripts/naito_cases.py`).\n")
    M.write_doc(os.path.join(DOCS, (f"naito2002_{IMG[len('naito_'):]}.md" if args.paper else "naito2002.md")), L)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    M.add_study_options(ap, os.path.join(M.ROOT, "out", "naito_cases"))
    ap.add_argument("--end", type=float, default=6.0, help="simulated time of the cases [s] (default 6)")
    ap.add_argument("--all-fine", action="store_true", help="also the intact Cases A and D at l0 = 5 mm")
    ap.add_argument("--paper", action="store_true", help="only the five cases at the paper's l0 = 2.5 mm in a tank with "
                    f"{TALL_TANK:g} m walls, --end s each (work directory out/naito_paper; docs/naito2002_paper.md)")
    ap.add_argument("--cases", default="AEBCD", help="with --paper: the cases to run, in this order (default AEBCD)")
    ap.add_argument("--taller", default="B", help=f"with --paper: the cases whose tank walls are {TALLER_TANK:g} m "
                    f"(default B; the others' {TALL_TANK:g} m)")
    ap.add_argument("--collision-distance", type=float, help="with --paper: the cases' collision_distance [l0] (work directory "
                    "out/naito_paper_cdD, docs/naito2002_paper_cdD.md with D the digits, e.g. cd04 for 0.4)")
    args = ap.parse_args()
    global DOCS, IMG
    if args.collision_distance is not None and not args.paper:
        ap.error("--collision-distance goes with --paper")
    if args.paper:
        IMG = "naito_paper" + (f"_cd{args.collision_distance:g}".replace(".", "") if args.collision_distance is not None else "")
    if args.paper and args.workdir == os.path.join(M.ROOT, "out", "naito_cases"):
        args.workdir = os.path.join(M.ROOT, "out", IMG)
    if args.quick:
        if args.workdir in (os.path.join(M.ROOT, "out", "naito_cases"), os.path.join(M.ROOT, "out", IMG)):
            args.workdir += "_quick"
        DOCS = os.path.join(args.workdir, "docs")
    os.makedirs(os.path.join(DOCS, "img"), exist_ok=True)
    runs = plan(args)
    res = {} if args.report_only else V.execute(args, runs)
    M.add_finished_runs(runs, res, lambda *r: V.command_text(args, *r))
    report(args, runs, res)


if __name__ == "__main__":
    main()
