#!/usr/bin/env python3
"""The piston wave maker's incident wave height against the spacing and the
run time: the damping-zone tank of docs/bodies.md (c) (input/wave_tank_2d.yaml
shortened to 3.2 m, depth 0.3 m, H = 0.04 m asked through Biesel's transfer)
at T = 1.0 s (kh = 1.37) and 1.6 s (kh = 0.75), at l0 = 15, 10 and 7.5 mm (H/l0
= 2.7, 4 and 5.3; the water's edges, 3.0 x 0.3 m, lie on each lattice). The scene's
step bound (signal_speed 4: dt = courant l0 / 4 m/s) keeps l0/dt, and so the
water's stiffness, the same at every spacing. The analysis is bodies.md's:
first-harmonic heights of the volume gauges, incident height H_I from the pair
at 1.1 and 0.8 m from the paddle (Goda & Suzuki). Beside it, an array of 25
volume gauges every 5 cm from 0.3 to 1.5 m before the paddle (past the
paddle's evanescent modes, before the damping zone): an incident wave that
loses height as e^(-delta s) with the distance s from the paddle and a
reflected one, with its wavenumber and delta fitted; its height at the paddle
is the generated height Biesel's transfer predicts. The case whose height
wandered most (T = 1 s at 7.5 mm) runs twice more, its ramp-up 2 and 4 ms
longer: the spread of single runs against their mean. The T = 1 s case at
10 mm runs once more with each of a few other numerics (the collisions'
restitution, shifting, the symmetric gradient): which of them takes the
wave's height on its way from the paddle. Writes
docs/wave_resolution.md and docs/img/wave_resolution.png; every number comes
from the runs made here."""
import concurrent.futures as cf
import functools
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402
import validate_bodies as VB  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SPACINGS = (0.0075, 0.01, 0.015)
PERIODS = (1.0, 1.6)
ARRAY = [round(x, 3) for x in np.arange(1.5, 2.701, 0.05)]  # x [m]: 1.5 .. 0.3 m before the paddle's face
# more runs of the case whose height wandered most (session 21: -19.4 % on 1 rank, -3.5 % on 2), their
# ramp-up 2 ms longer each (0.1 % of it): physically the same wave, another particle path
REALISE, NREAL = (1.0, 0.0075), 2
# the T = 1 s wave at 10 mm with other numerics, one run each: which of them takes the wave's height
NUMERICS = (1.0, 0.01)
VARIANTS = ((("collision_restitution", 0.6),), (("collision_restitution", 0.9),), (("shifting", 0.05),),
            (("gradient", "symmetric"), ("shifting", 0.05)))


def ramp(T, realisation):
    """The piston's ramp-up [s] of a realisation (0: the scenes' own)."""
    return round(VB.WAVE_RAMP.get(T, 2 * T) + 0.002 * realisation, 3)


def array_opts(sp, T, quick, realisation=0):
    """bodies.md's wave tank with the gauge array a1.. added after its own probes."""
    o = VB.wave_opts(sp, T, "damping", quick)
    if realisation:
        o["walls_1_ramp"] = ramp(T, realisation)
    n = 2 * len(VB.GAUGES)
    for i, x in enumerate(ARRAY):
        o.update({f"probes_{n + i}_name": f"a{i + 1}", f"probes_{n + i}_type": "gauge", f"probes_{n + i}_at": x,
                  f"probes_{n + i}_width": VB.VOL_WIDTH})
    return o


