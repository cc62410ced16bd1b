# A 3D wave tank with an extruded ship-like section (issue 5): the section
# (breadth 0.24 m, depth 0.16 m, hard chines 4 x 4 cm) in the y-z plane,
# extruded along x over 0.8 m, heading into the waves (head seas: heave and
# pitch); a piston wave maker at the right end driven for H = 0.04 m at
# T = 1.2 s in h = 0.25 m, a damping zone at the left. Density 413 kg/m^3:
# the design draft is 0.07 m (keel at z = 0.18). A hollow shell two layers
# thick; for a damaged hull add a side opening below the waterline, e.g.
#   -bodies_0_opening_side right -bodies_0_opening_bottom 0.02 -bodies_0_opening_size 0.04
# Coarse by default (l0 = 20 mm, about 100k particles); -end_time 1 for a look.
# series.csv: ship_x, _y, _z, _roll (about x, the ship's axis), _pitch, _yaw,
# forces and moments; gauges g1 (before the hull), g2 (behind it).
name: hull_3d_section_waves
dimension: 3
spacing: 0.02
viscosity: 1.0e-6
end_time: 8.0
output_interval: 0.1
dt_max: 2.0e-3
# the relaxed source makes the water compressible (sound speed ~ l0/dt):
# at dt = 1 ms and l0 = 10 mm a wave of T = 1 s came out 17-24 % low; the
# step is bounded by courant l0 / signal_speed (docs/bodies.md)
signal_speed: 4.0
walls:
  - {type: tank, min: [0, 0, 0], max: [3.0, 0.6, 0.45]}
  - type: box                      # the piston paddle, across the tank
    min: [2.86, 0.0, 0.0]
    max: [2.9, 0.6, 0.45]
    motion: piston
    wave_height: 0.04
    period: 1.2
    depth: 0.25
fluid:
  - {min: [0, 0, 0], max: [2.86, 0.6, 0.25]}
bodies:
  - name: ship
    type: polygon
    vertices: [[0.22, 0.18], [0.38, 0.18], [0.42, 0.22], [0.42, 0.34], [0.18, 0.34], [0.18, 0.22]]
    span: [1.1, 1.9]
    shell: 2
    density: 413
damping:
  - {from: 0.9, to: 0.0, rate: 10}
probes:
  - {name: g1, type: gauge, at: [2.2, 0.3]}
  - {name: g2, type: gauge, at: [0.8, 0.3]}
  - {name: fluid, type: kinetic}
