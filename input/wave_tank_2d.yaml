# Numerical wave tank without a body: a piston wave maker at the right end
# (as in Naito & Sueyoshi's tank) driven for a target height through Biesel's
# transfer function, a damping beach at the left, gauges along the tank.
# T = 1.0 s in h = 0.3 m: kh = 1.37, wavelength 1.37 m; H = 0.04 m.
name: wave_tank_2d
dimension: 2
spacing: 0.01
viscosity: 1.0e-6
end_time: 10.0
output_interval: 0.1
dt_max: 1.0e-3
# the relaxed source makes the water compressible (sound speed ~ l0/dt):
# at dt = 1 ms and l0 = 10 mm a wave of T = 1 s came out 17-24 % low; the
# step is bounded by courant l0 / signal_speed (docs/bodies.md)
signal_speed: 4.0
# the corrected gradient with the hydrostatic free-surface value: at l0 = 10 mm
# and T = 1 s the wave comes out 7 % low along the tank where standard MPS
# loses 25 % (volume gauges, docs/wave_study.md)
gradient: corrected
surface_pressure: hydrostatic
# fluid pairs collide below 0.4 l0, not the default 0.5: the collisions take
# the wave's height. At l0 = 10 mm the pair of gauges read -13.0 % (T = 1 s)
# and -11.6 % (T = 1.6 s) at 0.5, -9.5 and +0.5 % at 0.4; at 0.3 the run
# stopped (docs/collision_study.md). The default stays 0.5: at 0.4 a fluid
# particle goes through a box in the contact test, the hs-source dam break
# loses a particle and the dam break's front misses its bar (docs/numerics.md).
collision_distance: 0.4
walls:
  - {type: tank, min: [0, 0], max: [4.2, 0.5]}
  - type: box                  # the piston paddle
    min: [4.0, 0.0]
    max: [4.04, 0.5]
    motion: piston
    wave_height: 0.04
    period: 1.0
    depth: 0.3
fluid:
  - {min: [0, 0], max: [4.0, 0.3]}
damping:
  - {from: 1.4, to: 0.0, rate: 10}
probes:
  - {name: g1, type: gauge, at: [2.0]}
  - {name: g2, type: gauge, at: [2.3]}
  - {name: g3, type: gauge, at: [2.6]}
  - {name: g4, type: gauge, at: [3.0]}
