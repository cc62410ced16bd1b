#!/usr/bin/env python3
"""Validation of mpsfloat's floating bodies, wave maker and absorbers. Writes
docs/bodies.md and docs/img/bodies_*.png. Every number in the report comes from the runs made
(or reused, when the same command line already ran to the end) by this
script; nothing is typed in by hand.

  (a) Archimedes: input/floating_box_2d.yaml held at the analytic draft (time
      mean of the vertical fluid force against m g) and free in heave (time
      mean draft against m/(rho B)), at three spacings, error against run time.
  (b) Roll decay: input/roll_decay_2d.yaml (10 deg heel): period from zero
      crossings against linear theory, damping ratio from the logarithmic
      decrement, at two spacings.
  (c) Wave maker: input/wave_tank_2d.yaml (piston, Biesel stroke) with the
      paddle moved to x = 3.0 m, T = 1.0 s and 1.6 s: incident wave height
      from the first harmonic at two gauges (Goda & Suzuki 1976) against the
      target, and the reflection coefficient of the damping zone and of a
      stair-like beach made of plain walls (same length, no damping zone);
      the paddle's own wave (what Biesel's transfer is about) by taking out
      of the incident wave the reflected one the piston sends back; the
      beach tank once more over a longer record.
The Naito & Sueyoshi cases have their own script, scripts/naito_cases.

Runs are independent, so they are made N at a time (--jobs), each on
--ranks ranks (on a 2-core machine 2 jobs x 1 rank has the best throughput).
"""
import argparse
import concurrent.futures as cf
import math
import os
import shlex
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

G = 9.81
RHO = 1000.0
REFDIR = os.path.join(M.ROOT, "tests", "data", "reference")

BOX = "input/floating_box_2d.yaml"
ROLL = "input/roll_decay_2d.yaml"
WAVE = "input/wave_tank_2d.yaml"

# wave tank: the scene's tank shortened to 3.2 m (paddle face at 3.0 m) to fit the time budget
WAVE_H, WAVE_DEPTH = 0.04, 0.3
X_PADDLE = 3.0
GAUGES = [1.6, 1.9, 2.2, 2.5]          # x [m]; the pair used is GAUGE_PAIR
GAUGE_PAIR = (1, 2)                     # 1.9 and 2.2: 1.1 and 0.8 m (3.7 h, 2.7 h) from the paddle
# at each station two gauges: the highest particle (g1-g4, the scene's) and the water column's volume
# under a triangular window (v1-v4, probes width; smooth in the particle positions, docs/wave_study.md)
VOL_WIDTH = 0.04
KINDS = (("v", "volume"), ("g", "highest particle"))
ABSORBER_LEN = 1.41                     # damping zone 1.41 -> 0 (the scene's 1.4, on the lattice), or the beach
# stair-like beach: five steps of equal length rising from 0.06 m to 0.33 m (above the 0.3 m water)
STAIR_X = [1.41, 1.13, 0.85, 0.56, 0.28, 0.0]
STAIR_Z = [0.06, 0.12, 0.18, 0.24, 0.33]


def box_consts():
    B, D, rb = 0.2, 0.1, 500.0
    m = rb * B * D
    d = m / (RHO * B)
    GM = d / 2 + B * B / (12 * d) - D / 2
    IG = m * (B * B + D * D) / 12
    A44 = math.pi * RHO * (B / 2) ** 4 / 16
    return dict(B=B, D=D, m=m, d=d, GM=GM, IG=IG, A44=A44,
                T_dry=2 * math.pi * math.sqrt(IG / (m * G * GM)),
                T_est=2 * math.pi * math.sqrt((IG + A44) / (m * G * GM)))


def wavenumber(T, h):
    w = 2 * math.pi / T
    k = w * w / G
    for _ in range(200):
        k = w * w / (G * math.tanh(k * h))
    return k


def group_velocity(T, h):
    k = wavenumber(T, h)
    c = 2 * math.pi / T / k
    return c * 0.5 * (1 + 2 * k * h / math.sinh(2 * k * h))


# ---------------------------------------------------------------- run plan
def plan(args):
    """(key, scene, outdir, options) of every run, in priority order."""
    q = args.quick
    # 5 mm: 3 s, so that the window's standard error (0.36 % over 0.75 s) can decide the 1 % target
    held_end = {0.02: 2.0, 0.01: 2.0, 0.005: 3.0, 0.0025: 1.0}
    free_end = {0.02: 3.0, 0.01: 3.0, 0.005: 3.0, 0.0025: 1.0}

    def held(sp):
        return (f"held_{sp:g}", BOX, {"spacing": sp, "end_time": 0.3 if q else held_end[sp], "output_interval": 0.5,
                                      "bodies_0_fix": "x,z,roll"})

    def free(sp):
        return (f"free_{sp:g}", BOX, {"spacing": sp, "end_time": 0.3 if q else free_end[sp], "output_interval": 0.5})

    def held_long(sp, end):   # the held box over a longer time: does its force settle where the window says?
        return (f"long_held_{sp:g}", BOX, {"spacing": sp, "end_time": end, "output_interval": 1.0, "bodies_0_fix": "x,z,roll"})

    def heel(sp):
        return (f"heel_{sp:g}", BOX, {"spacing": sp, "end_time": 0.3 if q else 1.0, "output_interval": 0.5,
                                      "bodies_0_fix": "x,z,roll", "bodies_0_heel": HEEL_DEG})

    def roll(sp, end):
        return (f"roll_{sp:g}", ROLL, {"spacing": sp, "end_time": 0.3 if q else end, "output_interval": 0.5})

    def wave(T, ab):
        return (f"wave_T{T:g}_{ab}", WAVE, wave_opts(0.01, T, ab, q))

    def wave_long(T):   # the beach tank past the piston's re-reflection of the beach's wave
        return (f"wave_T{T:g}_beach_long", WAVE, wave_opts(0.01, T, "beach", q, WAVE_LONG_END))

    if q:
        runs = [held(0.02), free(0.02), heel(0.02), roll(0.02, 0.3), wave(1.0, "damping"), wave(1.0, "beach")]
    else:   # priority order: what is needed first runs first
        runs = [held(0.01), free(0.01), heel(0.01), roll(0.01, 4.0), held(0.02), free(0.02), heel(0.02),
                roll(0.02, 4.0), held(0.005), free(0.005), heel(0.005), roll(0.005, 3.0),
                wave(1.0, "damping"), wave(1.0, "beach")]
        runs += [wave(1.6, "damping"), wave(1.6, "beach")]
        runs += [wave_long(1.0), wave_long(1.6)]
        runs += [held(0.0025), held_long(0.01, 8.0), held_long(0.005, 8.0), held_long(0.0025, 3.0)]
        if args.fine:
            runs += [free(0.0025)]
    return [(k, s, os.path.join(args.workdir, k), o) for k, s, o in runs]


