# A 3D box (0.2 x 0.2 x 0.1 m, density 500 kg/m^3) released at rest at its
# analytic draft d = m/(rho A) = 0.05 m in water 0.2 m deep: it should stay.
# Coarse by default (l0 = 20 mm, the draft 2.5 spacings) so that it runs in
# a minute here; -spacing 0.01 for a better answer.
name: floating_box_3d
dimension: 3
spacing: 0.02
viscosity: 1.0e-6
end_time: 1.0
output_interval: 0.1
dt_max: 2.0e-3
# stop when the pressure field oscillates from particle to particle (series p_noise,
# docs/numerics.md): calm water like this keeps it near 1 rho g l0 when healthy
pressure_noise_limit: 3
walls:
  - {type: tank, min: [0, 0, 0], max: [0.6, 0.6, 0.35]}
fluid:
  - {min: [0, 0, 0], max: [0.6, 0.6, 0.2]}
bodies:
  - name: box
    type: box
    min: [0.2, 0.2, 0.15]   # bottom at the draft below the still water level 0.2
    max: [0.4, 0.4, 0.25]
    density: 500
probes:
  - {name: level, type: gauge, at: [0.1, 0.1]}
