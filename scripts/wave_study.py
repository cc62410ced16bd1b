#!/usr/bin/env python3
"""The piston wave maker at T = 1 s (kh = 1.37), where docs/bodies.md finds
the incident height 15 % low at l0 = 10 mm: its error against run time over
three particle spacings with standard MPS and two with the corrected
pressure numerics (docs/pressure_bias.md), and at T = 1.6 s (kh = 0.75)
with the latter, at the wave scenes' time-step bound (signal_speed 4 m/s:
dt <= courant l0 / signal_speed). Same tank, absorber (damping zone) and
stations as scripts/validate_bodies.py (c), read by two kinds of gauge: the
highest particle (g1-g4, as in docs/bodies.md) and the water column's volume
under a triangular window (v1-v4, probes width); the incident height from a
gauge pair (Goda & Suzuki), from all four stations (least squares, Mansard &
Funke) and from a fit that lets the wave lose height as it travels. Writes
DOCS/wave_study.md; every number comes from the runs made here (reused when
the same command already finished in the work directory)."""
import argparse
import concurrent.futures as cf
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402
import validate_bodies as V  # noqa: E402

T, H_TARGET = 1.0, 0.04
SS = 4.0         # signal_speed [m/s], as the wave scenes
NUMERICS = {"standard": M.STANDARD, "corrected": M.AT_REST}
# (spacing [m], numerics): three spacings with standard MPS, two with the corrected pressure (docs/pressure_bias.md)
CASES = [(1.0, 0.02, "standard"), (1.0, 0.014, "standard"), (1.0, 0.01, "standard"), (1.0, 0.014, "corrected"),
         (1.0, 0.01, "corrected"), (1.6, 0.014, "corrected"), (1.6, 0.01, "corrected")]
WIDTH = 0.04     # volume gauges' window half-width [m]: 2-4 l0, kw = 0.18 at T = 1 s
PERIODS = {1.0: 3, 1.6: 2}   # analysis window [periods], as docs/bodies.md


def window(period):
    """Start and end of the analysis window and the run's end time."""
    t0 = V.wave_window(period)[0]
    return t0, t0 + PERIODS[period] * period, round(t0 + PERIODS[period] * period + 0.05, 2)


def window_gain(k):
    """A triangular window of half-width WIDTH scales a wave of wavenumber k by sinc^2(k WIDTH / 2)."""
    a = 0.5 * k * WIDTH
    return (math.sin(a) / a) ** 2


def station_amplitudes(ser, kind, period, t0):
    """First-harmonic complex amplitudes at the stations from t0 to the run's end: highest-particle
    gauges (kind "g") or volume gauges ("v", divided by the window's gain)."""
    gain = window_gain(V.wavenumber(period, V.WAVE_DEPTH)) if kind == "v" else 1.0
    return [V.first_harmonic(ser["t"], ser[f"{kind}{i + 1}_eta"] - V.WAVE_DEPTH, period, t0, ser["t"][-1])[0] / gain
            for i in range(len(V.GAUGES))]


def attenuation(H):
    """Spatial decay rate [1/m] of the first-harmonic heights along the stations (away from the paddle)."""
    d = np.array([V.X_PADDLE - x for x in V.GAUGES])
    return float(-np.polyfit(d, np.log(np.array(H)), 1)[0])


def decaying_fit(Z, x, k):
    """Incident wave that loses height as it travels from the paddle, a_I e^{ikx} e^{delta (x - x_paddle)},
    plus a reflected one, a_R e^{-ikx} e^{-delta (x - x_mean)}: least squares over the stations for each
    delta in [0, 2] 1/m, the best kept. Returns (H_I at the paddle, K_R at the stations' mean, delta)."""
    xm = float(np.mean(x))
    best = min((V.incident_reflected(Z, x, k, delta, xm) + (delta,) for delta in np.linspace(0.0, 2.0, 401)),
               key=lambda f: f[2])
    aI, aR, _, delta = best
    aI, aR = abs(aI), abs(aR)
    return 2 * aI, aR / (aI * math.exp(delta * (xm - V.X_PADDLE))), float(delta)


def step_rms(ser, name, t0):
    return float(np.sqrt(np.mean(np.diff(ser[name][ser["t"] >= t0]) ** 2)))


def mansard_funke(Z, x, k):
    """Incident and reflected amplitudes, least squares over all gauges (Mansard & Funke 1980)."""
    aI, aR, _ = V.incident_reflected(Z, x, k)
    return abs(aI), abs(aR)