WAVE_LONG_END = 16.0   # [s] the long beach runs: two round trips paddle -> beach -> paddle and more
WAVE_LONG_PERIODS = {1.0: 6, 1.6: 4}   # their window: the last periods
WAVE_RAMP = {1.0: 2.0, 1.6: 1.6}   # ramp-up [s]: two periods at T = 1.0 s (the default), one at 1.6 s (time budget)


def wave_end(T):
    """Simulated time: incident and absorber-reflected waves steady at the far gauge of the pair
    (reflection taken at the absorber's front, x = 1.41 m), then three more periods."""
    return round(wave_window(T)[0] + (3 if T < 1.2 else 2) * T + 0.05, 2)


def wave_window(T):
    cg = group_velocity(T, WAVE_DEPTH)
    ramp = WAVE_RAMP.get(T, 2 * T)
    xg = min(GAUGES[i] for i in GAUGE_PAIR)
    # the reflected wave's steady part reaches the gauge after paddle -> absorber front -> gauge
    t0 = ramp + ((X_PADDLE - ABSORBER_LEN) + (xg - ABSORBER_LEN)) / cg + 0.5 * T
    # incident-only window: steady incident at the far gauge, before the first reflection returns
    xfar = min(GAUGES[i] for i in GAUGE_PAIR)
    ti = ramp + (X_PADDLE - xfar) / cg + 0.5 * T
    tr = ((X_PADDLE - ABSORBER_LEN) + (max(GAUGES[i] for i in GAUGE_PAIR) - ABSORBER_LEN)) / cg  # first reflected front
    return t0, ti, tr


def wave_opts(sp, T, absorber, quick, end=None):
    o = {"spacing": sp, "end_time": 0.3 if quick else (end or wave_end(T)), "output_interval": 0.5,
         "walls_0_max": f"{X_PADDLE + 0.2:g},0.5", "walls_1_min": f"{X_PADDLE:g},0",
         "walls_1_max": f"{X_PADDLE + 0.04:g},0.5", "walls_1_period": T,
         "fluid_0_max": f"{X_PADDLE:g},{WAVE_DEPTH:g}", "damping_0_from": ABSORBER_LEN}
    if WAVE_RAMP.get(T, 2 * T) != 2 * T:
        o["walls_1_ramp"] = WAVE_RAMP[T]
    for i, x in enumerate(GAUGES):
        o[f"probes_{i}_at"] = x
        n = len(GAUGES) + i
        o.update({f"probes_{n}_name": f"v{i + 1}", f"probes_{n}_type": "gauge", f"probes_{n}_at": x,
                  f"probes_{n}_width": VOL_WIDTH})
    if absorber == "beach":
        # no damping zone (a negligible rate: the key must be positive), plain walls instead
        o["damping_0_rate"] = 1e-9
        v = [(0, 0), (STAIR_X[0], 0)]
        for i, z in enumerate(STAIR_Z):
            v += [(STAIR_X[i], z), (STAIR_X[i + 1], z)]
        v = v[:-1] + [(0.0, STAIR_Z[-1])]
        o["walls_2_type"] = "polygon"
        o["walls_2_vertices"] = ",".join(f"{a:g},{b:g}" for a, b in v)
        o["fluid_0_min"] = f"{STAIR_X[0]:g},0"
        for i in range(len(STAIR_Z) - 1):
            o[f"fluid_{i + 1}_min"] = f"{STAIR_X[i + 1]:g},{STAIR_Z[i]:g}"
            o[f"fluid_{i + 1}_max"] = f"{STAIR_X[i]:g},{WAVE_DEPTH:g}"
    return o


def command_text(args, key, scene, out, opts):
    """The command line M.run_mps writes to command.txt for this run."""
    a = []
    for k, v in opts.items():
        a += [f"-{k}"] + ([] if v is None else [str(v)])
    return shlex.join(M.mpiexec(args.ranks) + [M.MPSFLOAT, "-scene", scene, "-output_dir", out, "-overwrite",
                                               "-quiet"] + a)


def execute(args, runs):
    results = {}

    def one(r):
        key, scene, out, opts = r
        try:
            return key, M.run_mps(scene, out, args.ranks, opts, reuse=True, logfile=out + ".log")
        except Exception as e:  # keep going: the report says which run failed
            M.log(f"run {key} failed: {e}")
            return key, None

    with cf.ThreadPoolExecutor(max_workers=args.jobs) as ex:
        for key, s in ex.map(one, runs):
            results[key] = s
    return results


# ---------------------------------------------------------------- analyses
def window_mean(t, y, t0, t1=None):
    sel = (t >= t0) & (t <= (t1 if t1 is not None else t[-1]))
    return float(np.mean(y[sel])), float(np.std(y[sel])), int(sel.sum())


def time_mean(t, y, t0):
    """Time-weighted mean (steps have variable dt) over t >= t0."""
    sel = t >= t0
    tt, yy = t[sel], y[sel]
    if tt.size < 2:
        return float("nan")
    return float(np.trapz(yy, tt) / (tt[-1] - tt[0]))


def block_se(t, y, t0, nb=5):
    """Standard error of the time mean over t >= t0 from nb consecutive blocks (the noise is correlated)."""
    sel = t >= t0
    tt, yy = t[sel], y[sel]
    edges = np.linspace(tt[0], tt[-1], nb + 1)
    m = [time_mean(tt[(tt >= a) & (tt <= b)], yy[(tt >= a) & (tt <= b)], a) for a, b in zip(edges[:-1], edges[1:])]
    return float(np.std(m, ddof=1) / math.sqrt(nb))


def archimedes(args, runs, res):
    c = box_consts()
    W = c["m"] * G
    rows = []
    for key, scene, out, opts in runs:
        if not (key.startswith("held_") or key.startswith("free_")) or not res.get(key):
            continue
        s = res[key]
        ser = M.read_series(out)
        t = ser["t"]
        tend = t[-1]
        t0 = 0.5 * tend   # settled window: the second half of the run
        level = time_mean(t, ser["level_eta"], t0)   # the highest-particle gauge reads the rough surface high (docs/pressure_bias.md)
        if key.startswith("held_"):
            fz = time_mean(t, ser["box_fz"], t0)
            se = block_se(t, ser["box_fz"], t0) / W
            val, ref = fz, W
            err = (fz - W) / W
            err_level = fz / (RHO * G * c["B"] * (level - (0.2 - c["d"]))) - 1
        else:
            z = time_mean(t, ser["box_z"], t0)
            se = block_se(t, ser["box_z"], t0) / c["d"]
            val = c["d"] - (z - 0.2)
            ref = c["d"]
            err = (val - ref) / ref
            err_level = (level - (z - c["D"] / 2)) / c["d"] - 1
        if s["status"] != "ok":   # a run that stopped itself has no settled window
            val = err = se = level = err_level = float("nan")
        rows.append(dict(key=key, kind=key.split("_")[0], sp=float(opts["spacing"]), val=val, ref=ref, err=err, se=se,
                         level=level, err_level=err_level,
                         t0=t0, tend=tend, wall=s["wall_time_s"], n=s["particles"], steps=s["steps"],
                         status=s["status"], s=s, t=t,
                         y=ser["box_fz"] if key.startswith("held_") else c["d"] - (ser["box_z"] - 0.2)))
    return rows


