# The damaged hull of input/naito2002_caseB.yaml (a polygon with reflex
# corners, a thin deck and an opening) at the paper's spacing, for
# test_geometry: its surface particles' area vectors.
dimension: 2
spacing: 0.0025
end_time: 0.01
walls:
  - {type: tank, min: [0.5, 0], max: [1.0, 0.34]}
fluid:
  - {min: [0.5, 0], max: [0.55, 0.05]}   # required; away from the body
bodies:
  - name: hull
    type: polygon
    vertices: [[0.66, 0.15], [0.81, 0.15], [0.81, 0.21], [0.67, 0.21], [0.67, 0.24], [0.80, 0.24], [0.80, 0.23], [0.81, 0.23], [0.81, 0.25], [0.66, 0.25]]
    density: 500
