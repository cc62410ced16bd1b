# A sloshing tank (sway) with a flap (roll about its bottom centre) inside it.
dimension: 2
spacing: 0.01
end_time: 0.5
output_interval: 0.1
walls:
  - {type: tank, min: [0, 0], max: [0.4, 0.3], motion: sway, amplitude: 0.01, period: 0.8, ramp: 0.2}
  - {type: box, min: [0.05, 0.0], max: [0.07, 0.25], motion: roll, amplitude: 5, period: 0.5}
fluid:
  - {min: [0.07, 0], max: [0.4, 0.15]}