HEEL_DEG = 5


def pct(x, spec="+.2f"):
    """A fraction as per cent, n/a where there is none."""
    return "n/a" if not np.isfinite(x) else f"{100 * x:{spec}} %"


def held_drift(runs, res):
    """The long held runs: the error of the vertical force against m g, time-mean over each second and over
    the second half."""
    W = box_consts()["m"] * G
    rows = []
    for key, scene, out, opts in runs:
        if not key.startswith("long_held_") or not res.get(key):
            continue
        ser = M.read_series(out)
        t, fz = ser["t"], ser["box_fz"]
        per = [time_mean(t[t <= a + 1], fz[t <= a + 1], a) / W - 1 for a in np.arange(0.0, t[-1] - 0.5, 1.0)]
        rows.append(dict(sp=float(opts["spacing"]), tend=t[-1], per=per, half=time_mean(t, fz, 0.5 * t[-1]) / W - 1,
                         se=block_se(t, fz, 0.5 * t[-1]) / W, wall=res[key]["wall_time_s"], status=res[key]["status"],
                         level=open_water_level(out, float(opts["spacing"]))))
    return sorted(rows, key=lambda r: -r["sp"])


BOX_SPAN = (0.3, 0.5)   # the box's x range in input/floating_box_2d.yaml


def open_water_level(out, sp):
    """[(t, level, mean height of the water)] from the snapshots: the level is the mean over the columns clear
    of the box (2 cm each side) of the highest fluid particle, plus l0/2, as the lattice was filled."""
    rows = []
    for path in M.snapshots(out):
        d = M.read_snapshot(path, ("position", "kind"))
        x = d["position"][d["kind"] == 0]
        col = np.floor(x[:, 0] / sp).astype(int)
        keep = (x[:, 0] < BOX_SPAN[0] - 0.02) | (x[:, 0] > BOX_SPAN[1] + 0.02)
        tops = [x[keep & (col == k), 1].max() for k in np.unique(col[keep])]
        rows.append((d["time"], float(np.mean(tops)) + 0.5 * sp, float(x[:, 1].mean())))
    return rows


def heeling(runs, res):
    """The box held at HEEL_DEG: time-mean moment about G over t >= 0.4 s against the wall-sided restoring
    moment -m g sin(theta) (GM + BM tan^2(theta) / 2) (exact while the deck and keel stay dry and wet)."""
    c = box_consts()
    th = math.radians(HEEL_DEG)
    BM = c["B"] ** 2 / (12 * c["d"])
    ref = -c["m"] * G * math.sin(th) * (c["GM"] + 0.5 * BM * math.tan(th) ** 2)
    rows = []
    for key, scene, out, opts in runs:
        if not key.startswith("heel_") or not res.get(key):
            continue
        s, ser = res[key], M.read_series(out)
        t, t0 = ser["t"], 0.4
        mean = time_mean(t, ser["box_m"], t0)
        rows.append(dict(sp=float(opts["spacing"]), n=s["particles"], val=mean, ref=ref, err=mean / ref - 1,
                         se=block_se(t, ser["box_m"], t0) / abs(ref), noise=float(np.std(ser["box_m"][t >= t0]) / abs(ref)),
                         fz=time_mean(t, ser["box_fz"], t0) / (c["m"] * G) - 1, t0=t0, tend=t[-1],
                         wall=s["wall_time_s"], status=s["status"]))
    return sorted(rows, key=lambda r: -r["sp"])


def zero_crossings(t, y):
    s = np.sign(y)
    idx = np.where((s[:-1] != 0) & (s[:-1] != s[1:]))[0]
    return np.array([t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i]) for i in idx])


NHALF = 4   # half-periods (and decrements) used: the first two cycles


def roll_analysis(out, body="box"):
    ser = M.read_series(out)
    t, th = ser["t"], ser[f"{body}_roll"]
    zc = zero_crossings(t, th)
    res = {"t": t, "th": th, "zc": zc}
    if zc.size >= 3:
        halves = np.diff(zc)
        res["T"] = float(2 * np.mean(halves[:NHALF]))   # the first two cycles (the later ones are noisy)
        res["T_all"] = float(2 * np.mean(halves))
        res["T_first"] = float(2 * halves[0]) if halves.size else float("nan")
    else:
        res["T"] = res["T_all"] = float("nan")
    # extremes: the initial heel, then the largest |theta| between successive crossings
    amps, tp = [abs(th[0])], [t[0]]
    for a, b in zip(zc[:-1], zc[1:]):
        sel = (t > a) & (t < b)
        if sel.any():
            i = np.argmax(np.abs(th[sel]))
            amps.append(abs(th[sel][i]))
            tp.append(t[sel][i])
    amps = np.array(amps)
    res["amps"], res["tp"] = amps, np.array(tp)
    if amps.size >= 3:
        dh = np.log(amps[:-1] / amps[1:])          # half-cycle decrements
        dh = dh[np.isfinite(dh)]
        res["delta_half"] = dh
        d = float(np.mean(dh[:NHALF])) if dh.size else float("nan")   # first two cycles
        res["zeta"] = d / math.sqrt(math.pi ** 2 + d * d)
        res["delta_full"] = 2 * d
    else:
        res["zeta"] = res["delta_full"] = float("nan")
    res["mean_after"] = float(np.mean(th[t > 0.5 * t[-1]]))
    return res


def first_harmonic(t, eta, T, t0, t1):
    """Complex amplitude Z of eta = Re(Z exp(i w t)) over whole periods in [t0, t1]."""
    n = int(math.floor((t1 - t0) / T + 1e-9))
    if n < 1:
        return complex("nan"), 0
    tt = np.linspace(t0, t0 + n * T, 64 * n, endpoint=False)
    e = np.interp(tt, t, eta)
    e = e - e.mean()
    w = 2 * math.pi / T
    return complex(2 * np.mean(e * np.exp(-1j * w * tt))), n


def goda_suzuki(Z1, Z2, x1, x2, k):
    """Incident (travelling to -x, from the paddle at the right) and reflected amplitudes
    from two gauges: eta = Re[(A_I e^{+ikx} + A_R e^{-ikx}) e^{iwt}]."""
    A = np.array([[np.exp(1j * k * x1), np.exp(-1j * k * x1)], [np.exp(1j * k * x2), np.exp(-1j * k * x2)]])
    aI, aR = np.linalg.solve(A, np.array([Z1, Z2]))
    return aI, aR


def incident_reflected(Z, x, k, delta=0.0, xm=0.0):
    """Complex a_I, a_R and the residual of the least-squares fit of the stations' complex amplitudes Z to
    a_I e^{ikx} e^{delta (x - x_paddle)} + a_R e^{-ikx} e^{-delta (x - xm)} (delta = 0: Mansard & Funke 1980)."""
    x, Z = np.array(x), np.array(Z)
    A = np.array([np.exp(1j * k * x + delta * (x - X_PADDLE)), np.exp(-1j * k * x - delta * (x - xm))]).T
    (aI, aR), *_ = np.linalg.lstsq(A, Z, rcond=None)
    return aI, aR, float(np.linalg.norm(A @ np.array([aI, aR]) - Z))


