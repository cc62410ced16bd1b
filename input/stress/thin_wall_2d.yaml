# Stress case (g): a thin wall, two particle layers (2 cm at l0 = 1 cm),
# hit at about 2.8 m/s by a collapsing column 0.4 m high.
# Pass: the run finishes, no particle lost, and no fluid particle is ever
# found behind the wall (x > 0.72 m) at any snapshot.
name: thin_wall_2d
dimension: 2
spacing: 0.01
end_time: 0.8
output_interval: 0.02
walls:
  - {type: tank, min: [0, 0], max: [1.0, 1.0]}
  - {type: box, min: [0.70, 0], max: [0.72, 0.95], wall_layers: 1, dummy_layers: 1}
fluid:
  - {min: [0, 0], max: [0.2, 0.4]}
probes:
  - {name: fluid, type: energy}
