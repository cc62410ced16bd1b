#!/usr/bin/env python3
"""The stress suite (issue 4): stiff and extreme cases from input/stress/,
each with its pass criterion (written at the top of its scene file and
checked here), and the stability map: which cases pass at which Courant
number, resolution and body density, and what the stabilised coupling buys.

Every case must either pass -- no NaN or Inf, no particle lost, leaked or
duplicated (global count and ids exact), energy only dissipated where no
work is done on the water, the run finishes -- or stop itself with a clear
diagnosis (status and cause in summary.json, non-zero exit, a last
snapshot). --quick runs a small subset at coarse resolution (ctest);
without it the full suite runs and DOCS/stress.md is written."""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpslib as M  # noqa: E402

G = 9.81
RHO = 1000.0


def scene(name):
    return os.path.join("input", "stress", name + ".yaml")


# ------------------------------------------------------------------ checks
def integrity(out, s):
    """The checks every case shares; returns a list of failures."""
    bad = []
    if s.get("particles_final") != s.get("particles"):
        bad.append(f"particle count {s.get('particles')} -> {s.get('particles_final')}")
    if s.get("particles_lost", 0):
        bad.append(f"{s['particles_lost']} particles lost")
    snaps = M.snapshots(out)
    if not snaps:
        return bad + ["no snapshot"]
    d = M.read_snapshot(snaps[-1], ("position", "kind", "id", "velocity", "pressure"))
    ids = np.sort(d["id"].astype(np.int64))
    if ids.size != s.get("particles") or not np.array_equal(ids, np.arange(ids.size)):
        bad.append(f"ids of the last snapshot are not exactly 0..{s.get('particles', 0) - 1} ({ids.size} ids)")
    for k in ("position", "velocity", "pressure"):
        if not np.all(np.isfinite(d[k])):
            bad.append(f"NaN or Inf in {k}")
    return bad


def energy_rise(out, ser):
    """Largest rise of the fluid's mechanical energy above its initial value,
    as a fraction of the energy available (E0 minus the water spread flat)."""
    opts = M.read_options(out)
    lo, hi = M.option_vec(opts, "walls_0_min"), M.option_vec(opts, "walls_0_max")
    l0 = float(opts["spacing"])
    d = M.read_snapshot(M.snapshots(out)[0], ("kind",))
    area = float(np.sum(d["kind"] == 0)) * l0 * l0
    e_rest = RHO * G * area * area / (hi[0] - lo[0]) / 2
    E = ser["fluid_energy"]
    avail = E[0] - e_rest
    return float(np.max(E - E[0]) / avail), float((E[0] - E[-1]) / avail)


def front_rms(ser, ref_ser, L=0.146):
    T = lambda t: t * np.sqrt(2 * G / L)  # noqa: E731
    a, b = ser["front_x"] / L, ref_ser["front_x"] / L
    ok = np.isfinite(a)
    t = ser["t"][ok]
    t = t[(t > 0) & (t <= min(ser["t"][-1], ref_ser["t"][-1]))]
    if not t.size:
        return np.nan
    za = np.interp(T(t), T(ser["t"][ok]), a[ok])
    okb = np.isfinite(b)
    zb = np.interp(T(t), T(ref_ser["t"][okb]), b[okb])
    return float(np.sqrt(np.mean((za - zb) ** 2)))


# ------------------------------------------------------------------ cases
# --numerics corrected: every case with the pressure numerics for water at rest (docs/pressure_bias.md)
NUMERICS = {"standard": {}, "corrected": M.AT_REST}


class Case:
    def __init__(self, args, name, scene_name, opts, ranks=None):
        self.args, self.name, self.scene = args, name, scene(scene_name)
        self.opts, self.ranks = dict(opts, **NUMERICS[args.numerics], **args.extra), ranks or args.ranks
        self.out = os.path.join(args.workdir, name)
        self.fail, self.notes = [], []

    def run(self):
        self.s = M.run_mps(self.scene, self.out, self.ranks, self.opts, reuse=self.args.reuse, reuse_stopped=True,
                           logfile=self.out + ".log")
        self.ser = M.read_series(self.out)
        self.status = self.s["status"]
        self.fail += integrity(self.out, self.s)
        return self

    def need_ok(self):
        if self.status != "ok":
            self.fail.append(f"status {self.status}: {self.s.get('message', '')}")

    def energy(self, tol=0.01):
        rise, lost = energy_rise(self.out, self.ser)
        self.notes.append(f"energy rise {rise:.4f}, lost {lost:.3f} of the available")
        if rise > tol:
            self.fail.append(f"energy rose by {rise:.3f} of the available (> {tol})")
        return rise, lost

    @property
    def passed(self):
        return not self.fail