def opts(sp, numerics, end, period=T):
    o = V.wave_opts(sp, period, "damping", False)
    o["end_time"] = end
    o["signal_speed"] = SS
    n = len(V.GAUGES)
    for i, x in enumerate(V.GAUGES):
        o.update({f"probes_{n + i}_name": f"v{i + 1}", f"probes_{n + i}_type": "gauge",
                  f"probes_{n + i}_at": x, f"probes_{n + i}_width": WIDTH})
    o.update(NUMERICS[numerics])
    return o


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--jobs", type=int, default=2, help="runs at a time (default 2, 1 rank each)")
    ap.add_argument("--workdir", default=os.path.join(M.ROOT, "out", "wave_study"))
    ap.add_argument("--docs", default=os.path.join(M.ROOT, "docs"))
    args = ap.parse_args()
    os.makedirs(args.workdir, exist_ok=True)

    def one(c):
        period, sp, num = c
        out = os.path.join(args.workdir, ("" if period == T else f"T{period:g}_") + f"l{1e3 * sp:g}mm_ss{SS:g}"
                           + ("" if num == "standard" else f"_{num}"))
        s = M.run_mps(V.WAVE, out, 1, opts(sp, num, window(period)[2], period), reuse=True, logfile=out + ".log")
        return c, out, s

    with cf.ThreadPoolExecutor(max_workers=args.jobs) as ex:
        done = list(ex.map(one, sorted(CASES, key=lambda c: c[1])))  # dearest first
    i1, i2 = V.GAUGE_PAIR
    rows, res, steps, steps_g = [], {}, {}, {}
    for (period, sp, num), out, s in done:
        ser = M.read_series(out)
        t0 = window(period)[0]
        k = V.wavenumber(period, V.WAVE_DEPTH)
        if num == "standard":
            steps[sp], steps_g[sp] = step_rms(ser, "v2_eta", t0), step_rms(ser, "g2_eta", t0)
        for kind in ("g", "v"):
            Z = station_amplitudes(ser, kind, period, t0)
            pI, pR = np.abs(V.goda_suzuki(Z[i1], Z[i2], V.GAUGES[i1], V.GAUGES[i2], k))
            mI, mR = mansard_funke(Z, V.GAUGES, k)
            Hg = [2 * abs(z) for z in Z]
            att = attenuation(Hg)
            dH, dK, delta = decaying_fit(Z, V.GAUGES, k)
            res[(period, sp, num, kind)] = dict(pair=2 * pI, pair_kr=pR / pI, ls=2 * mI, ls_kr=mR / mI, Hg=Hg,
                                                att=att, dH=dH, dK=dK, delta=delta, wall=s["wall_time_s"])
            rows.append([f"{period:g}", f"{k * V.WAVE_DEPTH:.2f}", f"{1e3 * sp:g}", num, f"{H_TARGET / sp:.1f}",
                         s["particles"], s["steps"], "highest particle" if kind == "g" else f"volume, w = {WIDTH:g} m",
                         f"{2 * pI:.4f} ({100 * (2 * pI / H_TARGET - 1):+.1f} %)", f"{pR / pI:.3f}",
                         f"{2 * mI:.4f} ({100 * (2 * mI / H_TARGET - 1):+.1f} %)", f"{mR / mI:.3f}",
                         " / ".join(f"{h:.4f}" for h in Hg), f"{att:.2f}",
                         f"{dH:.4f} ({100 * (dH / H_TARGET - 1):+.1f} %), {delta:.2f}, {dK:.3f}",
                         f"{s['wall_time_s']:.0f}", s["status"]])
    mach = M.machine()
    L = ["# Wave maker at T = 1 s and 1.6 s: error against run time\n",
         "Written by `scripts/wave_study.py`; every number comes from the runs it made. "
         f"Machine: {mach['cpu']}, {mach['nproc']} cores; date {mach['date']}; revision `{mach['git']}`. "
         f"{M.revisions_note([s for _, _, s in done])} Runs: {args.jobs} at a time, 1 rank each, so the wall "
         "times include sharing the machine.\n",
         "Set-up: as in docs/bodies.md (c), damping-zone absorber: `input/wave_tank_2d.yaml` shortened to 3.2 m "
         f"(paddle face at x = {V.X_PADDLE:g} m, depth {V.WAVE_DEPTH:g} m), piston stroke from Biesel's transfer "
         f"function for H = {H_TARGET:g} m at T = 1 s (kh = 1.37) and 1.6 s (kh = 0.75; ramp over one period), "
         "stations at x = " + ", ".join(f"{x:g}" for x in V.GAUGES) + " m. At each station two gauges: the "
         "highest fluid particle within l0/2 (g1-g4, the gauge of docs/bodies.md) and the water column's volume "
         f"under a triangular window of half-width {WIDTH:g} m over the bed (v1-v4, `probes: width`; smooth in the "
         "particle positions; its first harmonic is divided by the window's gain sinc^2(kw/2) = "
         + " and ".join(f"{window_gain(V.wavenumber(p, V.WAVE_DEPTH)):.4f}" for p in PERIODS) + "). "
         "First-harmonic amplitudes by a Fourier sum over whole periods from the time the wave reflected at the "
         "absorber's front is steady at the gauges (windows " + ", ".join(
             f"[{window(p)[0]:.2f}, {window(p)[1]:.2f}] s at T = {p:g} s" for p in PERIODS) + "); incident height H_I and reflection K_R from the pair "
         f"x = {V.GAUGES[i1]:g} / {V.GAUGES[i2]:g} m (Goda & Suzuki 1976) and from all four stations by least "
         "squares (Mansard & Funke 1980); both assume waves of constant height, so a wave that loses height as "
         "it travels biases them. Attenuation: the slope of ln H against the distance from the paddle over the "
         "four stations. Decaying fit: an incident wave whose height falls as e^(-δ (distance from the paddle)) "
         "plus a reflected one, fitted to the four stations by least squares for δ in [0, 2] 1/m (5 real "
         "unknowns, 8 real data): its height extrapolated to the paddle (what Biesel's transfer predicts), δ, "
         f"and K_R at the stations. dt is bounded by courant l0 / signal_speed (signal_speed {SS:g} m/s, courant 0.2) and "
         "dt_max 1 ms. Numerics: `standard` MPS, or `corrected` (`gradient: corrected`, `surface_pressure: "
         "hydrostatic`, docs/pressure_bias.md).\n",
         M.md_table(["T [s]", "kh", "l0 [mm]", "numerics", "H/l0", "particles", "steps", "gauge", "H_I pair [m]", "K_R pair",
                     "H_I 4 gauges [m]", "K_R 4 gauges", "first-harmonic H at each station [m]",
                     "attenuation [1/m]", "decaying fit: H at the paddle, δ [1/m], K_R", "wall [s]", "status"], rows),
         ""]
    g = {key[:3]: v for key, v in res.items() if key[3] == "g"}
    vv = {key[:3]: v for key, v in res.items() if key[3] == "v"}
    L.append("The volume gauges' signal is smooth (step-to-step change " + ", ".join(
        f"{1e3 * steps[c]:.2f} mm" for c in sorted(steps)) + " in the standard runs against " + ", ".join(
        f"{1e3 * steps_g[c]:.2f} mm" for c in sorted(steps_g)) + " for the highest particle, RMS over the window).\n")
    L.append("Volume gauges, against the target H = 0.04 m:\n")
    L.append("| T [s] | l0 [mm] | numerics | H at the station nearest the paddle (0.5 m) | H_I 4 gauges (constant "
             "height) | decaying fit: H at the paddle | δ [1/m] | wall [s] |")
    L.append("|---|---|---|---|---|---|---|---|")
    order = sorted(vv, key=lambda c: (c[0], c[2], -c[1]))
    for c in order:
        v = vv[c]
        L.append(f"| {c[0]:g} | {1e3 * c[1]:g} | {c[2]} | {v['Hg'][-1]:.4f} ({100 * (v['Hg'][-1] / H_TARGET - 1):+.1f} %) | "
                 f"{v['ls']:.4f} ({100 * (v['ls'] / H_TARGET - 1):+.1f} %) | {v['dH']:.4f} "
                 f"({100 * (v['dH'] / H_TARGET - 1):+.1f} %) | {v['delta']:.2f} | {v['wall']:.0f} |")
    L.append("")
    L.append("(volume gauges; the highest-particle gauges give " + "; ".join(
        f"T = {c[0]:g} s, {1e3 * c[1]:g} mm {c[2]}: H_I {100 * (g[c]['ls'] / H_TARGET - 1):+.1f} %" for c in order)
        + ".)\n")
    L.append("Caveat: the corrected gradient does not conserve energy (its pair forces are unequal; in the dam "
             "break it adds 5-7 % of the available energy where standard MPS dissipates, docs/pressure_bias.md), "
             "so part of its smaller decay here may be energy it adds rather than less numerical damping; the "
             "waves' energy budget is not measured.\n")
    path = os.path.join(args.docs, "wave_study.md")
    M.write_doc(path, L + [""])
    for r in rows:
        M.log(" | ".join(str(x) for x in r))


if __name__ == "__main__":
    main()
