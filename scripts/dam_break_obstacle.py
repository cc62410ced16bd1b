#!/usr/bin/env python3
"""The SPHERIC 3D dam break with an obstacle (Kleefsman et al. 2005, MARIN's
experiment) against the experiment's four water heights, at three spacings:
input/dam_break_3d_obstacle.yaml as it is (standard MPS, inviscid, collision
model), 2 ranks, l0 = 50, 35 and 25 mm. The scene's volume gauges H1-H4 (the
water's volume under a window of half-width 0.08 m on the mid-plane, over
the bed) and, added here, highest-particle gauges at the same stations (the
top fluid particle within l0/2, which spray raises). A dry gauge reads no
water: height 0. Per station and in the mean over the four: the RMS of the
simulated minus the measured height at the experiment's samples over
0-END s, over the column's initial height 0.55 m, and the time the flow
reaches H3 and H2 (height first above 0.05 m) against the experiment's.
Writes docs/dam_break_obstacle.md and docs/img/dam_break_obstacle*.png;
every number comes from the runs made here."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SCENE = "input/dam_break_3d_obstacle.yaml"
REF = "marin2005_dam_break_heights.csv"
STATIONS = {"H1": 0.496, "H2": 0.992, "H3": 1.488, "H4": 2.638}   # x [m], on the mid-plane y = 0.5 m
H0 = 0.55          # the column's initial height [m]
ARRIVAL = 0.05     # a station is reached when its height first exceeds this [m]
END = 2.0          # [s]


def options(sp, end):
    o = {"spacing": sp, "end_time": end, "output_interval": 0.5}
    for k, (name, x) in enumerate(STATIONS.items()):   # after the scene's seven probes
        o.update({f"probes_{7 + k}_name": f"top{name[1]}", f"probes_{7 + k}_type": "gauge",
                  f"probes_{7 + k}_at": f"{x:g},0.5"})
    return o


def heights(ser, col):
    h = np.asarray(ser[col], float)
    return np.where(np.isfinite(h), h, 0.0)   # a dry gauge reads NaN: no water


def arrival(t, h):
    i = np.nonzero(h > ARRIVAL)[0]
    return float(t[i[0]]) if i.size else np.nan


def check_stations(out):
    """The run's gauges H1-H4 stand where the reference measured (the scene may have been edited)."""
    opts = M.read_options(out)
    where = {opts[k]: k[:-len("_name")] for k in opts if k.startswith("probes_") and k.endswith("_name")}
    for name, x in STATIONS.items():
        at = M.option_vec(opts, f"{where.get(name, '?')}_at")
        if not at or abs(at[0] - x) > 1e-9 or abs(at[1] - 0.5) > 1e-9:
            raise SystemExit(f"{out}: gauge {name} is not at x = {x:g} m, y = 0.5 m (options.txt: {at})")


def measure(out, ref, end):
    check_stations(out)
    ser = M.read_series(out)
    t = ser["t"]
    # a run that stopped early is compared over the time it ran; the report gives each run's window
    sel = ref["t"] <= min(end, float(t[-1])) + 1e-9
    tr = ref["t"][sel]
    r = {"t": t, "t1": float(tr[-1])}
    for name in STATIONS:
        for kind, col in (("vol", f"{name}_eta"), ("top", f"top{name[1]}_eta")):
            h = heights(ser, col)
            d = np.interp(tr, t, h) - ref[name][sel]
            r[f"{kind}_{name}"] = h
            r[f"rms_{kind}_{name}"] = float(np.sqrt(np.mean(d ** 2)) / H0)
        r[f"arr_{name}"] = arrival(t, r[f"vol_{name}"])
    for kind in ("vol", "top"):
        r[f"rms_{kind}"] = float(np.mean([r[f"rms_{kind}_{n}"] for n in STATIONS]))
    return r