@functools.lru_cache(maxsize=None)   # the realisations' table asks again for realisation 0's
def array_fit(out, T):
    """Least squares over the array's first harmonics Z(s), s = x_paddle - x:
    Z = a_I e^{-i k s} e^{-delta s} + a_R e^{i k s} e^{delta (s - s_mid)}, over a grid of k within 15 % of
    linear theory's and delta in [0, 1] 1/m, the smallest residual kept; and the same with delta = 0 (a wave
    of constant height, k still fitted). Returns the incident height at the paddle, delta, k / k_linear,
    K_R at the array's middle, the relative residual, the constant-height fit's incident height and the
    array's mean first-harmonic height."""
    ser = M.read_series(out)
    t = ser["t"]
    k0 = VB.wavenumber(T, VB.WAVE_DEPTH)
    gain = np.sinc(k0 * VB.VOL_WIDTH / 2 / np.pi) ** 2
    t0 = VB.wave_window(T)[0]
    Z = np.array([VB.first_harmonic(t, (ser[f"a{i + 1}_eta"] - VB.WAVE_DEPTH) / gain, T, t0, t[-1])[0]
                  for i in range(len(ARRAY))])
    s = VB.X_PADDLE - np.array(ARRAY)
    sm = float(s.mean())
    k, d = np.meshgrid(np.linspace(0.85 * k0, 1.15 * k0, 121), np.linspace(0.0, 1.0, 101), indexing="ij")
    k, d = k.ravel()[:, None], d.ravel()[:, None]
    A = np.stack([np.exp(-1j * k * s - d * s), np.exp(1j * k * s + d * (s - sm))], axis=2)  # (grid, gauges, 2)
    AH = np.conj(np.transpose(A, (0, 2, 1)))
    c = np.linalg.solve(AH @ A, AH @ Z)                                                     # normal equations
    r = np.linalg.norm(np.einsum("gij,gj->gi", A, c) - Z, axis=1)
    b, b0 = int(np.argmin(r)), int(np.argmin(np.where(d[:, 0] == 0, r, np.inf)))
    aI, aR = abs(c[b, 0]), abs(c[b, 1])
    return dict(s=s, H=2 * np.abs(Z), Hfit=2 * np.abs(A[b] @ c[b]), H0=2 * aI, delta=float(d[b, 0]),
                kratio=float(k[b, 0] / k0), KR=aR / (aI * np.exp(-d[b, 0] * sm)), resid=float(r[b] / np.linalg.norm(Z)),
                Hconst=2 * abs(c[b0, 0]), Hmean=float(np.mean(2 * np.abs(Z))))


