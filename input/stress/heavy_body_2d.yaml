# Stress case (d): a heavy box (2.5 times the density of water) sinks and
# comes to rest on the bottom of a tank, held up by the body-wall contact.
# Pass: the run finishes; no particle lost; the box comes to rest on the
# bed (bottom within 0.5 l0 of it, speed below 1 cm/s at the end), upright.
name: heavy_body_2d
dimension: 2
spacing: 0.01
viscosity: 1.0e-6
end_time: 2.0
output_interval: 0.05
dt_max: 1.0e-3
walls:
  - {type: tank, min: [0, 0], max: [0.6, 0.45]}
fluid:
  - {min: [0, 0], max: [0.6, 0.25]}
bodies:
  - name: box
    type: box
    min: [0.25, 0.15]
    max: [0.35, 0.2]
    density: 2500
probes:
  - {name: fluid, type: energy}
