#!/usr/bin/env python3
"""Hydrostatics of the reconstructed Naito & Sueyoshi (2002) hulls: righting
arm GZ against heel, intact (compartment dry) and with the damaged compartment
open to the sea (lost buoyancy: the compartment's water level is the sea's),
and the equilibria they give. Used to choose the damaged hull of Cases B and E
(docs/naito2002_reconstruction.md); prints a table, writes nothing.

Heel phi > 0 turns the hull counter-clockwise (the solver's roll sign: the
right side, where the opening is, rises)."""
import argparse
import itertools
import math
import sys

import numpy as np

RHO = 1000.0


def area_centroid(poly):
    """Signed area and centroid of a simple polygon [(x, z), ...]."""
    a = cx = cz = 0.0
    for (x0, z0), (x1, z1) in zip(poly, poly[1:] + poly[:1]):
        c = x0 * z1 - x1 * z0
        a += c
        cx += (x0 + x1) * c
        cz += (z0 + z1) * c
    a *= 0.5
    return (a, cx / (6 * a), cz / (6 * a)) if abs(a) > 1e-15 else (0.0, 0.0, 0.0)


def polar_moment(poly, g):
    """Polar second moment of area of a polygon about the point g [m^4]."""
    p = [(x - g[0], z - g[1]) for x, z in poly]
    j = 0.0
    for (x0, z0), (x1, z1) in zip(p, p[1:] + p[:1]):
        c = x0 * z1 - x1 * z0
        j += c * (x0 * x0 + x0 * x1 + x1 * x1 + z0 * z0 + z0 * z1 + z1 * z1)
    return abs(j) / 12


def below(poly, level):
    """The part of a polygon below z = level (Sutherland-Hodgman, one half-plane)."""
    out = []
    for (x0, z0), (x1, z1) in zip(poly, poly[1:] + poly[:1]):
        in0, in1 = z0 <= level, z1 <= level
        if in0:
            out.append((x0, z0))
        if in0 != in1:
            s = (level - z0) / (z1 - z0)
            out.append((x0 + s * (x1 - x0), level))
    return out


def rotate(poly, g, phi):
    c, s = math.cos(phi), math.sin(phi)
    return [(g[0] + c * (x - g[0]) - s * (z - g[1]), g[1] + s * (x - g[0]) + c * (z - g[1])) for x, z in poly]


def submerged(outline, holes, level):
    """Area and centroid of the buoyant part below the water: the outline's
    submerged part less that of each flooded compartment."""
    part = below(outline, level)
    a, cx, cz = area_centroid(part) if part else (0, 0, 0)
    ma, mx, mz = a, a * cx, a * cz
    for h in holes:
        p = below(h, level)
        if p:
            b, bx, bz = area_centroid(p)
            ma, mx, mz = ma - b, mx - b * bx, mz - b * bz
    return ma, (mx / ma if ma > 0 else 0), (mz / ma if ma > 0 else 0)


def heeling_arm(outline, holes, mass, g, phi):
    """Counter-clockwise moment of buoyancy and weight per unit weight at heel
    phi (-GZ) and the water level; None where the body cannot float."""
    o, hs = rotate(outline, g, phi), [rotate(h, g, phi) for h in holes]
    zmin, zmax = min(z for _, z in o), max(z for _, z in o)
    need = mass / RHO
    if submerged(o, hs, zmax)[0] < need:
        return None
    lo, hi = zmin, zmax
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if submerged(o, hs, mid)[0] < need else (lo, mid)
    _, bx, _ = submerged(o, hs, hi)
    # buoyancy at bx, weight at g[0]: the counter-clockwise moment per unit weight
    return bx - g[0], hi


def box(x0, z0, x1, z1):
    return [(x0, z0), (x1, z0), (x1, z1), (x0, z1)]


def shape(text):
    """A box 'x0,z0,x1,z1' or a polygon 'x,z;x,z;...' (counter-clockwise)."""
    if ";" in text:
        return [tuple(map(float, p.split(","))) for p in text.split(";")]
    return box(*map(float, text.split(",")))


# The damaged hull of Cases B and E (input/naito2002_caseB.yaml, caseE.yaml):
# the box outline and the dry compartment inside it (a double bottom across
# the hull and a wing trunk at the right side up to the opening).
HULL = "0.66,0.15,0.81,0.25"
COMPARTMENT = "0.675,0.165;0.795,0.165;0.795,0.24;0.775,0.24;0.775,0.185;0.675,0.185"
OPENING = "0.21,0.23"
MASS = 7.5
COG = {"B": (0.735, 0.18), "E": (0.735, 0.20)}


# The intact hull of Cases A, C and D (input/naito2002_caseA.yaml, ...; the roll
# decay's, shifted): the same box outline with its two keel corners rounded,
# BILGE_R, each arc in BILGE_SEGMENTS chords. Sharp bilges shed vortices that damp
# the roll strongly at large angles (docs/naito2002_reconstruction.md).
BILGE_R, BILGE_SEGMENTS = 0.03, 6
INTACT_DRAFT = 0.05
RADIUS_OF_GYRATION = 0.35   # of the breadth


