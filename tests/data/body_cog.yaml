# A body with its centre of gravity given (the third component must stay 0 in 2D).
dimension: 2
spacing: 0.01
end_time: 0.01
walls:
  - {type: tank, min: [0, 0], max: [0.4, 0.3]}
fluid:
  - {min: [0, 0], max: [0.4, 0.15]}
bodies:
  - {name: b, type: box, min: [0.15, 0.1], max: [0.25, 0.2], density: 500, cog: [0.2, 0.12], heel: 5}
