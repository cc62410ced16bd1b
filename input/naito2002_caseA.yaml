# Naito & Sueyoshi (2002), Case A: reconstruction (docs/naito2002_reconstruction.md).
# 2D tank, l0 = 2.5 mm, water depth h = 0.2 m; piston wave maker at the RIGHT wall
# (Biesel stroke 0.073 m for H = 0.06 m, T = 1.2 s: kh = 0.825, wavelength 1.524 m;
# H chosen so that Case C can roll past 30 deg: docs/naito2002_reconstruction.md);
# stair-like beach + two blocks (plain walls) at the LEFT as the absorber, no damping zone.
# Hull: B = 0.15 m (60 l0), D = 0.1 m, a box section with round bilges (radius 0.03 m, six chords
# each; scripts/naito_hydrostatics.py round_bilge_hull), solid (wall and dummy layers inside the
# outline), mass 7.0976 kg/m (draft 0.05 m), intact;
# KG = 0.0512 m (the section's centroid: cog auto), I_G = m (0.35 B)^2 = 0.01956 kg m^2/m;
# GM = KB + BM - KG = 0.0260 + 0.0396 - KG = 0.0145 m; with the added inertia pi rho (B/2)^4/16 = 0.00621
# the linear roll period (intact) is 1.005 s, measured 0.95 s from 10 deg and 0.87-0.88 s from
# 30-40 deg; in the tank's waves the hull rolls most at 0.75-0.8 s (Case C's period): A's waves
# are longer, off the resonance (docs/roll_response.md; until session 28 A had 0.8 s).
name: naito2002_caseA
description: Naito & Sueyoshi 2002 Case A (reconstruction)
dimension: 2
spacing: 0.0025
viscosity: 1.0e-6
end_time: 10.0
output_interval: 0.1
dt_max: 1.0e-3
# the step: dt_max and the Courant bound only. A signal-speed bound (signal_speed: 4,
# dt = courant l0 / 4, 0.25 ms at l0 = 5 mm) made the pressure field oscillate between
# zero and three times hydrostatic within 0.5 s at 5 mm, the water turned to spray
# (docs/naito2002.md); at dt = 1 ms the bottom pressure holds within 10 % of hydrostatic
# stop when the pressure field oscillates from particle to particle (series p_noise,
# docs/numerics.md): calm water like this keeps it near 1 rho g l0 when healthy
pressure_noise_limit: 3
# below dt_max (a splash's Courant bound) the source's relaxation shrinks as dt:
# the density error relaxes at a fixed rate per unit time, and the noise grows as
# 1/dt, not 1/dt^2 (docs/numerics.md). Case A at 5 mm stopped as noisy at 4.27 s
# without it (0.37 ms steps in a splash) and runs to the end with it (noise <= 1.1)
source_relaxation_dt: 1.0e-3
# standard MPS pressure (the paper's): the corrected gradient gains energy
# where water falls and splashes (docs/pressure_bias.md), as it does when the
# damaged hull floods
gradient: standard
# fluid pairs collide below 0.4 l0, not the default 0.5, as in the wave tank
# (input/wave_tank_2d.yaml): the collisions take the waves' height
# (docs/collision_study.md). The default stays 0.5 (docs/numerics.md)
collision_distance: 0.4
walls:
  - {type: tank, min: [0, 0], max: [1.0800, 0.34]}
  - type: polygon              # stair-like beach, four steps rising to the left wall
    vertices: [[0, 0], [0.3, 0], [0.3, 0.05], [0.24, 0.05], [0.24, 0.1], [0.16, 0.1], [0.16, 0.15], [0.08, 0.15], [0.08, 0.22], [0, 0.22]]
  - {type: box, min: [0.36, 0.0], max: [0.40, 0.08]}   # blocks in front of the beach
  - {type: box, min: [0.46, 0.0], max: [0.50, 0.12]}
  - type: box                  # the piston wave maker (right wall)
    min: [0.9800, 0.0]
    max: [1.0000, 0.34]
    motion: piston
    wave_height: 0.06
    period: 1.2
    depth: 0.2
fluid:
  - {min: [0.08, 0.15], max: [0.16, 0.2]}
  - {min: [0.16, 0.1], max: [0.24, 0.2]}
  - {min: [0.24, 0.05], max: [0.3, 0.2]}
  - {min: [0.3, 0], max: [0.36, 0.2]}
  - {min: [0.36, 0.08], max: [0.40, 0.2]}
  - {min: [0.40, 0], max: [0.46, 0.2]}
  - {min: [0.46, 0.12], max: [0.50, 0.2]}
  - {min: [0.50, 0], max: [0.9800, 0.2]}
bodies:
  - name: hull
    type: polygon              # intact hull: box section 0.15 x 0.1 m with round bilges (radius 0.03 m)
    vertices: [[0.78000, 0.15000], [0.78776, 0.15102], [0.79500, 0.15402], [0.80121, 0.15879], [0.80598, 0.16500], [0.80898, 0.17224], [0.81000, 0.18000], [0.81000, 0.25000], [0.66000, 0.25000], [0.66000, 0.18000], [0.66102, 0.17224], [0.66402, 0.16500], [0.66879, 0.15879], [0.67500, 0.15402], [0.68224, 0.15102], [0.69000, 0.15000]]
    mass: 7.0976
    inertia: 0.019563
probes:
  - {name: up, type: gauge, at: [0.8950]}     # between hull and wave maker
  - {name: down, type: gauge, at: [0.5800]}   # between blocks and hull
