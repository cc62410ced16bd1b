# A 3D box (0.12 x 0.12 x 0.04 m, density 500: 0.288 kg) dropped 1 cm onto
# the dry floor of a tank; a little water rests in a basin behind a low
# partition (a scene needs fluid).
name: dry_drop_3d
dimension: 3
spacing: 0.01
end_time: 0.3
output_interval: 0.15
dt_max: 1.0e-3
walls:
  - {type: tank, min: [0, 0, 0], max: [0.34, 0.24, 0.12]}
  - {type: box, min: [0.22, 0, 0], max: [0.25, 0.24, 0.07]}
fluid:
  - {min: [0.25, 0, 0], max: [0.34, 0.24, 0.04]}
bodies:
  - {name: box, type: box, min: [0.04, 0.06, 0.01], max: [0.16, 0.18, 0.05], density: 500}
