# Bodies whose surface particles are checked against exact integrals
# (test_geometry): the 2D box of floating_box_2d.yaml, heeled about its
# centroid, which lies on the still water level.
dimension: 2
spacing: 0.01
end_time: 0.01
walls:
  - {type: tank, min: [0, 0], max: [0.8, 0.4]}
fluid:
  - {min: [0, 0], max: [0.1, 0.1]}   # required; away from the body
bodies:
  - {name: box, type: box, min: [0.3, 0.15], max: [0.5, 0.25], density: 500, heel: 5}
