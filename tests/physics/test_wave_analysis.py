"""scripts/validate_bodies.py's wave analysis against a linear wave field in
closed form: a piston at x_p makes its own wave a_own, the absorber at x = 0
reflects the incident wave with r, and the piston, a wall to the returning
wave, sends it back in phase. In the steady state the incident wave is
a_own / (e^{ikx_p} - r e^{-ikx_p}): up to |r| above or below a_own. The
first harmonic, the two-gauge split (Goda & Suzuki), the four-station least
squares and the paddle's own wave must recover the field's amplitudes."""
import cmath, math, os, sys
import numpy as np
from mpsrun import ROOT, check

sys.path.insert(0, os.path.join(ROOT, "scripts"))
import validate_bodies as V  # noqa: E402

ok = True
T, h = 1.0, V.WAVE_DEPTH
k, w = V.wavenumber(T, h), 2 * math.pi / T
ok &= check(abs(w * w - 9.81 * k * math.tanh(k * h)) < 1e-9 * w * w, f"k = {k:.4f} 1/m solves the linear dispersion relation")
a_own = 0.02 * cmath.exp(0.7j)
x = np.array(V.GAUGES)
t = np.arange(0.0, 12.0, 0.002)
for r in (0.0, 0.3 * cmath.exp(1.1j), 0.3 * cmath.exp(-2.0j)):
    aI = a_own / (cmath.exp(1j * k * V.X_PADDLE) - r * cmath.exp(-1j * k * V.X_PADDLE))
    aR = r * aI
    fits = [V.first_harmonic(t, np.real((aI * np.exp(1j * k * xi) + aR * np.exp(-1j * k * xi)) * np.exp(1j * w * t)) + 0.001,
                             T, 4.0, 12.0) for xi in x]   # plus a mean level, which the harmonic ignores
    Z = np.array([z for z, _ in fits])
    ok &= check(all(n == 8 for _, n in fits), f"r = {r:.2f}: 8 whole periods in [4, 12] s")
    exact = aI * np.exp(1j * k * x) + aR * np.exp(-1j * k * x)
    ok &= check(np.max(np.abs(Z - exact)) < 1e-4 * abs(aI), f"r = {r:.2f}: first harmonics at the stations")
    pI, pR = V.goda_suzuki(Z[1], Z[2], x[1], x[2], k)
    bI, bR, res = V.incident_reflected(Z, x, k)
    for name, (cI, cR) in (("pair", (pI, pR)), ("4 stations", (bI, bR))):
        ok &= check(abs(cI - aI) < 1e-4 * abs(aI) and abs(cR - aR) < 1e-4 * abs(aI),
                    f"r = {r:.2f}, {name}: H_I {2 * abs(cI):.5f} against {2 * abs(aI):.5f} m, K_R {abs(cR) / abs(cI):.4f} against {abs(r):.4f}")
        own = V.paddle_own(cI, cR, k)
        ok &= check(abs(own - a_own) < 1e-4 * abs(a_own),
                    f"r = {r:.2f}, {name}: the paddle's own H {2 * abs(own):.5f} m against {2 * abs(a_own):.5f} m "
                    f"(the incident wave reads {100 * (abs(cI) / abs(a_own) - 1):+.1f} %)")
    ok &= check(res < 1e-4 * np.linalg.norm(Z), f"r = {r:.2f}: the two waves fit the four stations (residual {res:.1e})")
    # the piston's reflection enters with its sign: the other one misses a_own
    if abs(r) > 0:
        wrong = bI * np.exp(1j * k * V.X_PADDLE) + bR * np.exp(-1j * k * V.X_PADDLE)
        ok &= check(abs(abs(wrong) / abs(a_own) - 1) > 0.05, f"r = {r:.2f}: the other sign reads {100 * (abs(wrong) / abs(a_own) - 1):+.1f} %")
sys.exit(0 if ok else 1)
