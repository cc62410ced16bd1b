# The SPHERIC 3D dam break with an obstacle (Kleefsman et al. 2005, J. Comput.
# Phys. 206; MARIN's experiment): a closed tank 3.22 x 1.0 x 1.0 m, a water column
# 1.228 x 1.0 x 0.55 m at its right end, a box obstacle 0.161 x 0.403 x
# 0.161 m in the flow path near the left end. Gauges H1-H4 at the
# experiment's water-height stations (x = 0.496, 0.992, 1.488, 2.638 m on the
# mid-plane; volume gauges, window half-width 0.08 m); pressure at two
# heights on the obstacle's face towards the column. Coarse by default
# (l0 = 25 mm, 127k particles); scripts/dam_break_obstacle compares the
# heights with the experiment's at three spacings (docs/dam_break_obstacle.md).
name: dam_break_3d_obstacle
dimension: 3
spacing: 0.025
end_time: 2.0
output_interval: 0.05
dt_max: 2.0e-3
walls:
  - {type: tank, min: [0, 0, 0], max: [3.22, 1.0, 1.0], open_top: false, wall_layers: 2, dummy_layers: 2}   # the experiment's tank has a roof, which the splash reaches
  - {type: box, min: [0.6635, 0.2985, 0.0], max: [0.8245, 0.7015, 0.161], wall_layers: 2, dummy_layers: 2}
fluid:
  - {min: [1.992, 0, 0], max: [3.22, 1.0, 0.55]}
probes:
  - {name: face_low, type: pressure, at: [0.8245, 0.5, 0.025]}
  - {name: face_high, type: pressure, at: [0.8245, 0.5, 0.1]}
  - {name: H1, type: gauge, at: [0.496, 0.5], width: 0.08}
  - {name: H2, type: gauge, at: [0.992, 0.5], width: 0.08}
  - {name: H3, type: gauge, at: [1.488, 0.5], width: 0.08}
  - {name: H4, type: gauge, at: [2.638, 0.5], width: 0.08}
  - {name: front, type: front, axis: 0}
