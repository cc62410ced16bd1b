"""scripts/validate_bodies.py's wave analysis on linear wave fields in closed
form, built from the wall's condition, not from the analysis's formulas.

A wave travelling away from the piston (-x) has a horizontal velocity -G eta,
one travelling towards it +G eta (G > 0, the same at any depth). At the
piston's face x_p the water moves with the piston, U. Without a reflector that
makes the paddle's own wave; with an absorber that reflects r of the incident
wave, the same U makes another field, and the analysis must find in it the
same own wave. A motionless wall (U = 0) makes a standing wave with an
antinode at the wall, eta ~ cos k(x - x_p): no own wave at all. The analysis
reads series.csv as a run writes it, volume gauges' window gain included."""
import cmath, math, os, sys, tempfile
import numpy as np
from mpsrun import ROOT, check

sys.path.insert(0, os.path.join(ROOT, "scripts"))
import validate_bodies as V  # noqa: E402

ok = True
T, h = 1.0, V.WAVE_DEPTH
k, w = V.wavenumber(T, h), 2 * math.pi / T
ok &= check(abs(w * w - 9.81 * k * math.tanh(k * h)) < 1e-9 * w * w, f"k = {k:.4f} 1/m solves the linear dispersion relation")
G = w / math.tanh(k * h)           # surface velocity per unit height of a progressive wave
xp, x = V.X_PADDLE, np.array(V.GAUGES)
t = np.arange(0.0, 12.0, 0.002)


def field(U, r):
    """Incident and reflected complex amplitudes (eta = A_I e^{ikx} + A_R e^{-ikx}) with the water at the face
    moving with U and the absorber reflecting A_R = r A_I: G (A_R e^{-ikx_p} - A_I e^{ikx_p}) = U."""
    aI = U / (G * (r * cmath.exp(-1j * k * xp) - cmath.exp(1j * k * xp)))
    return aI, r * aI


def series(aI, aR, path):
    """series.csv at the stations: the highest-particle gauges g* see eta, the volume gauges v* eta times their
    window's gain, both about the still level."""
    gain = np.sinc(k * V.VOL_WIDTH / 2 / np.pi) ** 2
    eta = [np.real((aI * np.exp(1j * k * xi) + aR * np.exp(-1j * k * xi)) * np.exp(1j * w * t)) for xi in x]
    cols = {"t": t}
    for i, e in enumerate(eta):
        cols[f"g{i + 1}_eta"] = h + e
        cols[f"v{i + 1}_eta"] = h + gain * e
    os.makedirs(path, exist_ok=True)
    np.savetxt(os.path.join(path, "series.csv"), np.array(list(cols.values())).T, delimiter=",",
               header=",".join(cols), comments="")


U = 0.05 * cmath.exp(0.7j)
own = field(U, 0.0)[0] * cmath.exp(1j * k * xp)   # the paddle's own wave at its face, with nothing coming back
with tempfile.TemporaryDirectory() as tmp:
    for r in (0.0, 0.3 * cmath.exp(1.1j), 0.3 * cmath.exp(-2.0j), 0.5):
        aI, aR = field(U, r)
        series(aI, aR, os.path.join(tmp, "run"))
        for kind in ("v", "g"):
            a = V.wave_analysis(os.path.join(tmp, "run"), T, kind)
            tag = f"r = {r:.2f}, {'volume' if kind == 'v' else 'highest-particle'} gauges"
            ok &= check(a["n"] >= 3, f"{tag}: {a['n']} whole periods in the window [{a['t0']:.2f}, {a['t1']:.2f}] s")
            for name, HI, KR, Hown in (("pair", a["HI"], a["KR"], a["Hown"]), ("4 stations", a["HIa"], a["KRa"], a["Howna"])):
                ok &= check(abs(HI - 2 * abs(aI)) < 1e-4 * abs(own) and abs(KR - abs(r)) < 1e-4,
                            f"{tag}, {name}: H_I {HI:.5f} against {2 * abs(aI):.5f} m, K_R {KR:.4f} against {abs(r):.4f}")
                ok &= check(abs(Hown - 2 * abs(own)) < 1e-4 * abs(own),
                            f"{tag}, {name}: the paddle's own H {Hown:.5f} m against {2 * abs(own):.5f} m "
                            f"(the incident wave reads {100 * (abs(aI) / abs(own) - 1):+.1f} %)")
            ok &= check(a["resid"] < 1e-4, f"{tag}: the two waves fit the four stations (residual {a['resid']:.1e})")
        # the incident wave alone is off by as much as the steady tank's 1/|1 - K_R e^{i phi}| says
        if abs(r) > 0:
            ok &= check(abs(abs(aI) / abs(own) - 1) > 0.05, f"r = {r:.2f}: the incident wave is not the paddle's own")
    for a0 in (0.01, 0.02j):   # a motionless wall: a standing wave with an antinode there
        aI, aR = a0 / 2 * cmath.exp(-1j * k * xp), a0 / 2 * cmath.exp(1j * k * xp)
        series(aI, aR, os.path.join(tmp, "wall"))
        a = V.wave_analysis(os.path.join(tmp, "wall"), T, "v")
        ok &= check(a["Hown"] < 1e-4 * abs(a0) and a["Howna"] < 1e-4 * abs(a0) and abs(a["KR"] - 1) < 1e-4,
                    f"standing wave at a fixed wall (antinode there), a = {a0}: K_R {a['KR']:.4f}, own H {a['Hown']:.1e} m")
sys.exit(0 if ok else 1)