def plot_heights(cases, ref, path):
    fig, axs = plt.subplots(2, 2, figsize=(12, 7.5), sharex=True)
    for ax, name in zip(axs.flat, STATIONS):
        ax.plot(ref["t"], ref[name], "k-", lw=1.2, label="MARIN experiment")
        for k, c in enumerate(cases):
            ax.plot(c["m"]["t"], c["m"][f"vol_{name}"], "-", color=f"C{k}", lw=1.0,
                    label=f"l0 = {1000 * c['sp']:g} mm, volume gauge")
            ax.plot(c["m"]["t"], c["m"][f"top_{name}"], ":", color=f"C{k}", lw=0.8,
                    label=f"l0 = {1000 * c['sp']:g} mm, highest particle")
        ax.set_xlim(0, max(c["m"]["t"][-1] for c in cases))
        M.finish_axes(ax, "t [s]", "water height [m]", f"{name}, x = {STATIONS[name]:g} m", 7 if name == "H1" else 0)
    M.save_figure(fig, path)


def plot_cost(cases, path):
    fig, ax = plt.subplots(figsize=(6, 4))
    w = [c["s"]["wall_time_s"] for c in cases]
    ax.loglog(w, [100 * c["m"]["rms_vol"] for c in cases], "ko-", label="volume gauges, mean RMS")
    ax.loglog(w, [100 * c["m"]["rms_top"] for c in cases], "bs--", mfc="none", label="highest particle, mean RMS")
    for c, x in zip(cases, w):
        ax.annotate(f"{1000 * c['sp']:g} mm", (x, 100 * c["m"]["rms_vol"]), fontsize=8)
    M.finish_axes(ax, "wall time [s] (2 ranks)", "RMS height error [% of 0.55 m]", log=True)
    M.save_figure(fig, path)


