dimension: 2
spacing: 0.01
end_time: 0.01
walls:
  - {type: polygon, vertices: [[0, 0], [0, 0], [0, 0]]}
  - {type: tank, min: [0, 0], max: [0.2, 0.2]}
fluid:
  - {min: [0, 0], max: [0.1, 0.1]}
bodies:
  - {name: b, type: polygon, vertices: [[0.05, 0.05], [0.05, 0.05], [0.05, 0.05]], mass: 1}
