dimension: 2
spacing: 0.01
end_time: 0.01
gravity: &g [0, -9.81]
walls:
  - {type: tank, min: &lo [0, 0], max: [0.2, 0.2]}
fluid:
  - {min: *lo, max: [0.1, 0.1]}
probes:
  - {name: p, type: pressure, at: [*lo, *lo, *lo]}
