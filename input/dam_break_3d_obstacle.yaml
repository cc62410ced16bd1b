# The SPHERIC 3D dam break with an obstacle (Kleefsman et al. 2005, J. Comput.
# Phys. 206): a tank 3.22 x 1.0 x 1.0 m, a water column 1.228 x 1.0 x 0.55 m
# at its right end, a box obstacle 0.161 x 0.403 x 0.161 m in the flow path
# near the left end. Probes here: pressure at two heights on the obstacle's
# face towards the column, and water heights in the reservoir and in front
# of the obstacle, placed after the experiment's but not its exact stations
# (its data are not in ../shared/reference). Coarse by default
# (l0 = 25 mm, 127k particles): a scene for ParaView and scaling runs, not
# yet a validation.
name: dam_break_3d_obstacle
dimension: 3
spacing: 0.025
end_time: 2.0
output_interval: 0.05
dt_max: 2.0e-3
walls:
  - {type: tank, min: [0, 0, 0], max: [3.22, 1.0, 1.0], wall_layers: 2, dummy_layers: 2}
  - {type: box, min: [0.6635, 0.2985, 0.0], max: [0.8245, 0.7015, 0.161], wall_layers: 2, dummy_layers: 2}
fluid:
  - {min: [1.992, 0, 0], max: [3.22, 1.0, 0.55]}
probes:
  - {name: face_low, type: pressure, at: [0.8245, 0.5, 0.025]}
  - {name: face_high, type: pressure, at: [0.8245, 0.5, 0.1]}
  - {name: reservoir, type: gauge, at: [2.6, 0.5]}
  - {name: front_of_box, type: gauge, at: [1.2, 0.5]}
  - {name: front, type: front, axis: 0}
