# A 3D box body (test_geometry: its surface particles' area vectors).
dimension: 3
spacing: 0.02
end_time: 0.01
walls:
  - {type: tank, min: [0, 0, 0], max: [0.6, 0.6, 0.4]}
fluid:
  - {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}   # required; away from the body
bodies:
  - {name: box, type: box, min: [0.2, 0.2, 0.14], max: [0.4, 0.36, 0.26], density: 500}