def paddle_own(aI, aR, k):
    """The piston's own wave: at its face the wave leaving it is its own plus the incoming one reflected
    (a vertical wall reflects in phase), so own = outgoing - incoming there (linear waves, steady)."""
    return aI * np.exp(1j * k * X_PADDLE) - aR * np.exp(-1j * k * X_PADDLE)


def wave_analysis(out, T, kind="v", window=None):
    """Incident and reflected heights from gauges of one kind (v: volume, g: highest particle); a volume
    gauge's triangular window scales a wave of wavenumber k by sinc^2(k w / 2), divided out here.
    window: (t0, t1) instead of the short runs' (from the absorber's reflection being steady to the end)."""
    ser = M.read_series(out)
    t = ser["t"]
    k = wavenumber(T, WAVE_DEPTH)
    gain = np.sinc(k * VOL_WIDTH / 2 / np.pi) ** 2 if kind == "v" else 1.0
    t0, ti, tr = wave_window(T)
    t1 = t[-1]
    if window:
        t0, t1 = window
    i1, i2 = GAUGE_PAIR
    x1, x2 = GAUGES[i1], GAUGES[i2]
    names = [f"{kind}{i + 1}_eta" for i in range(len(GAUGES))]
    ser = dict(ser)
    for nm in names:
        ser[nm] = WAVE_DEPTH + (ser[nm] - WAVE_DEPTH) / gain
    e1, e2 = ser[names[i1]] - WAVE_DEPTH, ser[names[i2]] - WAVE_DEPTH
    Zs = np.array([first_harmonic(t, ser[nm] - WAVE_DEPTH, T, t0, t1)[0] for nm in names])
    n = first_harmonic(t, e1, T, t0, t1)[1]
    Z1, Z2 = Zs[i1], Zs[i2]
    aI, aR = goda_suzuki(Z1, Z2, x1, x2, k)
    Hg = list(2 * np.abs(Zs))
    bI, bR, resid = incident_reflected(Zs, GAUGES, k)
    resid /= np.linalg.norm(Zs)
    # incident-only window (before the first reflected front reaches the pair)
    Zi1, ni = first_harmonic(t, e1, T, ti, tr)
    Zi2, _ = first_harmonic(t, e2, T, ti, tr)
    return dict(t=t, eta=[ser[nm] - WAVE_DEPTH for nm in names], k=k, kh=k * WAVE_DEPTH, dx=x2 - x1,
                kdx=k * (x2 - x1), t0=t0, t1=t0 + n * T, n=n, HI=2 * abs(aI), HR=2 * abs(aR),
                KR=abs(aR) / abs(aI) if abs(aI) > 0 else np.nan, Hown=2 * abs(paddle_own(aI, aR, k)),
                HIa=2 * abs(bI), KRa=abs(bR) / abs(bI) if abs(bI) > 0 else np.nan,
                Howna=2 * abs(paddle_own(bI, bR, k)), resid=resid,
                H1=2 * abs(Z1), H2=2 * abs(Z2), Hg=Hg, ti=ti, tr=tr, ni=ni,
                Hi1=2 * abs(Zi1) if ni else np.nan, Hi2=2 * abs(Zi2) if ni else np.nan)


# ---------------------------------------------------------------- report
DOCS = os.path.join(M.ROOT, "docs")   # --quick writes its report under its work directory instead


def img(name):
    return os.path.join(DOCS, "img", f"bodies_{name}.png")


def height(H):
    """A wave height with its error against the target."""
    return f"{H:.4f} ({100 * (H / WAVE_H - 1):+.1f} %)"


def within_goal(H):
    """Whether a wave height meets the 10 % goal, as the report says it."""
    return "within" if abs(H / WAVE_H - 1) <= 0.1 else "**outside**"


def figure(fig, name, alt):
    """Saves and closes fig as img(name); the report's line that shows it."""
    fig.tight_layout()
    fig.savefig(img(name), dpi=110)
    plt.close(fig)
    return f"![{alt}](img/bodies_{name}.png)\n"


