# Naito & Sueyoshi (2002), Case B: reconstruction (docs/naito2002_reconstruction.md).
# 2D tank, l0 = 2.5 mm, water depth h = 0.2 m; piston wave maker at the RIGHT wall
# (Biesel stroke 0.045 m for H = 0.06 m, T = 0.8 s: kh = 1.415, wavelength 0.888 m;
# H chosen so that Case C can roll past 30 deg: docs/naito2002_reconstruction.md);
# stair-like beach + two blocks (plain walls) at the LEFT as the absorber, no damping zone.
# Hull: B = 0.15 m (60 l0), D = 0.1 m, mass 7.50 kg/m (draft 0.05 m),
# DAMAGED: polygon hull (wall + 3 dummy layers inside its outline) with a dry compartment: a double
# bottom 0.015-0.035 m above the keel across the hull (x 0.675-0.795) and a wing trunk at the right side
# (x 0.775-0.795) up to 0.09 m; the damage opening is a gap in the right side 0.06-0.08 m above the keel
# (still waterline at 0.05). Walls between sea and compartment are 1.5 cm (3 particles at l0 = 5 mm: a
# wall backed by a void needs them; the hull cannot be resolved at l0 = 1 cm).
# scripts/naito_hydrostatics.py, compartment open to the sea: the hull settles at -15.0 deg (KG 0.05)
# or -7.3 deg (KG 0.03), the opening under water;
# KG = 0.03 m (cog z = 0.180), I_G = m (0.35 B)^2 = 0.02067 kg m^2/m;
# GM = d/2 + B^2/(12 d) - KG = 0.0325 m; with the added inertia pi rho (B/2)^4/16 = 0.00621
# the linear roll period (intact) is 0.666 s.
name: naito2002_caseB
description: Naito & Sueyoshi 2002 Case B (reconstruction)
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
    period: 0.8
    depth: 0.2
fluid:
  - {min: [0.08, 0.15], max: [0.16, 0.2]}
  - {min: [0.16, 0.1], max: [0.24, 0.2]}
  - {min: [0.24, 0.05], max: [0.3, 0.2]}
  - {min: [0.3, 0], max: [0.36, 0.2]}
  - {min: [0.36, 0.08], max: [0.40, 0.2]}
  - {min: [0.40, 0], max: [0.46, 0.2]}
  - {min: [0.46, 0.12], max: [0.50, 0.2]}
  - {min: [0.50, 0], max: [0.6750, 0.2]}      # the compartment (x 0.675-0.795, below 0.2) starts dry
  - {min: [0.6750, 0], max: [0.7950, 0.165]}
  - {min: [0.7950, 0], max: [0.9800, 0.2]}
bodies:
  - name: hull
    type: polygon              # damaged hull: double bottom and right wing trunk, opening in the right side
    vertices: [[0.6600, 0.1500], [0.8100, 0.1500], [0.8100, 0.2100], [0.7950, 0.2100], [0.7950, 0.1650], [0.6750, 0.1650], [0.6750, 0.1850], [0.7750, 0.1850], [0.7750, 0.2400], [0.7950, 0.2400], [0.7950, 0.2300], [0.8100, 0.2300], [0.8100, 0.2500], [0.6600, 0.2500]]
    mass: 7.5000
    cog: [0.7350, 0.1800]   # explicit (needs the scene.c fix of 2D cog, see docs/naito2002_reconstruction.md)
    inertia: 0.020672
probes:
  - {name: up, type: gauge, at: [0.8950]}     # between hull and wave maker
  - {name: down, type: gauge, at: [0.5800]}   # between blocks and hull
