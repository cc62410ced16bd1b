"""scripts/naito_hydrostatics.py, which chose the damaged Naito hull, against
closed forms: the upright GM of a box, the wall-sided righting arm at 10 deg,
the polar moment of a square; a flooded compartment on the centreline keeps
the hull upright, and the reported flooded equilibria have no moment left.
The intact round-bilge hull: without bilges it is the box, its area is the
arcs' within the chords' error, its GM is the upright slope of the righting
arm, and the scenes of Cases A, C, D and the decay carry its outline and mass.
The roll period at a finite amplitude: the linear one at 1 deg, the wall-sided
box's (integrated here) at 25 deg."""
import math, os, re, sys
from mpsrun import ROOT, check

sys.path.insert(0, os.path.join(ROOT, "scripts"))
import naito_hydrostatics as NH  # noqa: E402

ok = True
hull = NH.box(0.66, 0.15, 0.81, 0.25)
B, m, d = 0.15, 7.5, 0.05                              # draft m / (rho B)
for kg in (0.05, 0.03):
    g = (0.735, 0.15 + kg)
    gm = d / 2 + B * B / (12 * d) - kg
    eq = [e for e in NH.equilibria(hull, [], m, g) if abs(e[0]) < 1]
    ok &= check(len(eq) == 1 and abs(eq[0][1] / gm - 1) < 0.01, f"KG {kg}: upright GM {eq[0][1]:.5f} m against {gm:.5f} m")
    phi = math.radians(10)                              # wall-sided: GZ = sin(phi) (GM + BM/2 tan^2 phi)
    gz = math.sin(phi) * (gm + B * B / (24 * d) * math.tan(phi) ** 2)
    arm, _ = NH.heeling_arm(hull, [], m, g, phi)
    ok &= check(abs(-arm / gz - 1) < 0.005, f"KG {kg}: righting arm at 10 deg {-arm:.6f} m against wall-sided {gz:.6f} m")

ok &= check(abs(NH.polar_moment(NH.box(0, 0, 1, 1), (0.5, 0.5)) - 1 / 6) < 1e-12, "polar moment of a unit square")

centred = NH.box(0.70, 0.16, 0.77, 0.18)               # below the water, on the centreline
eq = NH.equilibria(hull, [centred], m, (0.735, 0.20))
ok &= check(any(abs(e[0]) < 0.5 for e in eq), "a centred flooded compartment keeps the hull upright")

for case in "BE":
    comp = NH.shape(NH.COMPARTMENT)
    for phi, slope, level in NH.flooded(case):
        arm, _ = NH.heeling_arm(hull, [comp], NH.MASS, NH.COG[case], math.radians(phi))
        ok &= check(abs(arm) < 1e-4 and slope > 0, f"Case {case}: flooded equilibrium {phi:+.1f} deg, arm {arm:+.1e} m, slope {slope:.4f} m")

# --search's family holds the scenes' compartment, and a narrower span finds the same upright equilibrium
ok &= check(NH.trunk_compartment(0.185, 0.02, 0, 0.24) == NH.shape(NH.COMPARTMENT), "the scenes' compartment is in --search's family")
sym = NH.trunk_compartment(0.185, 0.02, 0.02, 0.24)    # a left trunk like the right one: symmetric, upright
eq = [e for e in NH.equilibria(hull, [sym], m, NH.COG["E"], step_deg=0.5, span_deg=90) if abs(e[0]) < 60]
ok &= check(len(eq) == 1 and abs(eq[0][0]) < 0.5, f"two equal trunks keep the flooded hull upright ({eq[0][0]:+.2f} deg)")

sq = NH.intact_hydrostatics(hull=NH.round_bilge_hull(r=0))
ok &= check(abs(sq["mass"] - m) < 1e-9 and abs(sq["gm"] - (d / 2 + B * B / (12 * d) - 0.05)) < 1e-9,
            f"no bilges: mass {sq['mass']:.4f} kg/m, GM {sq['gm']:.5f} m (the box)")
