#!/usr/bin/env python3
"""The intact Naito hull's roll against the wave period in the reconstructed
tank, which sets the wave periods of Cases A, C and D (docs/roll_response.md).

The paper's Case C rolls past 30 degrees, "very large", because its wave
period is near the roll resonance. Until session 28 the scenes gave Case C
the period of a free decay from 10 degrees (0.96 s), and Case A, at 0.8 s,
rolled further than C. At 30-45 degrees of roll the hull is no longer the
linear oscillator of a 10-degree decay: its wall-sided righting arm stiffens
with the heel (GM + BM tan^2 / 2) until the deck edge meets the water. This
script measures the period against the amplitude and the roll against the
wave period:
  - free decays of the intact hull from 10, 30 and 40 degrees at l0 = 5 mm
    (input/naito2002_roll_decay.yaml), against the period of the undamped
    hydrostatic oscillator I theta'' + m g GZ(theta) = 0 at that amplitude
    (GZ of scripts/naito_hydrostatics.py, flat-plate added inertia);
  - the roll in waves against the wave period, H = 0.06 m asked, at
    l0 = 1 cm (and at six periods at 5 mm), in Case C's tank with the
    period overridden (-walls_4_period);
  - the same tank without the hull, with gauges across the hull's place
    (its sides and centre): the wave slope k a there, the excitation, so
    that roll / (k a) is the response per unit wave slope free of the short
    tank's reflections (wave makers are calibrated at the model's place in
    the empty tank, as in towing-tank practice).
Both tanks are written into the work directory from Case C's scene with the
wave period left to the option, so the runs do not depend on the period the
scenes choose."""
import math
import os
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402
import naito_cases as NC  # noqa: E402  (scenes, hull constants)
import naito_hydrostatics as NH  # noqa: E402
import validate_bodies as V  # noqa: E402  (first harmonic, dispersion, roll analysis)

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

C_SCENE = NC.NAITO.format("C")
H_ASKED = NC.wave_height("C")   # [m] the tanks' wave height, Case C's
PERIODS = [0.7, 0.75, 0.8, 0.85, 0.9, 0.96, 1.05, 1.15, 1.3]
FINE_PERIODS = [0.75, 0.8, 0.85, 0.9, 0.96, 1.2]
HEELS = [10, 30, 40]    # [deg] the decays' release
T0 = 2.5                # [s] harmonics from here (after the paddle's ramp) to the end
KG_LOW = "0.735,0.18"   # Case D's centre of gravity (KG 0.03 m)
HULL_STATIONS = (0.66, 0.735, 0.81)   # [m] the hull's left side, centre and right side at rest
# [m] the tanks' walls, raised from the scenes' 0.34 m as in naito_cases --paper: at 5 mm and 0.85-0.9 s the
# beach's run-up threw a particle over the 0.34 m left wall and the runs stopped themselves (session 28)
TANK_TOP = 0.5


def tank_scenes(workdir):
    """Case C's tank with its hull and without it (the hull's place filled with water, as the fluid blocks
    are, and gauges across it), the period a placeholder the runs override, the walls TANK_TOP high:
    written into workdir."""
    import yaml
    with open(os.path.join(M.ROOT, C_SCENE)) as f:
        sc = yaml.safe_load(f)
    paddle = [w for w in sc["walls"] if w.get("motion") == "piston"]
    assert len(paddle) == 1 and sc["walls"].index(paddle[0]) == 4, "the runs set -walls_4_period"
    paddle[0]["period"] = 1.0
    tank = sc["walls"][0]
    assert tank["type"] == "tank"
    tank["max"][1] = TANK_TOP
    empty = {k: v for k, v in sc.items() if k != "bodies"}
    empty["probes"] = sc["probes"] + [{"name": f"at{i}", "type": "gauge", "at": [x]} for i, x in enumerate(HULL_STATIONS)]
    os.makedirs(workdir, exist_ok=True)
    paths = []
    for name, data, what in (("hull", sc, f"walls {TANK_TOP:g} m high, the wave period left to -walls_4_period"),
                             ("empty", empty, f"the hull taken out, gauges across its place; walls {TANK_TOP:g} m high, "
                              "the period left to -walls_4_period")):
        path = os.path.join(workdir, f"naito_tank_{name}.yaml")
        with open(path, "w") as f:
            f.write(f"# written by scripts/roll_response.py from {C_SCENE}: {what}\n")
            yaml.safe_dump(dict(data, name=f"naito_tank_{name}"), f, sort_keys=False, default_flow_style=None)
        paths.append(path)
    return paths


