# The intact hull of input/naito2002_caseC.yaml (a box section whose keel
# corners are arcs of six chords each), for test_geometry: its surface
# particles' area vectors on a curved outline.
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
    vertices: [[0.78000, 0.15000], [0.78776, 0.15102], [0.79500, 0.15402], [0.80121, 0.15879], [0.80598, 0.16500], [0.80898, 0.17224], [0.81000, 0.18000], [0.81000, 0.25000], [0.66000, 0.25000], [0.66000, 0.18000], [0.66102, 0.17224], [0.66402, 0.16500], [0.66879, 0.15879], [0.67500, 0.15402], [0.68224, 0.15102], [0.69000, 0.15000]]
    density: 500
