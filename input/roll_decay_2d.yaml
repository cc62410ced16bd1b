# Free roll decay: the floating box of floating_box_2d.yaml (B = 0.2 m,
# D = 0.1 m, density 500) released at 10 degrees of heel. Damping zones at
# both ends absorb the radiated waves. Linear theory: GM = 0.0417 m,
# I_G = 0.0417 kg m^2/m, dry period 0.634 s (reference/floating_box_hydrostatics.csv
# formulas); with the added inertia of a plate of breadth B rotating in a
# half-space, pi rho (B/2)^4 / 16 = 0.0196 kg m^2/m, the period is 0.77 s.
name: roll_decay_2d
dimension: 2
spacing: 0.01
viscosity: 1.0e-6
end_time: 4.0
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
  - {type: tank, min: [0, 0], max: [1.6, 0.45]}
fluid:
  - {min: [0, 0], max: [1.6, 0.2]}
bodies:
  - name: box
    type: box
    min: [0.7, 0.15]
    max: [0.9, 0.25]
    density: 500
    heel: 10
damping:
  - {from: 0.4, to: 0.0, rate: 10}
  - {from: 1.2, to: 1.6, rate: 10}
probes:
  - {name: g1, type: gauge, at: [0.55]}
