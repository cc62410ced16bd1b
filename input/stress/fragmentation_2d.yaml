# Stress case (h): fragmentation and empty ranks. A small block of water
# (0.05 x 0.1 m) dropped from 0.3 m into a wide, dry tank splashes into
# isolated particles; scripts/stress runs it on 4 ranks, so that most ranks
# own no fluid particle for much of the run.
# Pass: the run finishes on 4 ranks; no particle lost or duplicated (ids of
# the last snapshot exactly 0..N-1); energy only dissipated.
name: fragmentation_2d
dimension: 2
spacing: 0.01
end_time: 0.8
output_interval: 0.05
walls:
  - {type: tank, min: [0, 0], max: [1.2, 0.8]}
fluid:
  - {min: [0.55, 0.3], max: [0.6, 0.4]}
probes:
  - {name: fluid, type: energy}