def main():
    ap = M.study_parser(__doc__, "dam_break_obstacle")
    ap.add_argument("--ranks", type=int, default=2)
    args = ap.parse_args()
    spacings, end = ((0.08,), 0.3) if args.quick else ((0.05, 0.035, 0.025), END)
    docs = args.workdir if args.quick else args.docs
    os.makedirs(os.path.join(docs, "img"), exist_ok=True)
    cases = []
    for sp in spacings:
        out = os.path.join(args.workdir, f"l0_{1000 * sp:g}mm")
        s = M.run_mps(SCENE, out, args.ranks, options(sp, end), reuse=args.reuse,
                      logfile=os.path.join(args.workdir, f"l0_{1000 * sp:g}mm.log"))
        cases.append({"sp": sp, "s": s, "out": out})
    com, ref = M.read_reference(REF)
    for c in cases:
        c["m"] = measure(c["out"], ref, end)
    arr_ref = {n: arrival(ref["t"], ref[n]) for n in ("H3", "H2")}   # the experiment's, once
    plot_heights(cases, ref, os.path.join(docs, "img", "dam_break_obstacle.png"))
    plot_cost(cases, os.path.join(docs, "img", "dam_break_obstacle_cost.png"))

    mach = M.machine()
    F = M.fmt
    L = ["# The 3D dam break with an obstacle against MARIN's experiment\n",
         f"Written by `scripts/dam_break_obstacle` (`scripts/dam_break_obstacle.py`); every number comes from the "
         f"runs it made. Machine: {mach['cpu']}, {mach['nproc']} cores; {mach['mpi']}; date {mach['date']}; "
         f"repository revision `{mach['git']}`. {M.revisions_note([c['s'] for c in cases])} Runs: one at a time, "
         f"{args.ranks} ranks each.\n",
         f"`{SCENE}` as it is (the SPHERIC test 2 geometry of Kleefsman et al. 2005: tank 3.22 × 1 × 1 m, column "
         "1.228 × 1 × 0.55 m at the right end, box obstacle 0.161 × 0.403 × 0.161 m, closed by a roof as the "
         "experiment's, which the splash reaches; standard MPS, inviscid, collision model, 2 wall and 2 dummy "
         f"layers) to t = {end:g} s at `-spacing` "
         + ", ".join(f"{sp:g}" for sp in spacings) + " m. Water heights at the experiment's stations on the "
         "mid-plane y = 0.5 m: " + ", ".join(f"{n} x = {x:g} m" for n, x in STATIONS.items())
         + " (H4 in the reservoir, H3 and H2 between the column and the obstacle, H1 behind the obstacle). "
         "*volume*: the scene's gauges, the particles' volume under a triangular window of half-width 0.08 m "
         "over the bed (spray over the window counts as water; air the water traps does not, as it does for a "
         "probe that the water wets); *highest particle*: the top of the highest fluid particle within l0/2 of "
         "the station (x and y), which a drop above the water raises, and which reads 0 whenever no particle's "
         "centre lies in that square (the spikes and drop-outs of the plot's dotted lines: a gauge too narrow for "
         "the particles). A dry gauge reads 0. "
         f"Error: the RMS of the simulated minus the measured height at the experiment's samples (every 10 ms) "
         f"over 0-{end:g} s (a run that stopped early: over the time it ran, the *window* column), over the "
         f"column's height {H0:g} m. *Arrival*: the first time the volume gauge's height exceeds {ARRIVAL:g} m.\n",
         f"Reference `tests/data/reference/{REF}`, its own header lines:\n"]
    L += [f"> {line}" for line in com] + [""]
    rows = []
    for c in cases:
        s, m = c["s"], c["m"]
        rows.append([f"{1000 * c['sp']:g}", s["particles"], s["steps"], F(s["wall_time_s"], ".0f"), f"0-{m['t1']:.2f}"]
                    + [f"{100 * m[f'rms_vol_{n}']:.1f} / {100 * m[f'rms_top_{n}']:.1f}" for n in STATIONS]
                    + [f"{100 * m['rms_vol']:.1f} / {100 * m['rms_top']:.1f}"]
                    + [f"{F(m[f'arr_{n}'], '.3f')} ({F(m[f'arr_{n}'] - arr_ref[n], '+.3f')})" for n in ("H3", "H2")]
                    + [s["status"]])
    L.append(M.md_table(["l0 [mm]", "particles", "steps", "wall [s]", "window [s]"]
                        + [f"{n}: RMS [% of H0], volume / highest" for n in STATIONS]
                        + ["mean of the four", f"arrival at H3 [s] (vs {F(arr_ref['H3'], '.3f')})",
                           f"arrival at H2 [s] (vs {F(arr_ref['H2'], '.3f')})", "status"], rows) + "\n")
    if len(cases) > 1:
        o = [f"{1000 * a['sp']:g} → {1000 * b['sp']:g} mm: "
             f"{np.log(a['m']['rms_vol'] / b['m']['rms_vol']) / np.log(a['sp'] / b['sp']):.2f}"
             for a, b in zip(cases, cases[1:])]
        L.append("Observed order of the volume gauges' mean RMS error between successive spacings: "
                 + "; ".join(o) + ". The experiment has its own scatter and the gauges differ from its "
                 "conductance probes, so the error need not vanish with l0.\n")
    L.append("![water heights against the experiment](img/dam_break_obstacle.png)\n")
    L.append("![error against wall time](img/dam_break_obstacle_cost.png)\n")
    L.append("Runs:\n")
    L.append(M.md_table(["l0 [mm]", "particles", "steps", "wall [s]", "µs/particle-step", "other jobs [cores]",
                         "status", "command"],
                        [[f"{1000 * c['sp']:g}", c["s"]["particles"], c["s"]["steps"], F(c["s"]["wall_time_s"], ".0f"),
                          F(c["s"]["us_per_particle_step"], ".2f"), F(c["s"].get("_other_cores", np.nan), ".2f"),
                          c["s"]["status"], "`" + open(os.path.join(c["out"], "command.txt")).readline().strip() + "`"]
                         for c in cases]) + "\n")
    M.write_doc(os.path.join(docs, "dam_break_obstacle.md"), L)
    for c in cases:
        m = c["m"]
        M.log(f"{1000 * c['sp']:g} mm: mean RMS {100 * m['rms_vol']:.1f} % (highest {100 * m['rms_top']:.1f} %), "
              + ", ".join(f"{n} {100 * m[f'rms_vol_{n}']:.1f}" for n in STATIONS)
              + f"; arrival H3 {m['arr_H3']:.3f} (exp {arr_ref['H3']:.3f}), H2 {m['arr_H2']:.3f} "
              f"(exp {arr_ref['H2']:.3f}); wall {c['s']['wall_time_s']:.0f} s")
    return 0 if all(c["s"]["status"] == "ok" for c in cases) else 1


if __name__ == "__main__":
    sys.exit(main())