def round_bilge_hull(x0=0.66, z0=0.15, x1=0.81, z1=0.25, r=BILGE_R, n=BILGE_SEGMENTS):
    """Counter-clockwise outline of a box section whose keel corners are arcs of radius r."""
    v = []
    for k in range(n + 1):   # right bilge, -90 to 0 degrees about (x1 - r, z0 + r)
        a = -math.pi / 2 + k * math.pi / (2 * n)
        v.append((x1 - r + r * math.cos(a), z0 + r + r * math.sin(a)))
    v += [(x1, z1), (x0, z1)]
    for k in range(n + 1):   # left bilge, 180 to 270 degrees about (x0 + r, z0 + r)
        a = math.pi + k * math.pi / (2 * n)
        v.append((x0 + r + r * math.cos(a), z0 + r + r * math.sin(a)))
    return [(round(x, 5), round(z, 5)) for x, z in v]


def intact_hydrostatics(kg=None, hull=None):
    """Mass for the intact draft, I_G, KG (default: the section's centroid),
    KB, BM and GM of the intact hull (upright, wall-sided at the waterline)."""
    hull = hull or round_bilge_hull()
    keel = min(z for _, z in hull)
    breadth = max(x for x, _ in hull) - min(x for x, _ in hull)
    _, _, cz = area_centroid(hull)
    vol, _, bz = area_centroid(below(hull, keel + INTACT_DRAFT))
    kg = cz - keel if kg is None else kg
    bm = breadth ** 3 / 12 / vol
    mass = RHO * vol
    return {"mass": mass, "inertia": mass * (RADIUS_OF_GYRATION * breadth) ** 2, "kg": kg, "kb": bz - keel,
            "bm": bm, "gm": bz - keel + bm - kg, "breadth": breadth}


def equilibria(hull, holes, mass, g, step_deg=0.25, span_deg=180):
    """Stable equilibria over -span..span degrees of heel: [(heel [deg],
    restoring slope -dM/dphi [m], water level [m])], or None where the body
    cannot float at some heel."""
    phis = np.radians(np.arange(-span_deg, span_deg + 1e-9, step_deg))
    arms = [heeling_arm(hull, holes, mass, g, p) for p in phis]
    if any(r is None for r in arms):
        return None
    m = np.array([r[0] for r in arms])
    out = []
    for i in range(4, len(phis) - 5):
        if m[i] > 0 >= m[i + 1]:   # the moment falls through zero: stable
            p = phis[i] - m[i] * (phis[i + 1] - phis[i]) / (m[i + 1] - m[i])
            slope = (m[i - 4] - m[i + 5]) / (phis[i + 5] - phis[i - 4])
            out.append((math.degrees(p), slope, heeling_arm(hull, holes, mass, g, p)[1]))
    return out


def flooded(case):
    """Equilibria of Case B or E's hull with the compartment open to the sea."""
    return equilibria(shape(HULL), [shape(COMPARTMENT)], MASS, COG[case])


def trunk_compartment(db, w, wl, top):
    """The damaged hull's compartment family searched by --search: a double bottom from 0.165 m to
    db across the hull, the right wing trunk (w wide, at the opening's side) and a left one (wl
    wide; none if 0), both up to top."""
    c = [(0.675, 0.165), (0.795, 0.165), (0.795, top), (0.795 - w, top), (0.795 - w, db)]
    return c + ([(0.675 + wl, db), (0.675 + wl, top), (0.675, top)] if wl > 0 else [(0.675, db)])


SEARCH = {"db": (0.175, 0.18, 0.185, 0.19, 0.195), "w": (0.01, 0.015, 0.02, 0.025, 0.03),
          "wl": (0, 0.01, 0.015, 0.02, 0.025, 0.03), "top": (0.235, 0.24, 0.245)}


def search():
    """Flooded equilibria of B and E over the trunk_compartment family: is there a hull on which E
    heels over while B, with the same hull and a lower G, hardly moves (the paper's text)?
    Returns [(design, (B heel, slope), (E heel, slope))], the equilibrium nearest upright within 60 deg."""
    hull = shape(HULL)
    out = []
    for design in itertools.product(*SEARCH.values()):
        comp = trunk_compartment(*design)
        near = []
        for case in "BE":
            eq = [e for e in equilibria(hull, [comp], MASS, COG[case], step_deg=0.5, span_deg=90) or [] if abs(e[0]) < 60]
            near.append(min(eq, key=lambda e: abs(e[0]))[:2] if eq else None)
        if None not in near:
            out.append((design, near[0], near[1]))
    return out