def plan(quick, hull, empty):
    """(key, scene, options) of the decays, the 1 cm sweep and the 5 mm runs, each in waves and in the empty tank."""
    end = 0.3 if quick else 6.0
    coarse, fine = (0.02, 0.01) if quick else (0.01, 0.005)
    periods = PERIODS[2::3] if quick else PERIODS

    def waves(tag, sp, T, scene, extra=None):
        return (f"{tag}_{sp:g}_T{T:g}" + ("_kg0.03" if extra else ""), scene,
                {"spacing": sp, "end_time": end, "output_interval": 0.5, "walls_4_period": T, **(extra or {})})

    decays = [(f"decay_{fine:g}_heel{h:g}", NC.DECAY, {"spacing": fine, "end_time": 0.2 if quick else 3.0,
                                                      "output_interval": 0.5, "bodies_0_heel": h}) for h in HEELS]
    sweep = [(waves("sweep", coarse, T, hull), waves("empty", coarse, T, empty)) for T in periods]
    fines = [(waves("fine", fine, T, hull), waves("empty", fine, T, empty)) for T in FINE_PERIODS]
    low = waves("fine", fine, 0.8, hull, {"bodies_0_cog": KG_LOW})
    return decays, sweep, fines, low


def hull_wave(out, T):
    """Mean first-harmonic amplitude [m] over the gauges across the hull's place (an empty-tank run)."""
    s = M.read_series(out)
    return float(np.mean([abs(V.first_harmonic(s["t"], s[f"at{i}_eta"] - NC.DEPTH, T, T0, s["t"][-1])[0])
                          for i in range(len(HULL_STATIONS))]))


def measure(out, T, a_hull):
    """Roll in waves: max |roll| and its first harmonic from T0 [deg], the wave at `up` [m], the empty tank's
    slope k a at the hull's place and the roll per unit of it, the hull's drift [m]."""
    s = M.read_series(out)
    t = s["t"]
    k = V.wavenumber(T, NC.DEPTH)
    roll = abs(V.first_harmonic(t, s["hull_roll"], T, T0, t[-1])[0])
    return {"max": float(np.max(np.abs(s["hull_roll"]))), "roll": roll,
            "up": abs(V.first_harmonic(t, s["up_eta"] - NC.DEPTH, T, T0, t[-1])[0]),
            "a": a_hull, "slope": k * a_hull, "gain": math.radians(roll) / (k * a_hull),
            "drift": float(s["hull_x"][-1] - s["hull_x"][0])}


def backbone_period(amp_deg):
    """Period [s] of the intact hull's undamped roll released from amp_deg: its hydrostatic righting arm,
    I = I_G + the flat-plate added inertia."""
    hull = NH.round_bilge_hull()
    return NH.amplitude_period(hull, NC.MASS, (0.735, min(z for _, z in hull) + NC._INTACT["kg"]),
                               NC.INERTIA + NC.added_inertia(), amp_deg)


HEAD = ["run", "T [s]", "max \\|roll\\| [deg]", "roll, 1st harmonic [deg]", "a_up [m]", "a at the hull, empty tank [m]",
        "k a", "roll / (k a)", "drift [m]", "wall [s]", "status"]


def stopped(p):
    """' (stopped)' after a point whose run, in waves or in the empty tank, stopped itself."""
    return "" if p[1]["ok"] else " (stopped)"


def row(key, T, m, s):
    return [key, f"{T:g}", f"{m['max']:.1f}", f"{m['roll']:.1f}", f"{m['up']:.4f}", f"{m['a']:.4f}", f"{m['slope']:.3f}",
            f"{m['gain']:.2f}", f"{m['drift']:+.3f}", f"{s['wall_time_s']:.0f}",
            s["status"] + ("" if s["particles_final"] == s["particles"] else " (lost particles)")]


