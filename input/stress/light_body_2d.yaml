# Stress case (c): a light box (density 150 kg/m^3, mass 0.75 kg/m against a
# heave added mass of about 4 kg/m) released 2 cm below its floating
# position pops up. Plain explicit coupling meets the added-mass
# instability; the stabilised coupling (bodies_0_added_mass) should not.
# Pass: the run finishes, no particle lost, and the box settles within
# 0.5 l0 of its floating position z = 0.2 + 0.025 - draft (0.2175 here) with
# |roll| < 10 deg. scripts/stress maps densities 100, 150, 300 and 2500
# (which sinks and must rest on the bed, z = 0.025) with and without the
# stabilised coupling; it requires the pass of the plain coupling at 300 and
# 2500 (a draft of 1.5 l0 or more), and reports the rest.
name: light_body_2d
dimension: 2
spacing: 0.01
viscosity: 1.0e-6
end_time: 1.5
output_interval: 0.05
dt_max: 1.0e-3
walls:
  - {type: tank, min: [0, 0], max: [0.8, 0.5]}
fluid:
  - {min: [0, 0], max: [0.8, 0.2]}
bodies:
  - name: box
    type: box
    min: [0.3, 0.1725]                # floating position 0.1925 .. 0.2425, 2 cm lower
    max: [0.4, 0.2225]
    density: 150
    added_mass: 4.0                   # the stabilised coupling; scripts/stress also runs 0
damping:
  - {from: 0.15, to: 0.0, rate: 10}
  - {from: 0.65, to: 0.8, rate: 10}