RELAX_DT = 1e-3   # the second map's source_relaxation_dt [s], the Naito scenes' value


def case_courant(args, C, spacing, ref=None, relax_dt=None):
    """relax_dt: the source's relaxation per unit time (source_relaxation_dt), not per step."""
    c = Case(args, f"courant_{C:g}_{spacing:g}" + (f"_rdt{relax_dt:g}" if relax_dt else ""), "courant_dam_break_2d",
             {"courant": C, "spacing": spacing, **args.short("end_time", 0.6),
              **({"source_relaxation_dt": relax_dt} if relax_dt else {})}).run()
    c.need_ok()
    c.energy()
    if ref is not None and c.status == "ok":
        e = front_rms(c.ser, ref.ser)
        c.notes.append(f"front RMS {e:.3f} against C = {args.courants[0]:g}")
        if not e <= 0.1:
            c.fail.append(f"front RMS {e:.3f} > 0.1 against the smallest Courant number")
    c.notes.append(f"{c.s['steps']} steps, {c.s['wall_time_s']:.1f} s")
    return c


def case_impact(args):
    c = Case(args, "impact", "impact_2d", {"spacing": args.sp(0.008)}).run()
    c.need_ok()
    c.energy()
    t = c.ser["t"]
    p = c.ser["wall_p"] / (RHO * G * 0.584)
    ps = M.moving_average(t, p, 0.002)
    k = int(np.argmax(ps))
    c.notes.append(f"peak wall pressure (2 ms average) {ps[k]:.2f} rho g H at t = {t[k]:.3f} s; raw peak {p.max():.2f}")
    if not 0.5 <= ps[k] <= 20:
        c.fail.append(f"peak wall pressure {ps[k]:.2f} rho g H outside [0.5, 20]")
    return c


def case_leak(args):
    """With one wall layer at l0 = 16 mm the impact drives water through the
    far wall: the run must stop itself and say so."""
    c = Case(args, "impact_leak", "impact_2d", {"spacing": 0.016, "walls_0_wall_layers": 1, "end_time": 0.4}).run()
    c.fail = [f for f in c.fail if "NaN" in f or "ids" in f]  # a stop is expected; the state must stay sound
    if not (c.status == "blowup" and "went through wall" in c.s.get("message", "")):
        c.fail.append(f"expected a stop with the leak diagnosis, got status {c.status}: {c.s.get('message', '')}")
    c.notes.append(f"stopped: {c.s.get('message', '')}")
    if not M.snapshots(c.out):
        c.fail.append("no last snapshot")
    return c


def settle(c, z_target, tol, t_from):
    t = c.ser["t"]
    m = t >= t_from
    z = c.ser["box_z"][m]
    roll = c.ser["box_roll"][m]
    c.notes.append(f"z {z.mean():.4f} (target {z_target:.4f}), roll {np.abs(roll).max():.2f} deg after {t_from:g} s")
    if c.status == "ok":
        if not abs(z.mean() - z_target) <= tol:
            c.fail.append(f"box settles at z = {z.mean():.4f}, not within {tol:.4f} of {z_target:.4f}")
        if not np.abs(roll).max() < 10:
            c.fail.append(f"box rolls to {np.abs(roll).max():.1f} deg")


def contact_share(c, t_from):
    """Note what holds a box on the bed up, in units of its weight in water: the contact, and the fluid's force
    beyond the box's buoyancy (a film of water under it)."""
    m = c.ser["t"] >= t_from
    vol = 0.1 * 0.05   # both boxes are 0.1 x 0.05 m
    wet = (float(M.read_options(c.out)["bodies_0_density"]) - RHO) * G * vol
    c.notes.append(f"of its weight in water, the contact carries {c.ser['box_contact_fz'][m].mean() / wet:.2f} and "
                   f"the fluid beyond buoyancy {(c.ser['box_fz'][m].mean() - RHO * G * vol) / wet:.2f}")


