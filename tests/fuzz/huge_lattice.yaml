#! -spacing 1e-7 -max_particles 1e12
dimension: 2
spacing: 0.01
end_time: 0.01
walls:
  - {type: tank, min: [0, 0], max: [0.2, 0.2]}
fluid:
  - {min: [0, 0], max: [0.1, 0.1]}
