dimension: 2
spacing: 1e-300
end_time: 1e308
walls:
  - {type: tank, min: [0, 0], max: [1e308, 1e308]}
fluid:
  - {min: [0, 0], max: [1e308, 1e308]}
