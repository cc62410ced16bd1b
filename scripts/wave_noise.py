#!/usr/bin/env python3
"""The wave tank's pressure noise against its source term: the piston wave
of docs/wave_study.md (T = 1 s, H = 0.04 m, damping-zone absorber, the wave
scenes' step bound signal_speed 4 m/s) at one spacing with the standard
number-density source and with the mixed source (Tanaka & Masunaga 2010,
`source: mixed`). The pressure noise (series p_noise, docs/numerics.md) is
measured by setting a limit no run reaches. Writes DOCS/wave_noise.md: the
noise, the incident height from the volume gauges (all four stations, least
squares; and the decaying fit) and the run time; every number comes from
the runs made here (reused when the same command already finished)."""
import argparse
import concurrent.futures as cf
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402
import validate_bodies as V  # noqa: E402
import wave_study as W  # noqa: E402

MEASURE = 1e6   # pressure_noise_limit: measured, never reached
SOURCES = ("standard", "mixed")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    M.add_study_options(ap, os.path.join(M.ROOT, "out", "wave_noise"))
    ap.add_argument("--spacing", type=float, default=0.014, help="l0 [m] (default 0.014)")
    ap.add_argument("--docs", default=os.path.join(M.ROOT, "docs"))
    args = ap.parse_args()
    t0, t1, end = W.window(W.T)
    if args.quick:
        t0, t1, end = 0.1, 0.3, 0.3
        args.workdir += "_quick"
        args.docs = os.path.join(args.workdir, "docs")
    os.makedirs(args.docs, exist_ok=True)

    def one(src):
        o = W.opts(args.spacing, "standard", end)
        o.update({"source": src, "pressure_noise_limit": MEASURE})
        out = os.path.join(args.workdir, f"l{1e3 * args.spacing:g}mm_{src}")
        if args.report_only:
            return src, out, M.read_summary(out)
        return src, out, M.run_mps(V.WAVE, out, args.ranks, o, reuse=True, logfile=out + ".log")

    with cf.ThreadPoolExecutor(max_workers=args.jobs) as ex:
        done = list(ex.map(one, SOURCES))
    k = V.wavenumber(W.T, V.WAVE_DEPTH)
    rows, notes = [], []
    for src, out, s in done:
        if s["status"] != "ok":
            notes.append(f"- `{src}`: stopped at t = {s['sim_time']:.3g} s, status {s['status']}: \"{s['message']}\"")
        ser = M.read_series(out)
        t = ser["t"]
        win = (t >= t0) & (t <= t1)
        early = (t >= 0.2) & (t < 1.0)
        Z = W.station_amplitudes(ser, "v", W.T, t0)
        hI = 2 * W.mansard_funke(Z, V.GAUGES, k)[0]
        dH, _, delta = W.decaying_fit(Z, V.GAUGES, k)
        rows.append([src, f"{1e3 * args.spacing:g}", f"{1e3 * float(np.median(ser['dt'][1:])):.2g}",
                     f"{np.mean(ser['p_noise'][early]):.2f}", f"{np.mean(ser['p_noise'][win]):.2f}",
                     f"{s['pressure_noise']['max_mean']:.2f}",
                     f"{hI:.4f} ({100 * (hI / W.H_TARGET - 1):+.1f} %)",
                     f"{dH:.4f} ({100 * (dH / W.H_TARGET - 1):+.1f} %), {delta:.2f}",
                     f"{s['wall_time_s']:.0f}", s["status"]])
    mach = M.machine()
    L = ["# The wave tank's pressure noise: standard against mixed source\n",
         "Written by `scripts/wave_noise.py`; every number comes from the runs it made. "
         f"Machine: {mach['cpu']}, {mach['nproc']} cores; date {mach['date']}; revision `{mach['git']}`. "
         f"{M.revisions_note([s for _, _, s in done])} Runs: {args.jobs} at a time, {args.ranks} rank(s) each.\n",
         f"Set-up: docs/wave_study.md's tank and wave (T = {W.T:g} s, H = {W.H_TARGET:g} m, damping zone, volume "
         f"gauges v1-v4 at x = " + ", ".join(f"{x:g}" for x in V.GAUGES) + f" m), l0 = {1e3 * args.spacing:g} mm, "
         f"standard gradient and zero surface pressure, dt bounded by courant l0 / signal_speed ({W.SS:g} m/s) and "
         f"dt_max 1 ms; the two runs differ only in `source`. Pressure noise: series `p_noise` (ρ g l0, "
         f"docs/numerics.md), mean of the step values over 0.2-1 s and over the analysis window [{t0:.2f}, {t1:.2f}] s, "
         "and the largest 0.02 s running mean (summary.json). Incident height as in docs/wave_study.md "
         "(first harmonic from the window's start to the end of the run).\n",
         M.md_table(["source", "l0 [mm]", "dt [ms]", "noise 0.2-1 s", "noise in the window", "largest 0.02 s mean",
                     "H_I 4 volume gauges [m]", "decaying fit: H at the paddle, δ [1/m]", "wall [s]", "status"], rows),
         ""] + notes + [""]
    M.write_doc(os.path.join(args.docs, "wave_noise.md"), L + [""])
    for r in rows:
        M.log(" | ".join(str(x) for x in r))


if __name__ == "__main__":
    main()