def array_plot(path, curves, title=""):
    """The array's first-harmonic heights (points) and fits (lines) against the distance from the paddle, one
    panel per period, the target dashed: curves [(T, label, array_fit's dict, colour or None: the next one)];
    title is added to each panel's T."""
    fig, axs = plt.subplots(1, len(PERIODS), figsize=(5 * len(PERIODS), 3.6), squeeze=False)
    for T, lab, f, colour in curves:
        ax = axs[0][PERIODS.index(T)]
        line, = ax.plot(f["s"], f["H"], "o", ms=3, color=colour, label=lab)
        ax.plot(f["s"], f["Hfit"], "-", color=line.get_color(), lw=0.8)
    for T, ax in zip(PERIODS, axs[0]):
        ax.axhline(VB.WAVE_H, color="0.5", ls="--", lw=0.8)
        ax.set_title(f"T = {T:g} s{title}")
        ax.set_xlabel("distance from the paddle s [m]")
        ax.set_ylabel("first-harmonic height [m]")
        ax.legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    ap = M.study_parser(__doc__, "wave_resolution")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    plan = [(T, sp, 0, ()) for sp in ((0.02,) if args.quick else SPACINGS) for T in ((1.0,) if args.quick else PERIODS)]
    if not args.quick:
        plan += [REALISE + (i, ()) for i in range(1, NREAL + 1)] + [NUMERICS + (0, v) for v in VARIANTS]

    def one(r):
        T, sp, i, extra = r
        out = os.path.join(args.workdir, f"wave_T{T:g}_{1000 * sp:g}mm" + (f"_r{i}" if i else "")
                           + "".join(f"_{k}{v}" for k, v in extra))
        try:
            return r, out, M.run_mps(VB.WAVE, out, 1, {**array_opts(sp, T, args.quick, i), **dict(extra)},
                                     reuse=args.reuse)
        except Exception as e:  # keep going: the report says which run failed
            M.log(f"run {out} failed: {e}")
            return r, out, None

    with cf.ThreadPoolExecutor(max_workers=args.jobs) as ex:
        done = list(ex.map(one, plan))
    real = [d for d in done if not d[0][3] and (d[0][2] or (d[0][:2] == REALISE and not args.quick))]
    var = [d for d in done if d[0][3] or (d[0][:2] == NUMERICS and not d[0][2] and not args.quick)]
    done = [(r[:2], out, s) for r, out, s in done if not r[2] and not r[3]]
    rows, pts, summ, fits = [], {}, [s for r, _, s in real if r[2] and s], []
    for (T, sp), out, s in sorted(done, key=lambda d: (d[0][0], -d[0][1])):
        if s is None:
            rows.append([f"{T:g}", f"{1000 * sp:g}"] + ["n/a"] * 15 + ["failed"])
            continue
        summ.append(s)
        ok = s["status"] == "ok" and not args.quick
        a = VB.wave_analysis(out, T, "v") if ok else None
        f = array_fit(out, T) if ok else None
        if a:
            fits.append((T, sp, f))
            pair, fit = a["HI"] / VB.WAVE_H - 1, f["H0"] / VB.WAVE_H - 1
            pts.setdefault(T, []).append((s["wall_time_s"], abs(fit), abs(pair), sp))
        rows.append([f"{T:g}", f"{1000 * sp:g}", f"{VB.WAVE_H / sp:.1f}", s["particles"], s["steps"]] +
                    ([VB.height(f["H0"]), f"{f['delta']:.2f}", VB.height(f["H0"] * np.exp(-f["delta"])),
                      f"{f['kratio']:.3f}", f"{f['KR']:.3f}", f"{f['resid']:.3f}", VB.height(f["Hconst"]),
                      f"{f['Hmean']:.4f}",
                      VB.height(a["HI"]), f"{a['KR']:.3f}",
                      " / ".join(f"{h:.4f}" for h in a["Hg"])] if a else ["n/a"] * 11) +
                    [f"{s['wall_time_s']:.0f}", s["status"]])
    mach = M.machine()
    L = ["# The wave maker's height against the spacing\n",
         f"Written by `scripts/wave_resolution` (`scripts/wave_resolution.py`); every number comes from the runs it "
         f"made. Machine: {mach['cpu']}, {mach['nproc']} cores; {mach['mpi']}; date {mach['date']}; repository "
         f"revision `{mach['git']}`. {M.revisions_note(summ)} Runs: {args.jobs} at a time, 1 rank each (the wall "
         "times include sharing the machine).\n",
         "The damping-zone tank of docs/bodies.md (c): `input/wave_tank_2d.yaml` shortened to 3.2 m (paddle face at "
         "x = 3.0 m, water 0.3 m deep, damping zone over the first 1.41 m), the piston's stroke from Biesel's "
         f"transfer for H = {VB.WAVE_H} m. The step: the scene's `signal_speed: 4` bound, dt = 0.2 l0 / (4 m/s), "
         "so l0/dt is the same at every spacing. First harmonics of volume gauges (window half-width "
         f"{VB.VOL_WIDTH:g} m, its gain divided out) over whole periods from the time the absorber's reflection is "
         "steady at the gauges to the end. The issue's goal: the generated height within 10 % of the target.\n",
         f"*Array fit*: {len(ARRAY)} gauges every 5 cm from x = {ARRAY[0]:g} to {ARRAY[-1]:g} m "
         f"({VB.X_PADDLE - ARRAY[-1]:.1f} to {VB.X_PADDLE - ARRAY[0]:.1f} m before the paddle: past its evanescent "
         "modes, which fall as e^(-k_1 s) with k_1 h = 2.6-3.0 here, and before the damping zone). Least squares of "
         "an incident wave a_I e^(-i k s - delta s) and a reflected one, over k within 15 % of linear theory's and "
         "delta in [0, 1] 1/m: *H at the paddle* = 2 |a_I|, the height Biesel's transfer is about; delta is the "
         "height's decay per metre of travel (so the fitted incident height 1 m from the paddle is H e^(-delta)), "
         "K_R the reflection at the array's middle, *resid* the fit's residual relative to the data; *delta = 0*: "
         "the same fit for a wave of constant height (k still fitted). *Pair*: bodies.md's estimate from the two "
         "gauges at x = " +
         " and ".join(f"{VB.GAUGES[i]:g}" for i in VB.GAUGE_PAIR) + " m (Goda & Suzuki) with linear theory's k, "
         "which takes the gauges' scatter at face value.\n",
         M.md_table(["T [s]", "l0 [mm]", "H/l0", "particles", "steps", "array: H at the paddle [m]", "delta [1/m]",
                     "array: H 1 m from the paddle [m]", "k / k_linear", "K_R", "resid", "array, delta = 0: H_I [m]",
                     "array: mean H [m]", "pair: H_I [m]", "pair: K_R",
                     "first-harmonic H at x = " + " / ".join(f"{x:g}" for x in VB.GAUGES) + " m", "wall [s]",
                     "status"], rows) + "\n"]
    for T, p in sorted(pts.items()):
        for what, j in (("array fit, H at the paddle", 1), ("pair", 2)):
            within = [f"{1000 * q[3]:g} mm" for q in sorted(p, key=lambda q: -q[3]) if q[j] <= 0.1]
            L.append(f"T = {T:g} s, {what}: |H/H_target - 1| from {100 * min(q[j] for q in p):.1f} to "
                     f"{100 * max(q[j] for q in p):.1f} % over the spacings; within 10 % at " +
                     (", ".join(within) if within else "none") + ".\n")
    if pts:
        M.error_plot(os.path.join(args.docs, "img", "wave_resolution.png"),
                     {f"T = {T:g} s": p for T, p in pts.items()}, ("array fit", "pair"), 10, "|H / H_target - 1| [%]")
        L.append("![error against wall time](img/wave_resolution.png) (array fit: the height at the paddle)\n")
        array_plot(os.path.join(args.docs, "img", "wave_array.png"),
                   [(T, f"{1000 * sp:g} mm", f, None) for T, sp, f in fits])
        L.append("The array's first-harmonic heights (points) and the fit (lines); dashed: the target.\n\n"
                 "![the array and its fit](img/wave_array.png)\n")
    L += realisations_text(real)
    L += numerics_text(var, real)
    M.write_doc(os.path.join(args.docs if not args.quick else args.workdir, "wave_resolution.md"), L)


