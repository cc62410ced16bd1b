# Small 3D dam break: the K&O column extruded over 0.1 m span. Coarse, to run in minutes.
name: dam_break_3d
description: 3D dam break, column 0.146 x 0.1 x 0.292 m in a tank 0.584 x 0.1 m
dimension: 3
spacing: 0.01
density: 1000
gravity: [0, 0, -9.81]
end_time: 0.3
output_interval: 0.05
dt_max: 1.0e-3
walls:
  - type: tank
    min: [0, 0, 0]
    max: [0.584, 0.1, 0.35]
    wall_layers: 2      # one layer let 2 particles through at the far-wall impact (t = 0.28 s)
    dummy_layers: 2
fluid:
  - min: [0, 0, 0]
    max: [0.146, 0.1, 0.292]
probes:
  - {name: front, type: front, axis: 0}
  - {name: wall, type: pressure, at: [0.584, 0.05, 0.02]}
