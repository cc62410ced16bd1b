# Stress case (f): flooding until the damaged hull sinks. A hollow box
# hull (0.2 x 0.1 m, shell 2 layers, 15 kg/m: intact draft 0.075 m) has an
# opening low in its right side; water floods in, the hull loses its
# buoyancy (its shell displaces about 12 kg/m) and sinks to the bottom,
# where the body-wall contact holds it.
# Pass: the run finishes, no particle lost, the hull ends on the bottom
# (its bottom within 1 l0 of the bed).
name: flooding_2d
dimension: 2
spacing: 0.01
viscosity: 1.0e-6
end_time: 4.0
output_interval: 0.05
dt_max: 1.0e-3
walls:
  - {type: tank, min: [0, 0], max: [0.8, 0.6]}
fluid:
  - {min: [0, 0], max: [0.8, 0.3]}
bodies:
  - name: hull
    type: box
    min: [0.3, 0.225]
    max: [0.5, 0.325]
    shell: 2
    mass: 15
    opening_side: right
    opening_bottom: 0.02
    opening_size: 0.03
