# Body-body contact: a box (0.1 x 0.05 m, 2.5 kg/m) dropped onto a wider box
# (0.2 x 0.05 m, 5 kg/m) lying on a dry floor; a little water in the corner.
name: stack
dimension: 2
spacing: 0.01
end_time: 0.8
output_interval: 0.4
dt_max: 1.0e-3
walls:
  - {type: tank, min: [0, 0], max: [0.6, 0.3], wall_layers: 2}   # one layer let a particle of the corner water through at 0.69-0.73 s
fluid:
  - {min: [0.5, 0], max: [0.6, 0.05]}
bodies:
  - {name: base, type: box, min: [0.1, 0.001], max: [0.3, 0.051], density: 500}
  - {name: top, type: box, min: [0.15, 0.07], max: [0.25, 0.12], density: 500}
