# Small open tank for unit tests.
name: tiny_tank
dimension: 2
spacing: 0.01
end_time: 0.01
walls:
  - {type: tank, min: [0, 0], max: [0.2, 0.2]}
fluid:
  - {min: [0, 0], max: [0.2, 0.1]}