def print_search():
    res = search()
    intact_e = intact_hydrostatics(kg=COG["E"][1] - 0.15, hull=shape(HULL))["gm"]
    print(f"{len(res)} designs float (double bottom top, right trunk width, left trunk width, trunk top [m]); "
          f"E's intact GM {intact_e:.4f} m")
    for r in res:
        if trunk_compartment(*r[0]) == shape(COMPARTMENT):
            print(f"the scenes' design {r[0]}: B {r[1][0]:+.1f} deg, E {r[2][0]:+.1f} deg (E's flooded slope {r[2][1]:.4f} m)")
    big = [r for r in res if abs(r[2][0]) >= 8]
    if not big:
        print("no design heels E by 8 deg or more")
        return
    best = max(big, key=lambda r: abs(r[2][0]) / max(abs(r[1][0]), 0.25))
    print(f"{len(big)} heel E by >= 8 deg; largest ratio of E's heel to B's: {best[0]}: "
          f"B {best[1][0]:+.1f} deg, E {best[2][0]:+.1f} deg (E's flooded slope {best[2][1]:.4f} m)")
    for lim in (3, 5):
        few = [r for r in big if abs(r[1][0]) <= lim]
        top = max(few, key=lambda r: abs(r[2][0])) if few else None
        print(f"  with |B's heel| <= {lim} deg: {len(few)} designs" +
              (f"; E heels at most {abs(top[2][0]):.1f} deg, with {top[0]} (B {top[1][0]:+.1f} deg, E's flooded "
               f"slope {top[2][1]:.4f} m); flooded slopes {min(r[2][1] for r in few):.4f}-{max(r[2][1] for r in few):.4f} m"
               if few else ""))


def roll_period(inertia, added, mass, slope, water_inertia=0.0):
    """Linear natural roll period 2 pi sqrt(I / (m g slope)) [s]."""
    return 2 * math.pi * math.sqrt((inertia + added + water_inertia) / (mass * 9.81 * slope))


def amplitude_period(hull, mass, g, inertia, amp_deg, n=121):
    """Period [s] of I theta'' + m g GZ(theta) = 0 released at rest from amp_deg (no damping): GZ from
    heeling_arm (the hull intact), I the roll inertia with any added inertia. Tends to roll_period with GM
    the upright slope as the amplitude goes to zero."""
    amp = math.radians(amp_deg)
    th = np.linspace(0, amp, n)
    gz = np.array([-heeling_arm(hull, [], mass, g, p)[0] for p in th])
    pot = mass * 9.81 * np.concatenate([[0], np.cumsum(0.5 * (gz[1:] + gz[:-1]) * np.diff(th))])
    m = 400   # theta = amp sin u: the integrand stays finite at the turning point
    u = (np.arange(m) + 0.5) * (math.pi / 2) / m
    dv = pot[-1] - np.interp(amp * np.sin(u), th, pot)
    return float(4 * np.sum(amp * np.cos(u) / np.sqrt(2 * dv / inertia)) * (math.pi / 2) / m)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--hull", default=HULL, help="outline box x0,z0,x1,z1 [m]")
    ap.add_argument("--compartment", default=COMPARTMENT, help="flooded compartment: box x0,z0,x1,z1 or polygon x,z;x,z;... [m]")
    ap.add_argument("--opening", default=OPENING, help="opening in the right side, z range [m] (upright hull)")
    ap.add_argument("--side", type=float, default=0.81, help="x of the hull's right side [m]")
    ap.add_argument("--mass", type=float, default=MASS)
    ap.add_argument("--cog", action="append", default=None, help="x,z of G (repeatable; default: Cases E and B)")
    ap.add_argument("--search", action="store_true", help="search the trunk_compartment family instead (minutes)")
    a = ap.parse_args()
    if a.search:
        print_search()
        return 0
    hull = box(*map(float, a.hull.split(",")))
    comp = shape(a.compartment)
    op = tuple(map(float, a.opening.split(",")))
    x1 = a.side
    cogs = [tuple(map(float, c.split(","))) for c in a.cog] if a.cog else [COG["E"], COG["B"]]
    print(f"hull {a.hull}, compartment {a.compartment} ({area_centroid(comp)[0] * RHO:.2f} kg/m of water when full), "
          f"opening z {op[0]}-{op[1]} m at x = {x1}, mass {a.mass} kg/m")
    for g in cogs:
        for name, holes in (("intact", []), ("flooded", [comp])):
            eq = equilibria(hull, holes, a.mass, g)
            if eq is None:
                print(f"  G {g}: {name}: does not float at some heel")
                continue
            desc = []
            for phi, slope, level in eq:
                oz = rotate([(x1, op[0])], g, math.radians(phi))[0][1]   # the opening's lower edge
                desc.append(f"{phi:+.1f}° (restoring slope {slope:+.4f} m, opening's lower edge {1000 * (oz - level):+.1f} mm from the water)")
            print(f"  G {g}: {name}: stable at " + "; ".join(desc))
    return 0


if __name__ == "__main__":
    sys.exit(main())
