# A small tank of 30 fluid particles, for test_ppe's refilled product, which
# lifts the water into clusters of five above the tank.
name: droplets
dimension: 2
spacing: 0.01
end_time: 0.01
walls:
  - {type: tank, min: [0, 0], max: [0.1, 0.05]}
fluid:
  - {min: [0.02, 0], max: [0.08, 0.05]}