def label(extra, code=False):
    """The keys a variant sets, as text."""
    q = "`" if code else ""
    return ", ".join(f"{q}{k}: {v}{q}" for k, v in extra)


def finished(runs, T):
    """(tag, out, summary, the pair's analysis, the array fit) of the runs [(tag, out, summary)] that ran to the end."""
    return [(tag, out, s, VB.wave_analysis(out, T, "v"), array_fit(out, T)) for tag, out, s in runs
            if s and s["status"] == "ok"]


def numerics_text(var, real):
    """The NUMERICS case with each of VARIANTS against the scene's numerics, beside the realisations' spread."""
    got = finished([(r[3], out, s) for r, out, s in sorted(var, key=lambda d: len(d[0][3]))], NUMERICS[0])
    if len(got) < 2 or got[0][0]:   # the scene's own run is the reference
        return []
    T, sp = NUMERICS
    rows, moved = [], []
    for extra, out, s, a, f in got:
        if extra:
            moved.append((label(extra), 100 * (f["Hconst"] - got[0][4]["Hconst"]) / VB.WAVE_H))
        rows.append([label(extra, code=True) or "the scene's", VB.height(f["H0"]), f"{f['delta']:.2f}",
                     VB.height(f["Hconst"]), VB.height(a["HI"]), f"{f['resid']:.3f}", f"{s['wall_time_s']:.0f}"])
    stopped = [label(r[3]) + f" ({s['status']} at t = {s.get('sim_time', float('nan')):.2f} s)"
               for r, out, s in var if s and s["status"] != "ok"]
    spread = [array_fit(out, REALISE[0])["Hconst"] for r, out, s in real if s and s["status"] == "ok"]
    sd = 100 * np.std(spread, ddof=1) / VB.WAVE_H if len(spread) > 1 else float("nan")
    beyond = [f"{n} ({d:+.1f})" for n, d in moved if abs(d) > 2 * sd]
    return [f"## Other numerics at T = {T:g} s, {1000 * sp:g} mm\n",
            "One run each with the key given on top of the scene's (corrected gradient, hydrostatic surface "
            "value, collision distance 0.4 l0, restitution 0.2, no shifting): is the wave's loss on its way from the "
            "paddle the collisions' (their restitution), the particles' disorder (shifting) or the pressure "
            "gradient's (the symmetric one, far quieter in still water: docs/improved_mps.md)?"
            + (f" Stopped: {'; '.join(stopped)}." if stopped else "") + "\n",
            M.md_table(["numerics", "array: H at the paddle [m]", "delta [1/m]", "array, delta = 0: H_I [m]",
                        "pair: H_I [m]", "resid", "wall [s]"], rows) + "\n",
            "Against the scene's numerics the constant-height fit moves by "
            + ", ".join(f"{d:+.1f} points ({n})" for n, d in moved) + ". One run is one realisation: "
            + (f"at {1000 * REALISE[1]:g} mm the constant-height fit's spread over {len(spread)} realisations is "
               f"{sd:.1f} % of the target (sd, above). Beyond twice that: "
               + (", ".join(beyond) + ", lower; none keeps more of the wave by more than that." if beyond and
                  all(d < 0 for n, d in moved if abs(d) > 2 * sd) else ", ".join(beyond) or "none") + "\n"
               if len(spread) > 1 else "differences of a few per cent are within the realisations' spread.\n")]


