# Stress case (b): violent impact. A column twice as tall as the K&O one
# (0.146 x 0.584 m) hits the far wall at about 3.4 m/s and overturns.
# Pass: the run finishes; no particle lost; energy only dissipated (rise
# below 1 % of the energy available); the impact pressure on the far wall
# (its 2 ms average: a single probe of MPS pressure spikes) is finite and
# of the order of rho u^2 (between 0.5 and 20 rho g H).
name: impact_2d
dimension: 2
spacing: 0.008
end_time: 0.6
output_interval: 0.02
walls:
  - {type: tank, min: [0, 0], max: [0.584, 1.2], wall_layers: 2}   # tall walls: the run-up reaches about 1 m;
                        # with one wall layer, water goes through the far wall at l0 = 16 mm
                        # (the run stops with that diagnosis: scripts/stress checks it)
fluid:
  - {min: [0, 0], max: [0.146, 0.584]}
probes:
  - {name: wall, type: pressure, at: [0.584, 0.016]}
  - {name: fluid, type: energy}