def figure(path, sweep, fine, decays):
    fig, ax = plt.subplots(1, 2, figsize=(9.5, 3.3))
    for pts, mk, lab in ((sweep, "o-", "l0 = 1 cm"), (fine, "s", "l0 = 5 mm")):
        T = [p[0] for p in pts]
        ax[0].plot(T, [p[1]["max"] for p in pts], mk, label=f"max |roll|, {lab}")
        ax[1].plot(T, [p[1]["gain"] for p in pts], mk, label=lab)
    ax[0].set_ylabel("roll [deg]")
    ax[1].set_ylabel("roll / (k a), a at the hull (empty tank)")
    top = ax[0].get_ylim()[1]
    for i, (h, T) in enumerate(decays):   # labels staggered: the large-heel decays' periods lie close together
        for a in ax:
            a.axvline(T, color="0.5", ls=":", lw=0.8)
        ax[0].annotate(f"decay {h:g}°", (T, top * (0.97 - 0.06 * i)), fontsize=7, ha="left")
    for a in ax:
        a.set_xlabel("wave period [s]")
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    args = M.study_parser(__doc__, "roll_response").parse_args()
    if args.quick:
        args.workdir += "_quick"
        args.docs = args.workdir
    os.makedirs(os.path.join(args.docs, "img"), exist_ok=True)
    hull, empty = tank_scenes(args.workdir)
    decays, sweep_runs, fine_runs, low_run = plan(args.quick, hull, empty)
    res = {}

    def go(r):
        key, scene, opts = r
        res[key] = M.run_mps(scene, os.path.join(args.workdir, key), 1, opts, reuse=args.reuse)

    todo = decays + [r for pair in sweep_runs + fine_runs for r in pair] + [low_run]
    with ThreadPoolExecutor(2) as ex:   # two 1-rank runs at a time on the 2 cores
        list(ex.map(go, todo))
    out = lambda key: os.path.join(args.workdir, key)   # noqa: E731

    def waves(pairs):
        pts = []
        for (k, _, o), (ke, _, _) in pairs:
            T = o["walls_4_period"]
            m = measure(out(k), T, hull_wave(out(ke), T))
            m["ok"] = res[k]["status"] == res[ke]["status"] == "ok"   # a run that stopped itself ranks nothing
            pts.append((T, m, res[k], k))
        return pts

    sweep, fine = waves(sweep_runs), waves(fine_runs)
    a08 = next(p[1]["a"] for p in fine if p[0] == 0.8)
    low = measure(out(low_run[0]), 0.8, a08)
    dec = []
    for k, _, o in decays:
        a = V.roll_analysis(out(k), "hull")
        dec.append((o["bodies_0_heel"], a, backbone_period(o["bodies_0_heel"]), res[k], k))
    mach = M.machine()
    figure(os.path.join(args.docs, "img", "roll_response.png"), sweep, fine, [(h, a["T"]) for h, a, *_ in dec])
    periods = {c: NC.scene_period(NC.NAITO.format(c)) for c in "ACD"}
    done = [p for p in sweep if p[1]["ok"]]
    c5 = next((p for p in fine if p[0] == NC.scene_period(NC.NAITO.format("C")) and p[1]["ok"]), None)
    fine_done = [p for p in fine if p[1]["ok"]]
    peak = max(done, key=lambda p: p[1]["max"])
    gain_peak = max(done, key=lambda p: p[1]["gain"])
    fine_gain = max(fine_done, key=lambda p: p[1]["gain"])
    fine_roll = max(fine_done, key=lambda p: p[1]["max"])
    L = ["# The intact hull's roll against the wave period: the periods of Cases A, C and D\n",
         f"Written by `scripts/roll_response` (`scripts/roll_response.py`); every number comes from the runs it made. "
         f"Machine: {mach['cpu']}, {mach['nproc']} cores; {mach['mpi']}; {mach['date']}; revision `{mach['git']}`. "
         f"{M.revisions_note(list(res.values()))} Two 1-rank runs at a time.\n",
         "The intact round-bilge hull of Cases A, C and D (docs/naito2002_reconstruction.md: KG "
         f"{NC._INTACT['kg']:.4f} m, GM {NC.GM:.4f} m, freeboard 0.05 m, so the deck edge reaches the still water "
         "at about 34°). The paper's Case C rolls past 30°, \"very large\", because its wave period is near the roll "
         "resonance.\n",
         "## The roll period against the amplitude\n",
         f"Free decays at l0 = 5 mm (`{NC.DECAY}`, damping zones at both ends, {decays[0][2]['end_time']:g} s; one run "
         "each: four realisations of the 10° decay spread over 0.913-0.960 s in session 14), period from the first two "
         "cycles and from all zero crossings, ζ from the first four half cycles (as docs/naito2002.md); against "
         "the period of the undamped oscillator I θ'' + m g GZ(θ) = 0 released from the same heel, with the "
         "hull's hydrostatic righting arm (`scripts/naito_hydrostatics.py`) and the flat-plate added inertia:\n",
         M.md_table(["heel at release [deg]", "T, first two cycles [s]", "T, all crossings [s]", "ζ",
                     "hydrostatic oscillator [s]", "wall [s]", "status"],
                    [[f"{h:g}", f"{a['T']:.3f}", f"{a['T_all']:.3f}", f"{a['zeta']:.3f}", f"{tb:.3f}",
                      f"{s['wall_time_s']:.0f}", s["status"]] for h, a, tb, s, _ in dec]) + "\n",
         f"Released from {dec[-1][0]:g}° the hull rolls with {dec[-1][1]['T']:.3f} s against {dec[0][1]['T']:.3f} s "
         f"from {dec[0][0]:g}° ({100 * (dec[-1][1]['T'] / dec[0][1]['T'] - 1):+.0f} %); the hydrostatic oscillator "
         f"gives {dec[-1][2]:.3f} against {dec[0][2]:.3f} s ({100 * (dec[-1][2] / dec[0][2] - 1):+.0f} %). Over all "
         f"zero crossings the runs give {dec[-1][1]['T_all']:.3f} against {dec[0][1]['T_all']:.3f} s "
         f"({100 * (dec[-1][1]['T_all'] / dec[0][1]['T_all'] - 1):+.0f} %): the large-heel decays roll faster, by less "
         "than the undamped oscillator says, and one run each does not measure the difference well.\n",
         f"## Roll in waves, H = {H_ASKED:g} m asked\n",
         f"Case C's tank (its walls raised to {TANK_TOP:g} m) with the period overridden; `a_up` is the first harmonic at the gauge between hull and "
         "paddle (incident and reflected together, with the hull there); a is the mean first-harmonic amplitude "
         "at x = " + ", ".join(f"{x:g}" for x in HULL_STATIONS) + " m in the same tank without the hull (the wave "
         f"the hull is put into); harmonics over whole periods from t = {T0:g} s to the end "
         f"({sweep_runs[0][0][2]['end_time']:g} s). roll / (k a) is "
         "1/(2ζ) at a linear resonance and about 1 far below it.\n",
         M.md_table(HEAD, [row(k, T, m, s) for T, m, s, k in sweep + fine]) + "\n",
         f"With Case D's KG (0.03 m, GM {NC.GM + NC._INTACT['kg'] - 0.03:.4f} m) at 0.8 s, 5 mm: max |roll| "
         f"{low['max']:.1f}°, first harmonic {low['roll']:.1f}°, roll / (k a) {low['gain']:.2f} "
         f"({res[low_run[0]]['wall_time_s']:.0f} s, {res[low_run[0]]['status']}).\n",
         "![roll against wave period](img/roll_response.png)\n",
         "## The cases' periods\n",
         f"- At 1 cm the hull rolls most at T = {peak[0]:g} s (max |roll| {peak[1]['max']:.1f}°); at 5 mm "
         + ", ".join(f"{p[0]:g} s {p[1]['max']:.1f}°" + stopped(p) for p in fine) + ".\n",
         "- Per unit wave slope at the hull's place: at 1 cm "
         + ", ".join(f"{p[1]['gain']:.2f} at {p[0]:g} s" + stopped(p) for p in sweep if 0.7 < p[0] < 1.1)
         + f" (largest at {gain_peak[0]:g} s); at 5 mm " + ", ".join(f"{p[1]['gain']:.2f} at {p[0]:g} s" + stopped(p) for p in fine)
         + f" (largest at {fine_gain[0]:g} s). The decays from {dec[1][0]:g}° and {dec[2][0]:g}° take "
         f"{dec[1][1]['T']:.3f} and {dec[2][1]['T']:.3f} s over two cycles ({dec[1][1]['T_all']:.3f} and "
         f"{dec[2][1]['T_all']:.3f} over all crossings). At the same height the shorter waves are steeper at the hull (k a "
         + ", ".join(f"{p[1]['slope']:.3f} at {p[0]:g} s" for p in fine) + " at 5 mm), so the largest roll at 5 mm is at "
         f"{fine_roll[0]:g} s. Each point is one run: where two periods differ by a few "
         "tenths per unit slope, or by a few degrees, the runs do not rank them.\n",
         f"- The scenes: Case C {periods['C']:g} s, Case A {periods['A']:g} s, Case D {periods['D']:g} s (KG 0.03 m). "
         + (f"At 5 mm Case C's period rolls the hull {c5[1]['max']:.1f}°, against the largest {fine_roll[1]['max']:.1f}° "
            f"({fine_roll[0]:g} s), and {c5[1]['gain']:.2f} per unit slope against the largest {fine_gain[1]['gain']:.2f} "
            f"({fine_gain[0]:g} s). " if c5 else f"**No 5 mm run at Case C's {periods['C']:g} s ran to the end.** ")
         + "C is chosen by what the paper shows of it, a very large roll near the resonance: its period lies where the "
         "hull rolls most, within a few degrees, one run each; per unit wave slope the peak is broad and its place "
         "moves with the resolution. Until session 28 Case C had 0.96 s, the 10° decay's period, and Case A 0.8 s.\n"]
    L.append("## Runs\n")
    L.append(M.runs_table([{"key": k, "s": s} for k, s in res.items()]))
    M.write_doc(os.path.join(args.docs, "roll_response.md"), L)


if __name__ == "__main__":
    main()
