# A 3D numerical wave tank with a floating box barge (issue 5): a piston
# wave maker at the right end driven for H = 0.04 m at T = 1.2 s in
# h = 0.25 m (Biesel's transfer), a damping zone at the left, a barge
# 0.3 x 0.2 x 0.1 m of density 500 (draft 0.05 m) across the middle of a
# 0.4 m wide tank, free in all six degrees of freedom. Coarse by default
# (l0 = 20 mm, about 90k particles) so that it runs here in tens of minutes;
# -end_time 1 for a look, -spacing 0.01 on a cluster.
# series.csv: barge_x, _y, _z, _roll, _pitch, _yaw, forces and moments;
# gauges g1 (before the barge), g2 (behind it).
name: hull_3d_waves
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
  - {type: tank, min: [0, 0, 0], max: [3.0, 0.4, 0.45]}
  - type: box                      # the piston paddle, across the tank
    min: [2.86, 0.0, 0.0]
    max: [2.9, 0.4, 0.45]
    motion: piston
    wave_height: 0.04
    period: 1.2
    depth: 0.25
fluid:
  - {min: [0, 0, 0], max: [2.86, 0.4, 0.25]}
bodies:
  - name: barge
    type: box
    min: [1.35, 0.1, 0.2]          # bottom at the draft below the still water level 0.25
    max: [1.65, 0.3, 0.3]
    density: 500
damping:
  - {from: 0.9, to: 0.0, rate: 10}
probes:
  - {name: g1, type: gauge, at: [2.0, 0.2]}
  - {name: g2, type: gauge, at: [1.0, 0.2]}
  - {name: fluid, type: kinetic}
