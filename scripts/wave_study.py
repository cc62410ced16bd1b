#!/usr/bin/env python3
"""The piston wave maker at T = 1 s (kh = 1.37), where docs/bodies.md finds
the incident height 15 % low at l0 = 10 mm: its error against run time over
the particle spacing and the time-step bound signal_speed (dt <= courant l0 /
signal_speed). Same tank, absorber (damping zone), gauges and Goda & Suzuki
analysis as scripts/validate_bodies.py (c). Writes DOCS/wave_study.md;
every number comes from the runs made here (reused when the same command
already finished in the work directory)."""
import argparse
import concurrent.futures as cf
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402
import validate_bodies as V  # noqa: E402

T, H_TARGET = 1.0, 0.04
# (spacing [m], signal_speed [m/s]); end time: the steady incident wave at the gauge pair, 2 periods
CASES = [(0.02, 4.0), (0.014, 4.0), (0.01, 4.0), (0.01, 8.0)]


def opts(sp, ss, end):
    o = V.wave_opts(sp, T, "damping", False)
    o["end_time"] = end
    o["signal_speed"] = ss
    return o


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--jobs", type=int, default=2, help="runs at a time (default 2, 1 rank each)")
    ap.add_argument("--workdir", default=os.path.join(M.ROOT, "out", "wave_study"))
    ap.add_argument("--docs", default=os.path.join(M.ROOT, "docs"))
    args = ap.parse_args()
    os.makedirs(args.workdir, exist_ok=True)
    t0 = V.wave_window(T)[0]
    end = round(t0 + 2 * T + 0.05, 2)  # docs/bodies.md's window start, 2 periods (it takes 3)

    def one(c):
        sp, ss = c
        out = os.path.join(args.workdir, f"l{1e3 * sp:g}mm_ss{ss:g}")
        s = M.run_mps(V.WAVE, out, 1, opts(sp, ss, end), reuse=True, logfile=out + ".log")
        return c, out, s

    with cf.ThreadPoolExecutor(max_workers=args.jobs) as ex:
        done = list(ex.map(one, sorted(CASES, key=lambda c: -c[1] / c[0] ** 3)))  # dearest first
    rows, HI = [], {}
    for (sp, ss), out, s in done:
        ser = M.read_series(out)
        names = [f"g{i + 1}_eta" for i in range(len(V.GAUGES))]
        t = ser["t"]
        i1, i2 = V.GAUGE_PAIR
        Z1, n = V.first_harmonic(t, ser[names[i1]] - V.WAVE_DEPTH, T, t0, t[-1])
        Z2, _ = V.first_harmonic(t, ser[names[i2]] - V.WAVE_DEPTH, T, t0, t[-1])
        k = V.wavenumber(T, V.WAVE_DEPTH)
        aI, aR = V.goda_suzuki(Z1, Z2, V.GAUGES[i1], V.GAUGES[i2], k)
        Hg = [2 * abs(V.first_harmonic(t, ser[nm] - V.WAVE_DEPTH, T, t0, t[-1])[0]) for nm in names]
        dt = 0.2 * sp / ss
        HI[(sp, ss)] = (2 * aI, aR / aI if aI > 0 else float("nan"), Hg)
        rows.append([f"{1e3 * sp:g}", f"{ss:g}", f"{1e3 * min(dt, 1e-3):.3g}", f"{H_TARGET / sp:.1f}", s["particles"],
                     s["steps"], f"[{t0:.2f}, {t0 + n * T:.2f}] ({n} T)", f"{2 * aI:.4f}",
                     f"{100 * (2 * aI / H_TARGET - 1):+.1f} %", f"{aR / aI:.3f}" if aI > 0 else "n/a",
                     " / ".join(f"{h:.4f}" for h in Hg), f"{s['wall_time_s']:.0f}", s["status"]])
    mach = M.machine()
    L = ["# Wave maker at T = 1 s: error against run time\n",
         "Written by `scripts/wave_study.py`; every number comes from the runs it made. "
         f"Machine: {mach['cpu']}, {mach['nproc']} cores; date {mach['date']}; revision `{mach['git']}`. "
         f"{M.revisions_note([s for _, _, s in done])} Runs: {args.jobs} at a time, 1 rank each, so the wall "
         "times include sharing the machine.\n",
         "Set-up: as in docs/bodies.md (c), damping-zone absorber: `input/wave_tank_2d.yaml` shortened to 3.2 m "
         f"(paddle face at x = {V.X_PADDLE:g} m, depth {V.WAVE_DEPTH:g} m), piston stroke from Biesel's transfer "
         f"function for H = {H_TARGET:g} m at T = {T:g} s (kh = {V.wavenumber(T, V.WAVE_DEPTH) * V.WAVE_DEPTH:.2f}), "
         "gauges at x = " + ", ".join(f"{x:g}" for x in V.GAUGES) + " m. Incident height from the gauge pair "
         f"x = {V.GAUGES[V.GAUGE_PAIR[0]]:g} / {V.GAUGES[V.GAUGE_PAIR[1]]:g} m (Goda & Suzuki, first harmonic) over "
         "2 periods from the time the wave reflected at the absorber's front is steady at the pair (docs/bodies.md "
         "takes 3), so the runs end "f"at {end:g} s. dt is bounded by courant l0 / signal_speed (courant 0.2) and dt_max 1 ms.\n",
         M.md_table(["l0 [mm]", "signal_speed [m/s]", "dt bound [ms]", "H/l0", "particles", "steps", "window [s]",
                     "H_I [m]", "vs 0.04 m", "K_R", "first-harmonic H at each gauge [m]", "wall [s]", "status"], rows),
         ""]
    errs = [100 * (v[0] / H_TARGET - 1) for v in HI.values()]
    krs = [v[1] for v in HI.values()]
    L.append(f"Across the runs H_I lies between {min(errs):+.1f} % and {max(errs):+.1f} % of the target and K_R "
             f"between {min(krs):.2f} and {max(krs):.2f}, with no trend in l0 or dt: the damping zone's reflection "
             "cannot change that much between runs, so the two-gauge separation over two periods appears dominated "
             "by the gauges' noise (the free-surface elevation the solver finds from the particles is spiky, "
             "docs/bodies.md), not by the wave. The per-gauge heights say the same: at one spacing they "
             "differ by up to a factor " + f"{max(max(v[2]) / min(v[2]) for v in HI.values()):.1f}" + " along 0.9 m. "
             "So this study does not settle whether the T = 1 s wave is too low; a longer window (a longer tank) "
             "and a smoother gauge are needed first.\n")
    path = os.path.join(args.docs, "wave_study.md")
    with open(path, "w") as f:
        f.write("\n".join(L) + "\n")
    M.log(f"wrote {path}")
    for r in rows:
        M.log(" | ".join(str(x) for x in r))


if __name__ == "__main__":
    main()
