# Free roll decay of the intact hull of Naito & Sueyoshi Cases A, C, D
# (docs/naito2002_reconstruction.md): B = 0.15 m, D = 0.1 m, a box section with
# round bilges (radius 0.03 m), solid, mass 7.0976 kg/m (draft 0.05 m), KG = 0.0512 m
# (the centroid), I_G = 0.019563 kg m^2/m, released at 10 degrees of heel in
# water 0.2 m deep (the Naito tank's depth) with damping zones at both ends,
# so that no reflected wave comes back: it measures the natural roll period
# (from 10 degrees; from 30-40 degrees it is shorter, docs/roll_response.md,
# which sets Case C's wave period). Linear theory: GM = 0.0145 m;
# with the flat-plate added inertia pi rho (B/2)^4/16 = 0.00621 kg m^2/m the
# period is 1.005 s (0.876 s without). Standard MPS pressure, as the cases.
name: naito2002_roll_decay
dimension: 2
spacing: 0.0025
viscosity: 1.0e-6
end_time: 4.0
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
gradient: standard
# the cases' collision distance (input/naito2002_caseA.yaml)
collision_distance: 0.4
walls:
  - {type: tank, min: [0, 0], max: [1.6, 0.45]}
fluid:
  - {min: [0, 0], max: [1.6, 0.2]}
bodies:
  - name: hull
    type: polygon              # the intact hull of Cases A, C, D (round bilges, radius 0.03 m)
    vertices: [[0.84500, 0.15000], [0.85276, 0.15102], [0.86000, 0.15402], [0.86621, 0.15879], [0.87098, 0.16500], [0.87398, 0.17224], [0.87500, 0.18000], [0.87500, 0.25000], [0.72500, 0.25000], [0.72500, 0.18000], [0.72602, 0.17224], [0.72902, 0.16500], [0.73379, 0.15879], [0.74000, 0.15402], [0.74724, 0.15102], [0.75500, 0.15000]]
    mass: 7.0976
    inertia: 0.019563
    heel: 10
damping:
  - {from: 0.4, to: 0.0, rate: 10}
  - {from: 1.2, to: 1.6, rate: 10}
