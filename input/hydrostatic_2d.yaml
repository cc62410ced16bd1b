# Water at rest in a tank: after settling, p = rho g (H - y).
name: hydrostatic_2d
description: hydrostatic tank, water 0.3 m deep in a tank 0.3 m wide
dimension: 2
spacing: 0.01
density: 1000
viscosity: 1.0e-6
end_time: 2.0
output_interval: 0.1
courant: 0.2
dt_max: 2.0e-3
# stop when the pressure field oscillates from particle to particle (series p_noise,
# docs/numerics.md): calm water like this keeps it near 1 rho g l0 when healthy
pressure_noise_limit: 3
walls:
  - type: tank
    min: [0, 0]
    max: [0.3, 0.4]
fluid:
  - min: [0, 0]
    max: [0.3, 0.3]
probes:
  - {name: bottom, type: pressure, at: [0.15, 0.005]}
  - {name: mid, type: pressure, at: [0.15, 0.15]}
  - {name: level, type: gauge, at: [0.155]}
  - {name: fluid, type: kinetic}                # how far from rest [J/m]
