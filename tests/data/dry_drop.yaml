# A box (0.2 x 0.05 m, density 500: 5 kg/m) dropped 2.5 cm onto the dry floor
# of a tank; a little water sits in the far corner (a scene needs fluid),
# held there by a block: without it the water spread to the box by 0.4 s
# and, at random, under it.
name: dry_drop
dimension: 2
spacing: 0.01
end_time: 0.8
output_interval: 0.4
dt_max: 1.0e-3
walls:
  - {type: tank, min: [0, 0], max: [0.6, 0.3]}
  - {type: box, min: [0.4, 0], max: [0.46, 0.1]}
fluid:
  - {min: [0.5, 0], max: [0.6, 0.05]}
bodies:
  - {name: box, type: box, min: [0.1, 0.025], max: [0.3, 0.075], density: 500}