rb = NH.round_bilge_hull()
r, n = NH.BILGE_R, NH.BILGE_SEGMENTS
chords = 2 * (r * r / 2 * (math.pi / 2 - n * math.sin(math.pi / (2 * n))))   # the two arcs' segments outside the chords
area = B * 0.1 - (4 - math.pi) / 2 * r * r - chords
ok &= check(abs(NH.area_centroid(rb)[0] / area - 1) < 1e-5, f"round-bilge section area {NH.area_centroid(rb)[0]:.6e} m^2 against {area:.6e}")
h = NH.intact_hydrostatics()
eq = [e for e in NH.equilibria(rb, [], h["mass"], (0.735, 0.15 + h["kg"])) if abs(e[0]) < 1]
ok &= check(len(eq) == 1 and abs(eq[0][1] / h["gm"] - 1) < 0.01, f"round bilges: upright slope {eq[0][1]:.5f} m against GM {h['gm']:.5f} m")
for name, x0 in (("caseA", 0.66), ("caseC", 0.66), ("caseD", 0.66), ("roll_decay", 0.725)):
    text = open(os.path.join(ROOT, "input", f"naito2002_{name}.yaml")).read().split("\nbodies:")[1]
    v = [float(x) for x in re.findall(r"[-0-9.]+", re.search(r"^    vertices: (.*)$", text, re.M).group(1))]
    want = [c for p in NH.round_bilge_hull(x0, 0.15, x0 + 0.15, 0.25) for c in p]
    mass = float(re.search(r"^    mass: (.*)$", text, re.M).group(1))
    inertia = float(re.search(r"^    inertia: (.*)$", text, re.M).group(1))
    ok &= check(v == want and abs(mass - h["mass"]) < 1e-4 and abs(inertia - h["inertia"]) < 1e-6,
                f"input/naito2002_{name}.yaml: the round-bilge hull, mass {mass}, inertia {inertia}")

# amplitude_period (scripts/roll_response's decays): at 1 deg the linear period with GM the upright slope;
# for the box hull (wall-sided up to 33.7 deg, where the deck edge meets the water) at 25 deg the period of
# the wall-sided oscillator integrated here by RK4, its first return to rest after half a period
I = 0.02
t_lin = NH.roll_period(I, 0.0, h["mass"], h["gm"])
t_1 = NH.amplitude_period(rb, h["mass"], (0.735, 0.15 + h["kg"]), I, 1.0)
ok &= check(abs(t_1 / t_lin - 1) < 0.003, f"round bilges at 1 deg: period {t_1:.4f} s against the linear {t_lin:.4f} s")
g, kg = (0.735, 0.20), 0.05
gm = d / 2 + B * B / (12 * d) - kg


def accel(th):   # I th'' = -m g sin th (GM + BM tan^2 th / 2)
    return -m * 9.81 * math.sin(th) * (gm + B * B / (24 * d) * math.tan(th) ** 2) / I


th, om, t, dt = math.radians(25), 0.0, 0.0, 1e-5
t_rk = float("nan")   # stays so if no return to rest within 2 s
while t < 2.0:
    k1 = (om, accel(th))
    k2 = (om + dt / 2 * k1[1], accel(th + dt / 2 * k1[0]))
    k3 = (om + dt / 2 * k2[1], accel(th + dt / 2 * k2[0]))
    k4 = (om + dt * k3[1], accel(th + dt * k3[0]))
    om_new = om + dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
    th += dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
    t += dt
    if om < 0 <= om_new:   # at rest on the far side: half a period
        t_rk = 2 * (t - dt * om_new / (om_new - om))
        break
    om = om_new
t_box = NH.amplitude_period(hull, m, g, I, 25.0)
# the round-bilge hull, past its bilge's emergence and the deck edge's immersion (about 34 deg): the period
# roll_response compares its decays with still falls with the amplitude, as the wall-sided arm's does
t_rb = [NH.amplitude_period(rb, h["mass"], (0.735, 0.15 + h["kg"]), I, a) for a in (10, 30, 40)]
ok &= check(t_rb[0] > t_rb[1] > t_rb[2], "round bilges: period at 10, 30, 40 deg " + ", ".join(f"{x:.4f}" for x in t_rb) + " s")
ok &= check(abs(t_box / t_rk - 1) < 0.003 and t_rk < NH.roll_period(I, 0.0, m, gm),
            f"box at 25 deg: period {t_box:.4f} s against the wall-sided oscillator's {t_rk:.4f} s "
            f"(linear {NH.roll_period(I, 0.0, m, gm):.4f} s: it stiffens)")
sys.exit(0 if ok else 1)
