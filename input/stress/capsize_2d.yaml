# Stress case (e): capsizing. A box hull (0.2 x 0.1 m, density 500) with
# its centre of gravity 0.1 m above its deck (a heavy superstructure:
# GM = KB + BM - KG = 0.092 - 0.2 = -0.108 m) released with 10 deg of heel
# turns over and floats upside down. (With the centre of gravity on the deck,
# GM = -0.008 m, the hull only lolls to about 14 deg: measured at l0 = 10 mm.)
# Pass: the run finishes, no particle lost, roll passes 150 deg without a
# jump (continuous past 180 if it goes there: steps below 10 deg per row).
name: capsize_2d
dimension: 2
spacing: 0.01
viscosity: 1.0e-6
end_time: 3.0
output_interval: 0.05
dt_max: 1.0e-3
walls:
  - {type: tank, min: [0, 0], max: [1.0, 0.6]}
fluid:
  - {min: [0, 0], max: [1.0, 0.3]}
bodies:
  - name: hull
    type: box
    min: [0.4, 0.25]
    max: [0.6, 0.35]
    density: 500
    cog: [0.5, 0.45]
    heel: 10
damping:
  - {from: 0.2, to: 0.0, rate: 10}
  - {from: 0.8, to: 1.0, rate: 10}