def case_light(args, density=150, added=4.0, spacing=None, tag=""):
    sp = spacing or 0.01  # the box is 10 x 5 particles; coarser would not float right
    mass = density * 0.1 * 0.05
    c = Case(args, f"light_{density:g}_{added:g}_{sp:g}{tag}", "light_body_2d",
             {"spacing": sp, "bodies_0_density": density, "bodies_0_added_mass": added,
              **args.short("end_time", 1.5)}).run()
    c.need_ok()
    draft = mass / (RHO * 0.1)
    z_rest = 0.2 + 0.025 - draft if density < RHO else 0.025  # afloat, or on the bed (contact)
    settle(c, z_rest, 0.5 * sp, 0.6 * c.ser["t"][-1])
    if density > RHO and c.status == "ok":
        contact_share(c, 0.6 * c.ser["t"][-1])
    return c


def case_heavy(args):
    sp = args.sp(0.01)
    c = Case(args, "heavy", "heavy_body_2d", {"spacing": sp}).run()
    c.need_ok()
    t = c.ser["t"]
    z = c.ser["box_z"]
    v = np.abs(np.diff(z)) / np.maximum(np.diff(t), 1e-12)
    bottom = z[-1] - 0.025
    c.notes.append(f"bottom {bottom / sp:.2f} l0 above the bed, |w| {v[-20:].mean():.4f} m/s, roll {c.ser['box_roll'][-1]:.2f} deg at the end")
    if not bottom <= 0.5 * sp:
        c.fail.append(f"box bottom {bottom / sp:.2f} l0 above the bed (> 0.5)")
    if not v[-20:].mean() < 0.01:
        c.fail.append("box still moving at the end")
    if not abs(c.ser["box_roll"][-1]) < 5:
        c.fail.append(f"box not upright ({c.ser['box_roll'][-1]:.1f} deg)")
    contact_share(c, 0.6 * t[-1])
    return c


def case_capsize(args):
    c = Case(args, "capsize", "capsize_2d", {"spacing": args.sp(0.01)}).run()
    c.need_ok()
    r = c.ser["hull_roll"]
    jump = float(np.max(np.abs(np.diff(r)))) if r.size > 1 else 0.0
    c.notes.append(f"roll reaches {np.abs(r).max():.1f} deg, ends at {r[-1]:.1f} deg; largest step {jump:.2f} deg")
    if not np.abs(r).max() > 150:
        c.fail.append(f"the hull did not capsize (max roll {np.abs(r).max():.1f} deg)")
    if jump > 10:
        c.fail.append(f"roll jumps by {jump:.1f} deg between rows")
    return c


def case_flooding(args):
    sp = args.sp(0.01)
    c = Case(args, "flooding", "flooding_2d", {"spacing": sp}).run()
    c.need_ok()
    bottom = c.ser["hull_z"][-1] - 0.05
    c.notes.append(f"hull bottom {bottom:.4f} m above the bed at the end (starts at 0.225)")
    if not bottom <= sp:
        c.fail.append(f"the hull did not sink to the bottom (bottom at {bottom:.3f} m)")
    return c


def case_thin_wall(args):
    sp = args.sp(0.01)
    c = Case(args, "thin_wall", "thin_wall_2d", {"spacing": sp,
             "walls_1_max": f"{0.70 + 2 * sp:g},0.95"}).run()
    c.need_ok()
    c.energy()
    behind = 0
    for path in M.snapshots(c.out):
        d = M.read_snapshot(path, ("position", "kind"))
        behind = max(behind, int(np.sum((d["kind"] == 0) & (d["position"][:, 0] > 0.70 + 2 * sp))))
    c.notes.append(f"{behind} fluid particles behind the wall at worst")
    if behind:
        c.fail.append(f"{behind} fluid particles leaked through the thin wall")
    return c