def realisations_text(real):
    """The REALISE case's runs: each one's heights, then their mean and spread."""
    got = finished([(r[2], out, s) for r, out, s in sorted(real)], REALISE[0])
    lost = [r[2] for r, out, s in sorted(real) if not (s and s["status"] == "ok")]
    if len(got) < 2:
        return []
    T, sp = REALISE
    rows, vals = [], []
    for i, out, s, a, f in got:
        v = (f["H0"], f["Hconst"], f["Hmean"], a["HI"])
        vals.append(v)
        rows.append([str(i), f"{ramp(T, i):g}", *(VB.height(h) for h in v), f"{f['delta']:.2f}",
                     f"{s['wall_time_s']:.0f}"])
    vals = np.array(vals)
    m, sd = vals.mean(axis=0), vals.std(axis=0, ddof=1)
    rows.append(["mean ± sd", "", *(f"{a:.4f} ± {b:.4f} ({100 * (a / VB.WAVE_H - 1):+.1f} ± {100 * b / VB.WAVE_H:.1f} %)"
                                    for a, b in zip(m, sd)), "", ""])
    return [f"## Realisations at T = {T:g} s, {1000 * sp:g} mm\n",
            "The same run with its ramp-up 2 ms longer each time (0.1 % of it: physically the same wave, another "
            "particle path; realisation 0 is the run of the table above): how far one run's height is from the mean "
            "of several." + (f" Not run or not finished: realisation {', '.join(map(str, lost))}." if lost else "") + "\n",
            M.md_table(["realisation", "ramp-up [s]", "array: H at the paddle [m]", "array, delta = 0: H_I [m]",
                        "array: mean H [m]", "pair: H_I [m]", "delta [1/m]", "wall [s]"], rows) + "\n",
            f"Over the {len(got)} realisations the constant-height fit reads {100 * (m[1] / VB.WAVE_H - 1):+.1f} % "
            f"± {100 * sd[1] / VB.WAVE_H:.1f} (sd; standard error of the mean {100 * sd[1] / VB.WAVE_H / np.sqrt(len(got)):.1f}) "
            f"and the height at the paddle {100 * (m[0] / VB.WAVE_H - 1):+.1f} % ± {100 * sd[0] / VB.WAVE_H:.1f}.\n"]


if __name__ == "__main__":
    main()
