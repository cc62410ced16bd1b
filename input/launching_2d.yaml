# Launching (Naito & Sueyoshi, appendix and Fig. 5): a vessel slides down an
# inclined slipway (1:3, 18.4 deg) into the water, enters, pitches and
# floats free. The hull (a 0.3 x 0.08 m box, density 500 kg/m^3) starts at
# rest on the ramp, 2 mm above it; friction 0.1 < tan 18.4 deg, so it slides.
# The slipway is plain geometry (a polygon wall); the body-wall contact
# carries the hull until the water does.
name: launching_2d
description: a vessel launched down a 1:3 slipway into still water 0.15 m deep
dimension: 2
spacing: 0.01
viscosity: 1.0e-6
end_time: 3.0
output_interval: 0.05
dt_max: 1.0e-3
contact_friction: 0.1
walls:
  - {type: tank, min: [0, 0], max: [2.0, 0.5]}
  - type: polygon                     # the slipway: surface y = 0.3 - x/3
    vertices: [[0, 0], [0.9, 0], [0, 0.3]]
    wall_layers: 2                    # a staircase surface on the lattice: two layers keep squeezed water out
fluid:                                # still water 0.15 m deep, stepped along the ramp
  - {min: [0.900, 0.000], max: [2.0, 0.010]}
  - {min: [0.870, 0.010], max: [2.0, 0.020]}
  - {min: [0.840, 0.020], max: [2.0, 0.030]}
  - {min: [0.810, 0.030], max: [2.0, 0.040]}
  - {min: [0.780, 0.040], max: [2.0, 0.050]}
  - {min: [0.750, 0.050], max: [2.0, 0.060]}
  - {min: [0.720, 0.060], max: [2.0, 0.070]}
  - {min: [0.690, 0.070], max: [2.0, 0.080]}
  - {min: [0.660, 0.080], max: [2.0, 0.090]}
  - {min: [0.630, 0.090], max: [2.0, 0.100]}
  - {min: [0.600, 0.100], max: [2.0, 0.110]}
  - {min: [0.570, 0.110], max: [2.0, 0.120]}
  - {min: [0.540, 0.120], max: [2.0, 0.130]}
  - {min: [0.510, 0.130], max: [2.0, 0.140]}
  - {min: [0.480, 0.140], max: [2.0, 0.150]}
bodies:
  - name: hull
    type: box
    min: [0.11328, 0.21651]           # upright box about the cog (0.26328, 0.25651) ...
    max: [0.41328, 0.29651]
    heel: -18.43494882                # ... turned to lie on the ramp
    density: 500
damping:
  - {from: 1.7, to: 2.0, rate: 10}
probes:
  - {name: gauge_1, type: gauge, at: [1.0]}
  - {name: gauge_2, type: gauge, at: [1.4]}
  - {name: fluid, type: energy}