def case_fragmentation(args):
    c = Case(args, "fragmentation", "fragmentation_2d", {"spacing": args.sp(0.01), **args.short("end_time", 0.8)}, ranks=4).run()
    c.need_ok()
    c.energy()
    empty = 0
    for path in M.snapshots(c.out):
        d = M.read_snapshot(path, ("kind", "rank"))
        empty = max(empty, 4 - len(set(d["rank"][d["kind"] == 0].tolist())))
    c.notes.append(f"up to {empty} of 4 ranks owned no fluid particle")
    return c


# ------------------------------------------------------------------ report
def row(c, what):
    return [f"`{c.name}`", what, c.status, "pass" if c.passed else "**FAIL**: " + "; ".join(c.fail),
            "; ".join(c.notes), f"{c.s['wall_time_s']:.1f}"]


def cause(c):
    """A word for why a mapped run failed."""
    m = c.s.get("message", "")
    for key, word in (("went through wall", "leak, step %d" % c.s["steps"]), ("maximum speed", "speed, step %d" % c.s["steps"]),
                      ("number density", "clustering, step %d" % c.s["steps"]), ("closer than", "collapse"), ("left the domain", "left domain")):
        if key in m:
            return word
    return "; ".join(f.split(" (")[0] for f in c.fail)[:60]


