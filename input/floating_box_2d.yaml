# A box (B = 0.2 m, D = 0.1 m, density 500 kg/m^3) released at rest at its
# analytic draft d = m/(rho B) = 0.05 m in water 0.2 m deep: it should stay.
# Reference: tests/data/reference/floating_box_hydrostatics.csv (formulas).
name: floating_box_2d
dimension: 2
spacing: 0.01
viscosity: 1.0e-6
end_time: 3.0
output_interval: 0.05
dt_max: 1.0e-3
# stop when the pressure field oscillates from particle to particle (series p_noise,
# docs/numerics.md): calm water like this keeps it near 1 rho g l0 when healthy
pressure_noise_limit: 3
# Pressure numerics for water near rest (docs/pressure_bias.md): the
# corrected gradient and the hydrostatic free-surface value read the
# pressure at rest to 0.3 % where standard MPS reads 2-4 % high.
gradient: corrected
surface_pressure: hydrostatic
walls:
  - {type: tank, min: [0, 0], max: [0.8, 0.4]}
fluid:
  - {min: [0, 0], max: [0.8, 0.2]}
bodies:
  - name: box
    type: box
    min: [0.3, 0.15]      # bottom at the draft below the still water level 0.2
    max: [0.5, 0.25]
    density: 500
    fix: x, roll          # heave only: the Archimedes check (fix: x, z, roll holds it)
damping:                  # absorb the waves the box radiates
  - {from: 0.15, to: 0.0, rate: 10}
  - {from: 0.65, to: 0.8, rate: 10}
probes:
  - {name: level, type: gauge, at: [0.1]}