def report(args, runs, res):
    c = box_consts()
    mach = M.machine()
    L = []
    A = L.append
    summaries = [s for s in res.values() if s]
    A("# Floating bodies, wave maker and absorbers: validation\n")
    A("Written by `scripts/validate_bodies` (`scripts/validate_bodies.py`); every number below comes from the "
      "runs listed in the last section, made by that script. Re-running it reuses a run only when the same "
      "command line already finished in the work directory.\n")
    A(f"Machine: {mach['cpu']}, {mach['nproc']} cores; {mach['mpi']}; date {mach['date']}; "
      f"repository revision `{mach['git']}`. {M.revisions_note(summaries)} "
      f"Runs: {args.jobs} at a time, {args.ranks} MPI rank(s) each (on 2 cores this gives more throughput than "
      "one 2-rank run); the wall times are those of `summary.json` and include the slowdown of sharing the "
      "machine with the other runs (and, at times, with builds and tests), so they are upper bounds of "
      "the cost, not benchmarks (µs/particle-step in the last table shows the spread).\n")

    modes = sorted({s.get("modules", {}).get("body_pressure", "wall") for s in summaries})   # before the key: wall
    A("Body force from: " + " and ".join(f"`body_pressure: {m}`" for m in modes) + " (docs/body_pressure.md "
      "compares the two on the Archimedes, heel and roll cases).\n")
    num = sorted({(s.get("scene", ""), s.get("modules", {}).get("gradient", "standard"),
                   s.get("modules", {}).get("surface_pressure", "zero")) for s in summaries if s.get("modules")})
    A("Pressure numerics (scene keys `gradient`, `surface_pressure`, from each run's summary.json): "
      + "; ".join(f"`{g}` / `{p}`" + (f" ({os.path.basename(sc)})" if sc else "") for sc, g, p in num) + ".\n")
    S = []                        # summary lines, filled by the sections, inserted here
    at_summary = len(L)
    # (a)
    A("## (a) Archimedes: the floating box at its analytic draft\n")
    A(f"`{BOX}`: box B = {c['B']} m, D = {c['D']} m, density 500 kg/m³, m = {c['m']:g} kg/m, "
      f"weight m g = {c['m'] * G:.3f} N/m, analytic draft d = m/(ρ B) = {c['d']:g} m, water 0.2 m deep. "
      "*Held*: `-bodies_0_fix x,z,roll`, the time-mean of the vertical fluid force `box_fz` over the second "
      "half of the run against m g. *Free in heave* (the scene's default, x and roll fixed): time-mean draft "
      "d = 0.05 − (z̄ − 0.2) over the second half against 0.05 m. The issue's target is 1 %. *level*: the "
      "time mean of the gauge `level`; *error against the level*: against ρ g B (level − keel) for the held box, "
      "the draft level − keel for the free one (the gauge is the highest particle, which the rough surface lifts 2-3 mm; the water's volume itself stays to 0.1-0.3 %, docs/pressure_bias.md); "
      "the ≤ 1 % column is for the nominal error.\n")
    rows = archimedes(args, runs, res)
    tab = []
    for r in rows:
        tab.append([r["kind"], f"{r['sp']:g}", r["n"], f"{r['tend']:g}", f"[{r['t0']:.2f}, {r['tend']:.2f}]",
                    M.fmt(r['val'], ".4f"), f"{r['ref']:.4f}", pct(r['err']), "± " + pct(r['se'], ".2f"),
                    M.fmt(r['level'], ".4f"), pct(r['err_level']),
                    ("yes" if abs(r["err"]) <= 0.01 else "no") if r["status"] == "ok" else "—", f"{r['wall']:.0f}",
                    r["status"] if r["status"] == "ok" else f"{r['status']} at t = {r['tend']:.3g} s"])
    A(M.md_table(["case", "l0 [m]", "particles", "t_end [s]", "mean over [s]", "measured", "reference",
                  "error", "± block SE", "level [m]", "error against the level", "≤ 1 %", "wall [s]", "status"], tab) + "\n")
    for kind, what in (("held", "vertical force of the held box"), ("free", "mean draft of the free box")):
        rr = sorted([r for r in rows if r["kind"] == kind], key=lambda r: -r["sp"])
        if not rr:
            continue
        ok = [r for r in rr if abs(r["err"]) <= 0.01]
        errs = ", ".join(f"{100 * r['err']:+.2f} % at l0 = {r['sp']:g} m" if r["status"] == "ok" else
                         f"stopped itself ({r['status']}) at t = {r['tend']:.3g} s at l0 = {r['sp']:g} m" for r in rr)
        S.append(f"Archimedes, {what}: {errs} (target 1 %: " + ("met at l0 = " + ", ".join(f"{r['sp']:g}" for r in ok)
                 + " m" if ok else "not met") + ").")
        A(f"*{what.capitalize()}*: {errs}. " + ("The 1 % target is met at l0 = " + ", ".join(f"{r['sp']:g}" for r in ok) + " m." if ok else "The 1 % target is **not met** at any spacing run.")
          + "\n")
    noise = []
    for r in rows:
        if r["kind"] == "held" and r["status"] == "ok":
            sel = r["t"] >= r["t0"]
            y = r["y"][sel] / (c["m"] * G)
            early = (r["t"] >= 0.1) & (r["t"] <= 0.4)
            ye = r["y"][early] / (c["m"] * G)
            noise.append(f"l0 = {r['sp']:g} m: over 0.1–0.4 s mean {np.mean(ye):.2f} m g, standard deviation "
                         f"{np.std(ye):.2f} m g; in the window: standard deviation {np.std(y):.2f} m g, 5–95 % range "
                         f"{np.percentile(y, 5):.2f}–{np.percentile(y, 95):.2f} m g, {100 * np.mean(y == 0):.1f} % of "
                         "the steps with zero force")
    if noise:
        A("Noise of the held box's force (step to step, from the pressure of the surface particles): "
          + "; ".join(noise) + " (right-hand plot).\n")
    drift = held_drift(runs, res)
    if drift:
        A("*Longer runs of the held box* (`long_held_*`: the same run as *held*, longer): the force's error against "
          "m g, time-mean over each second and over the run's second half. Where the error moves from second to "
          "second by more than the block SE, the window of the table above has not seen the force settle.\n")
        d = box_consts()["d"]

        def lv(r):   # the level at 1 s and at the end, and what its change does to the force at a fixed draft
            l1 = min(r["level"], key=lambda v: abs(v[0] - 1.0))
            le = r["level"][-1]
            return (f"{1e3 * l1[1]:.2f} → {1e3 * le[1]:.2f} mm ({100 * (le[1] - l1[1]) / d:+.1f} % of the force); "
                    f"mean height {1e3 * l1[2]:.2f} → {1e3 * le[2]:.2f} mm")
        A(M.md_table(["l0 [m]", "t_end [s]", "error in each second (0-1, 1-2, ... s)", "second half", "± block SE",
                      "open-water level from 1 s to the end (snapshots)", "wall [s]", "status"],
                     [[f"{r['sp']:g}", f"{r['tend']:g}", " / ".join(f"{100 * e:+.1f}" for e in r["per"]) + " %",
                       f"{100 * r['half']:+.2f} %", f"± {100 * r['se']:.2f} %", lv(r) if r["level"] else "n/a",
                       f"{r['wall']:.0f}", r["status"]]
                      for r in drift]) + "\n")
        A("*Open-water level*: the mean over the fluid columns clear of the box of the highest particle plus l0/2 "
          "(what the filled lattice starts at, 0.2 m), from the snapshots written every second; a level that falls "
          "while the box is held at its draft takes its share of the force with it (the force at a fixed keel is "
          "ρ g B (level − keel)). *Mean height*: of all fluid particles: the water settling.\n")
        S.append("Archimedes, the held box over longer runs (second half): " +
                 ", ".join(f"{100 * r['half']:+.2f} % at l0 = {r['sp']:g} m ({r['tend']:g} s; 1 %: "
                           f"{'met' if abs(r['half']) <= 0.01 else 'not met'})" for r in drift) +
                 "; the force keeps moving after the short runs' windows (section a).")
    A("± block SE: the standard error of the time mean estimated from five consecutive blocks of the window "
      "(the step-to-step noise is correlated, so this is the honest uncertainty of the mean; where it is "
      "larger than 1 % the window is too short to decide the 1 % target either way).\n")
    A("Measured: N/m (held, time-mean `box_fz`) or m (free, mean draft). The force on a held box is noisy from "
      "step to step (the pressure of the surface particles); only its time mean is meaningful.\n")
    hrows = heeling(runs, res)
    if rows:
        fig, ax = plt.subplots(1, 2, figsize=(11, 4))
        if hrows:
            rr = sorted(hrows, key=lambda r: r["wall"])
            ax[0].loglog([r["wall"] for r in rr], [max(abs(r["err"]), 1e-5) * 100 for r in rr], "^-",
                         label=f"held at {HEEL_DEG} deg: moment")
            for r in rr:
                ax[0].annotate(f"l0={r['sp']:g}", (r["wall"], max(abs(r["err"]), 1e-5) * 100), fontsize=8)
        for kind, mk in (("held", "o-"), ("free", "s-")):
            rr = sorted([r for r in rows if r["kind"] == kind and r["status"] == "ok"], key=lambda r: r["wall"])
            if rr:
                ax[0].loglog([r["wall"] for r in rr], [max(abs(r["err"]), 1e-5) * 100 for r in rr], mk,
                             label={"held": "held: force", "free": "free heave: draft"}[kind])
                for r in rr:
                    ax[0].annotate(f"l0={r['sp']:g}", (r["wall"], max(abs(r["err"]), 1e-5) * 100), fontsize=8)
        ax[0].axhline(1.0, color="k", ls="--", lw=0.8, label="target 1 %")
        ax[0].xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax[0].set_xlabel("wall time [s]")
        ax[0].set_ylabel("|error| [%]")
        ax[0].legend()
        ax[0].set_title("Archimedes: error against run time")
        for r in rows:
            if r["kind"] == "held":
                ax[1].plot(r["t"], r["y"] / (c["m"] * G), lw=0.5, label=f"held l0={r['sp']:g}")
        ax[1].axhline(1.0, color="k", lw=0.8)
        ax[1].set_ylim(0, 2)
        ax[1].set_xlabel("t [s]")
        ax[1].set_ylabel("box_fz / (m g)")
        ax[1].legend(fontsize=8)
        A(figure(fig, "archimedes", "Archimedes"))

    A("## (a2) Heeling moment\n")
    A(f"The box of (a) held at {HEEL_DEG}° of heel about G (`-bodies_0_fix x,z,roll -bodies_0_heel {HEEL_DEG}`, 1 s): "
      "the time-mean moment `box_m` about G over t ≥ 0.4 s against the wall-sided restoring moment "
      "−m g sin θ (GM + BM tan²θ / 2) (exact while deck and keel stay dry and wet; GM = "
      f"{c['GM']:.4f} m, BM = {c['B'] ** 2 / (12 * c['d']):.4f} m). GM is a small difference of KB + BM and KG, so "
      "the moment is a demanding measure of the surface integral: a box whose keel corners carried one face "
      "each (the code before 2026-12-15) read it +22 % high at l0 = 0.01 m even with the exact pressure "
      "(tests/unit/test_geometry.c). Noise: step-to-step standard deviation in units of the reference.\n")
    A(M.md_table(["l0 [m]", "particles", "mean moment [N m/m]", "reference [N m/m]", "error", "± block SE", "noise",
                  "vertical force vs m g", "wall [s]", "status"],
                 [[f"{r['sp']:g}", r["n"], f"{r['val']:.4f}", f"{r['ref']:.4f}", f"{100 * r['err']:+.1f} %",
                   f"± {100 * r['se']:.1f} %", f"{r['noise']:.2f}", f"{100 * r['fz']:+.2f} %", f"{r['wall']:.0f}",
                   r["status"]] for r in hrows]) + "\n")
    if hrows:
        S.append("Heeling moment at " + f"{HEEL_DEG}°: " + ", ".join(f"{100 * r['err']:+.1f} % (± {100 * r['se']:.1f}) at l0 = {r['sp']:g} m" for r in hrows) + ".")

    # (b)
    A("## (b) Roll decay\n")
    A(f"`{ROLL}`: the same box released at 10° heel. Linear theory (formulas of "
      "`tests/data/reference/floating_box_hydrostatics.csv`): "
      f"GM = d/2 + B²/(12 d) − D/2 = {c['GM']:.4f} m, I_G = m (B² + D²)/12 = {c['IG']:.4f} kg m²/m, "
      f"dry period 2π √(I_G/(m g GM)) = {c['T_dry']:.3f} s. Estimate with added inertia: that of a flat plate of "
      f"breadth B rotating on a half-space, π ρ (B/2)⁴/16 = {c['A44']:.4f} kg m²/m, gives "
      f"{c['T_est']:.3f} s (a rough estimate: the box's draft and the free surface change the added inertia; "
      "a flat plate is the textbook deep-water limit). Period: twice the mean spacing of the zero crossings of "
      "`box_roll` over the first two cycles (all crossings: column 'T, all'); damping ratio ζ = δ/√(π² + δ²) from the mean half-cycle decrement δ = ln(|θ_n|/|θ_n+1|) of "
      "the first four successive extremes.\n")
    tab, rr = [], []
    for key, scene, out, opts in runs:
        if key.startswith("roll_") and res.get(key):
            a = roll_analysis(out)
            rr.append((key, opts, a))
            s = res[key]
            tab.append([f"{float(opts['spacing']):g}", s["particles"], f"{a['t'][-1]:g}", len(a["zc"]),
                        M.fmt(a["T"], ".3f"), M.fmt(a["T_all"], ".3f"), f"{100 * (a['T'] / c['T_est'] - 1):+.1f} %",
                        f"{100 * (a['T'] / c['T_dry'] - 1):+.1f} %",
                        " ".join(f"{x:.1f}" for x in a["amps"][:8]),
                        "yes" if a["amps"].size >= 5 and np.all(np.diff(a["amps"][:5]) < 0) else "**no**",
                        M.fmt(a["zeta"], ".3f"),
                        f"{s['wall_time_s']:.0f}", s["status"]])
    for key, opts, a in rr:
        S.append(f"Roll decay at l0 = {float(opts['spacing']):g} m: T = {M.fmt(a['T'], '.3f')} s over the first two "
                 f"cycles (linear estimate with added inertia {c['T_est']:.3f} s, dry {c['T_dry']:.3f} s), "
                 f"ζ = {M.fmt(a['zeta'], '.3f')}"
                 + ("" if a["amps"].size >= 5 and np.all(np.diff(a["amps"][:5]) < 0) else
                    " (the extremes do not decrease monotonically: the noisy pressure force drives the roll)") + ".")
    A(M.md_table(["l0 [m]", "particles", "t_end [s]", "zero crossings", "T [s]", "T, all [s]", "vs estimate",
                  "vs dry", "|extremes| [deg]", "monotonic decay (first 5)", "ζ", "wall [s]", "status"], tab) + "\n")
    if rr:
        fig, ax = plt.subplots(figsize=(8, 3.5))
        for key, opts, a in rr:
            ax.plot(a["t"], a["th"], lw=1, label=f"l0={float(opts['spacing']):g}, T={a['T']:.3f} s")
        tt = np.linspace(0, max(a["t"][-1] for _, _, a in rr), 400)
        ax.plot(tt, 10 * np.cos(2 * math.pi * tt / c["T_est"]), "k--", lw=0.7,
                label=f"undamped, estimate {c['T_est']:.3f} s")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("roll [deg]")
        ax.legend(fontsize=8)
        A(figure(fig, "roll_decay", "roll decay"))

    # (c)
    A("## (c) Wave maker and absorbers\n")
    i1, i2 = GAUGE_PAIR
    A(f"`{WAVE}` with overrides: the tank shortened to 3.2 m (paddle face at x = {X_PADDLE} m, fluid 0–{X_PADDLE} m, "
      f"depth h = {WAVE_DEPTH} m), piston driven for H = {WAVE_H} m through Biesel's transfer function (ramp: "
      + ", ".join(f"{r:g} s at T = {T:g} s" for T, r in WAVE_RAMP.items()) + f"), gauges at x = {', '.join(f'{x:g}' for x in GAUGES)} m. Absorber over 0–{ABSORBER_LEN} m: either "
      "the scene's damping zone (rate 10 1/s) or, with the damping rate set to 1e-9 1/s, a stair-like beach "
      f"of plain geometry (a polygon wall, five steps of {STAIR_X[0] - STAIR_X[1]:.3f} m rising "
      f"{', '.join(f'{z:g}' for z in STAIR_Z)} m, the last above the water). "
      f"Incident and reflected first-harmonic amplitudes from the gauges at x = {GAUGES[i1]:g} and {GAUGES[i2]:g} m "
      "(Goda & Suzuki 1976; the first-harmonic complex amplitude of each gauge from a Fourier sum over whole "
      "periods, k from linear dispersion at the nominal T). Window: from the time the wave reflected at the "
      "absorber's front (x = 1.41 m) is steady at the gauges (ramp + travel at the linear group velocity + T/2) "
      "to the end of the run (the long beach runs: their last periods). In this short tank no window holds the "
      "steady incident wave alone: the front of the reflected wave is back at the gauges before the incident "
      "wave is steady there. *4 stations*: the same two waves fitted to all four stations (least squares, "
      "Mansard & Funke 1980; *resid*: the misfit relative to the data). *Paddle's own*: the piston is a wall "
      "to the wave coming back from the absorber, and sends it back in phase; the incident wave is its own "
      "plus that, so its own is the incident less the reflected at its face, a_own = a_I e^{ikx_p} - "
      "a_R e^{-ikx_p} (linear, steady waves). That is the wave Biesel's transfer is about, as it arrives at "
      "the stations. The re-reflected wave is of first order in K_R: in a steady tank the incident height is "
      "the own one over |1 - K_R e^{i phi}|, between 1/(1 + K_R) and 1/(1 - K_R) times it (-23 to +43 % at "
      "K_R = 0.3), as the tank's length sets the phase phi. The estimate leaves out the height the waves lose "
      "on their way (delta = 0.08-0.10 1/m at 10 mm, docs/wave_resolution.md) from the stations to the face "
      "and back, 2 d with d = 0.5-1.4 m: it takes out too much of the reflected wave, by K_R (1 - e^{-2 delta d}) "
      "of the height (about 0.2 K_R at the pair), which raises or lowers the own wave with the phase. Time step: the scene's "
      "`signal_speed: 4` bounds it at courant l0 / 4 m/s = 0.5 ms (the relaxed source's water is compressible "
      "with a sound speed ~ l0/dt; the runs of session 2 at dt = 1 ms gave H_I -24 / -14 % at T = 1 s, "
      "docs/numerics.md).\n")
    def rng(hs):
        e = 100 * (np.array(hs) / WAVE_H - 1)
        return f"{np.mean(e):+.1f} % ({np.min(e):+.1f} to {np.max(e):+.1f})"

    tab, wv, longs = [], [], []
    for key, scene, out, opts in runs:
        if key.startswith("wave_") and res.get(key):
            T = float(opts["walls_1_period"])
            s = res[key]
            win = None
            if key.endswith("_long"):
                tend = float(M.read_series(out)["t"][-1])
                win = (tend - WAVE_LONG_PERIODS[T] * T, tend)
            for kind, kname in KINDS:
                a = wave_analysis(out, T, kind, win)
                if kind == "v" and win:
                    longs.append((T, out, tend, a))   # its last periods
                elif kind == "v":
                    wv.append((key, T, a, wave_analysis(out, T, "g")))
                tab.append([key.split("_")[2] + (", long" if win else ""), f"{T:g}", kname, f"{a['kh']:.3f}",
                            f"{a['kdx']:.2f}", s["particles"],
                            f"[{a['t0']:.2f}, {a['t1']:.2f}] ({a['n']} T)", f"{a['HI']:.4f}",
                            f"{100 * (a['HI'] / WAVE_H - 1):+.1f} %", f"{a['KR']:.3f}", height(a["Hown"]),
                            height(a["HIa"]), f"{a['KRa']:.3f}", height(a["Howna"]), f"{a['resid']:.3f}",
                            " / ".join(f"{h:.4f}" for h in a["Hg"]),
                            f"{s['wall_time_s']:.0f}", s["status"]])
    spacings = sorted({float(o["spacing"]) for k, _s, _out, o in runs if k.startswith("wave_")})
    A(f"Spacing: l0 = {', '.join(f'{sp:g}' for sp in spacings)} m; the pair's gauge spacing "
      f"{GAUGES[i2] - GAUGES[i1]:g} m.\n")
    A(M.md_table(["absorber", "T [s]", "gauge", "kh", "kΔx", "particles",
                  "window [s]", "pair: H_I [m]", "vs target", "pair: K_R", "pair: paddle's own H [m]",
                  "4 stations: H_I [m]", "4 stations: K_R", "4 stations: paddle's own H [m]", "resid",
                  "first-harmonic H at each station, x = " + " / ".join(f"{x:g}" for x in GAUGES) + " m",
                  "wall [s]", "status"], tab) + "\n")
    A(f"Two gauges at each station: the water column's volume under a triangular window of half-width "
      f"{VOL_WIDTH:g} m over the bed (`probes: width`; smooth in the particle positions; its first harmonic is "
      "divided by the window's gain sinc²(k w/2), "
      + ", ".join(f"{np.sinc(wavenumber(T, WAVE_DEPTH) * VOL_WIDTH / 2 / np.pi) ** 2:.3f} at T = {T:g} s" for T in sorted({T for _, T, _, _ in wv}))
      + ") and the highest fluid particle within l0/2 "
      "(spiky: a rough surface reads high). docs/wave_study.md compares them over spacings and numerics.\n")
    for key, T, a, g in wv:
        S.append(f"Wave maker, {key.split('_')[2]} absorber, T = {T:g} s (kh = {a['kh']:.2f}): incident H = "
                 f"{a['HI']:.4f} m ({100 * (a['HI'] / WAVE_H - 1):+.1f} % against {WAVE_H} m; goal 10 %), "
                 f"K_R = {a['KR']:.2f}, the paddle's own wave {100 * (a['Hown'] / WAVE_H - 1):+.1f} % "
                 f"(volume gauges; highest-particle gauges: {100 * (g['HI'] / WAVE_H - 1):+.1f} %, "
                 f"K_R = {g['KR']:.2f}, own {100 * (g['Hown'] / WAVE_H - 1):+.1f} %).")
    if longs:
        lt, curves = [], []
        for T, out, tend, last in longs:
            t0 = wave_window(T)[0]
            hs = []
            while t0 + 2 * T <= tend + 1e-9:   # successive windows of two periods
                a = wave_analysis(out, T, "v", (t0, t0 + 2 * T))
                hs.append((t0, a))
                t0 += 2 * T
            for t0, a in hs:
                lt.append([f"{T:g}", f"[{t0:.2f}, {t0 + 2 * T:.2f}]", height(a["HI"]), f"{a['KR']:.3f}", height(a["Hown"]),
                           height(a["HIa"]), f"{a['KRa']:.3f}", height(a["Howna"]), f"{a['resid']:.3f}"])
            curves.append((T, hs))
            a = last
            S.append(f"Beach tank over {tend:.0f} s, T = {T:g} s, the last {WAVE_LONG_PERIODS[T]} periods: incident "
                     f"H {100 * (a['HI'] / WAVE_H - 1):+.1f} % (pair; 4 stations {100 * (a['HIa'] / WAVE_H - 1):+.1f} %), "
                     f"K_R = {a['KR']:.2f}, the paddle's own wave {100 * (a['Hown'] / WAVE_H - 1):+.1f} % "
                     f"(4 stations {100 * (a['Howna'] / WAVE_H - 1):+.1f} %).")
        spread = "; ".join(
            f"T = {T:g} s: pair H_I {rng([a['HI'] for _, a in hs])}, own {rng([a['Hown'] for _, a in hs])}; 4 stations "
            f"H_I {rng([a['HIa'] for _, a in hs])}, own {rng([a['Howna'] for _, a in hs])}" for T, hs in curves)
        A(f"*The beach tank over a longer record* (`*_beach_long`, the same runs to {WAVE_LONG_END:g} s; volume "
          "gauges): two-period windows from the time the beach's reflection is steady at the pair. The incident "
          "wave the gauges see moves as the beach's reflection, and the piston's reflection of it, build up. "
          "The paddle's own wave takes out the re-reflection's bias, not the scatter: the round trip from the "
          "stations to the face and back takes one to two periods, so in these short windows the waves are not "
          "steady (K_R and the residual jump). Over the windows (mean, and range): " + spread + ".\n")
        A(M.md_table(["T [s]", "window [s]", "pair: H_I [m]", "pair: K_R", "pair: paddle's own H [m]",
                      "4 stations: H_I [m]", "4 stations: K_R", "4 stations: paddle's own H [m]", "resid"], lt) + "\n")
        fig, ax = plt.subplots(figsize=(7, 3.2))
        for (T, hs), c in zip(curves, ("C0", "C1")):
            tm = [t0 + T for t0, _ in hs]
            ax.plot(tm, [a["HIa"] for _, a in hs], "o--", color=c, label=f"T = {T:g} s: incident, 4 stations")
            ax.plot(tm, [a["Howna"] for _, a in hs], "s-", color=c, label=f"T = {T:g} s: the paddle's own")
        ax.axhline(WAVE_H, color="k", lw=0.6, ls=":")
        ax.set_xlabel("middle of the two-period window [s]")
        ax.set_ylabel("H [m]")
        ax.legend(fontsize=7)
        A(figure(fig, "beach_long", "the beach tank over a longer record"))
    loss = ""
    for key, T, a, g in wv:
        if key == "wave_T1_damping":
            loss = (f" (with the damping zone, volume gauges: {a['Hg'][-1]:.3f} m at {X_PADDLE - GAUGES[-1]:.1f} m "
                    f"from the paddle, {a['Hg'][0]:.3f} m at {X_PADDLE - GAUGES[0]:.1f} m; H/l0 = {WAVE_H / 0.01:g} "
                    "at this spacing)")
    A("The highest-particle signals are spiky at l0 = 0.01 m (see the plot); the first-harmonic fit filters the "
      "spikes. The per-station heights vary along the tank: the partial standing wave of the reflection, and "
      "at T = 1 s a loss of height away from the paddle" + loss + ".\n")
    A(f"Target H = {WAVE_H} m; the goal is within 10 %. "
      + " ".join(f"{key}: H_I {100 * (a['HI'] / WAVE_H - 1):+.1f} % with the volume gauges "
                 f"({within_goal(a['HI'])} 10 %), "
                 f"{100 * (g['HI'] / WAVE_H - 1):+.1f} % with the highest particle "
                 f"({within_goal(g['HI'])}), K_R = {a['KR']:.2f} / {g['KR']:.2f}; "
                 f"the paddle's own wave {100 * (a['Hown'] / WAVE_H - 1):+.1f} % "
                 f"({within_goal(a['Hown'])}) / "
                 f"{100 * (g['Hown'] / WAVE_H - 1):+.1f} %."
                 for key, T, a, g in wv) + "\n")
    if wv:
        fig, axs = plt.subplots(len(wv), 1, figsize=(10, 2.3 * len(wv)), sharex=False)
        axs = np.atleast_1d(axs)
        for ax, (key, T, a, g) in zip(axs, wv):
            for j in GAUGE_PAIR:
                ax.plot(g["t"], g["eta"][j], lw=0.5, alpha=0.5, label=f"highest particle, x={GAUGES[j]:g}")
                ax.plot(a["t"], a["eta"][j], lw=0.8, label=f"volume, x={GAUGES[j]:g}")
            ax.axvspan(a["t0"], a["t1"], color="0.9")
            ax.axhline(WAVE_H / 2, color="k", lw=0.5, ls="--")
            ax.axhline(-WAVE_H / 2, color="k", lw=0.5, ls="--")
            ax.set_ylabel("η [m]")
            ax.set_title(f"{key}: H_I = {a['HI']:.4f} m, K_R = {a['KR']:.3f} (volume gauges)", fontsize=9)
            ax.legend(fontsize=7, loc="upper left")
        axs[-1].set_xlabel("t [s]")
        A(figure(fig, "waves", "waves"))

    L[at_summary:at_summary] = ["## Summary\n", "\n".join(f"- {x}" for x in S) + "\n"]
    A("## Runs\n")
    A(M.plan_runs_table(runs, res) + "\n")
    missing = [key for key, scene, out, opts in runs if not res.get(key)]
    if missing:
        A("Planned in `scripts/validate_bodies.py` but not in this report (not run within this session's time "
          "budget, or not finished): " + ", ".join(f"`{k}`" for k in missing) + ".\n")
    A("Command lines: `command.txt` in each run directory under `" + os.path.relpath(args.workdir, M.ROOT) +
      "/` (the options are those in the plan of `scripts/validate_bodies.py`).\n")
    M.write_doc(os.path.join(DOCS, "bodies.md"), L)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    M.add_study_options(ap, os.path.join(M.ROOT, "out", "validate_bodies"))
    ap.add_argument("--only", default="", help="comma list of run-name prefixes to run (held,free,roll,wave)")
    ap.add_argument("--fine", action="store_true", help="also the free box at l0 = 0.0025")
    args = ap.parse_args()
    if args.quick and args.workdir == os.path.join(M.ROOT, "out", "validate_bodies"):
        args.workdir += "_quick"
    global DOCS
    if args.quick:
        DOCS = os.path.join(args.workdir, "docs")
    os.makedirs(os.path.join(DOCS, "img"), exist_ok=True)
    runs = plan(args)
    if args.only:
        pre = tuple(args.only.split(","))
        todo = [r for r in runs if r[0].startswith(pre)]
    else:
        todo = runs
    res = {}
    if not args.report_only:
        res.update(execute(args, todo))
    M.add_finished_runs(runs, res, lambda *r: command_text(args, *r))   # every finished run goes into the report
    report(args, runs, res)


if __name__ == "__main__":
    main()