def report(args, cases, cmap, lmap):
    mach = M.machine()
    lines = ["# Stress suite and stability map", "",
             "Written by `scripts/stress` from the runs it made; do not edit by hand.",
             f"Machine: {mach['cpu']}, {mach['nproc']} cores; {args.ranks} ranks (fragmentation: 4, oversubscribed);"
             f" {mach['date']}; solver `{mach['git']}`. " + M.revisions_note([c.s for c, _ in cases]), "",
             "Every case also checks: no NaN or Inf in the last snapshot, the global particle count unchanged,"
             " the ids of the last snapshot exactly 0..N-1 (nothing lost or duplicated). Pass criteria are at the"
             " top of each scene file in `input/stress/`.", "",
             M.md_table(["run", "case", "status", "verdict", "measured", "wall s"], [row(c, w) for c, w in cases]), "",
             "## Stability map", "",
             "Dam break (`courant_dam_break_2d`, dt_max large: dt from the Courant number, u_max dt <= C l0 and"
             " dt <= C sqrt(l0/g)): pass (P) or fail (F, with why)"
             " by Courant number and resolution.", ""]
    heads = ["source relaxation", "l0 [mm]"] + [f"C = {C:g}" for C in args.courants]
    rows = []
    for rdt in (None, RELAX_DT):
        for sp in args.map_spacings:
            r = ["per step (the scenes')" if rdt is None else f"per unit time, source_relaxation_dt {rdt * 1e3:g} ms",
                 f"{sp * 1e3:g}"]
            for C in args.courants:
                c = cmap[(C, sp, rdt)]
                r.append("P" if c.passed else "F (" + cause(c) + ")")
            rows.append(r)
    lines += [M.md_table(heads, rows), "",
              "Per step, the source relaxes the number-density error by the same factor (0.2) whatever the step, so "
              "its pressure grows as 1/dt^2 for a given error; with source_relaxation_dt the factor shrinks with the "
              "step below it (docs/numerics.md).", "",
              "Light and heavy boxes (`light_body_2d` with bodies_0_density changed; 0.1 x 0.05 m released 2 cm"
              " below the floating position at l0 = 10 mm): plain explicit coupling (added mass 0) against the"
              " stabilised coupling with an artificial added mass of 4 kg/m (about the heave added mass).", ""]
    heads = ["density [kg/m^3]", "mass / artificial added mass", "plain", "stabilised"]
    rows = []
    for dens in args.densities:
        r = [f"{dens:g}", f"{dens * 0.005 / 4.0:.2f}"]
        for added in (0.0, 4.0):
            c = lmap[(dens, added)]
            r.append(("P" if c.passed else "F (" + c.status + ")") + f": {c.notes[0] if c.notes else ''}")
        rows.append(r)
    lines += [M.md_table(heads, rows), ""]
    concl = os.path.join(args.docs, "stress_conclusion.md")
    if os.path.exists(concl):
        with open(concl) as f:
            lines += f.read().splitlines()
    path = os.path.join(args.docs, "stress.md")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    M.log(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="the ctest subset at coarse resolution")
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--workdir", default=os.path.join(M.ROOT, "out", "stress"))
    ap.add_argument("--docs", default=os.path.join(M.ROOT, "docs"))
    ap.add_argument("--reuse", action="store_true")
    ap.add_argument("--numerics", choices=sorted(NUMERICS), default="standard",
                    help="standard MPS (the scenes' own) or the corrected gradient with the hydrostatic surface value")
    args = ap.parse_args()
    args.extra = {}  # scene keys every case gets (scripts/collision_study sets some)
    q = args.quick
    args.sp = (lambda full: 2 * full) if q else (lambda full: full)
    args.short = (lambda key, full: {key: full / 2}) if q else (lambda key, full: {})
    args.courants = [0.1, 0.2, 0.4] if q else [0.1, 0.2, 0.3, 0.5, 0.7, 1.0]
    args.map_spacings = [0.016] if q else [0.016, 0.008, 0.004]
    args.densities = [300] if q else [100, 150, 300, 2500]

    cases = []
    cmap = {}
    for rdt in (None,) if q else (None, RELAX_DT):
        for sp in args.map_spacings:
            ref = None
            for C in args.courants:
                c = case_courant(args, C, sp, ref, rdt)
                ref = ref or c
                cmap[(C, sp, rdt)] = c
                cases.append((c, f"(a) Courant {C:g}, l0 {sp * 1e3:g} mm" +
                              (f", source_relaxation_dt {rdt * 1e3:g} ms" if rdt else "")))
    lmap = {}
    for dens in args.densities:
        for added in ((0.0,) if q else (0.0, 4.0)):
            lmap[(dens, added)] = case_light(args, dens, added)
            cases.append((lmap[(dens, added)], f"(c) body density {dens:g}, added mass {added:g} kg/m"))
    cases.append((case_impact(args), "(b) violent impact"))
    cases.append((case_leak(args), "(b) violent impact, one wall layer: the leak is diagnosed"))
    if not q:
        cases.append((case_heavy(args), "(d) heavy body comes to rest on the bottom"))
        cases.append((case_flooding(args), "(f) flooding until the hull sinks"))
    cases.append((case_capsize(args), "(e) capsizing past 150 deg"))
    cases.append((case_thin_wall(args), "(g) thin wall hit at speed"))
    cases.append((case_fragmentation(args), "(h) fragmentation, ranks without fluid"))

    # what must hold: the cases that must pass (the Courant sweep and the
    # plain light-body runs may fail, by stopping themselves with a diagnosis)
    # what must pass: everything but the sweeps that map the limits -- the
    # Courant sweep, the stabilised coupling, and the light bodies whose draft
    # is under a spacing at l0 = 10 mm (densities below 300) -- whose runs may
    # fail a criterion or stop themselves with a diagnosis
    def mapped(c):
        if c.name.startswith("courant_"):
            return True
        if c.name.startswith("light_"):
            dens, added = (float(x) for x in c.name.split("_")[1:3])
            return added > 0 or dens < 300
        return False
    must = [c for c, w in cases if not mapped(c)]
    diagnosed = [c for c, w in cases if c not in must and not c.passed]
    for c in diagnosed:  # a failing run must have stopped itself with a diagnosis, never finished as garbage
        if c.status == "ok" and any(("NaN" in f or "ids" in f or "count" in f) for f in c.fail):
            c.fail.append("finished with a broken state instead of stopping")
            must.append(c)
    for c, w in cases:
        M.log(f"{c.name:28s} {c.status:12s} {'pass' if c.passed else 'FAIL ' + '; '.join(c.fail)} | {'; '.join(c.notes)}")
    if not q:
        report(args, cases, cmap, lmap)
    bad = [c for c in must if not c.passed]
    if bad:
        print("stress: FAILED: " + ", ".join(c.name for c in bad))
        return 1
    # the diagnosis cases: a run that stopped must say why and leave a snapshot
    for c in diagnosed:
        if c.status != "ok" and not c.s.get("message"):
            print(f"stress: {c.name} stopped without a diagnosis")
            return 1
    print(f"stress: {len(must)} cases passed; {len(diagnosed)} runs beyond the stable range stopped with a diagnosis or failed a criterion")
    return 0


if __name__ == "__main__":
    sys.exit(main())
