# 2D dam break of Koshizuka & Oka (1996): a water column L = 0.146 m wide and
# 2L high collapses in a tank 4L wide. Reference fronts: ../shared/reference/
# (Martin & Moyce 1952; K&O 1996 experiment). Finer: -spacing 0.002.
name: dam_break_2d
description: Koshizuka & Oka (1996) dam break, column 0.146 x 0.292 m, tank 0.584 m
dimension: 2
spacing: 0.004          # l0 [m]
density: 1000
gravity: [0, -9.81]
viscosity: 0            # inviscid, as in the source paper
end_time: 0.7           # front hits the far wall at 0.26 s; the run-up overturns by 0.6 s.
                        # Later, spray flies over the 0.4 m walls and leaves the domain,
                        # which stops the run (raise walls_0_max to go on).
output_interval: 0.02
courant: 0.2
dt_max: 1.0e-3
radius_n: 2.1           # number density and gradient [l0]
radius_lap: 3.1         # Laplacian [l0]
walls:
  - type: tank
    min: [0, 0]
    max: [0.584, 0.4]   # interior of the tank
    wall_layers: 1
    dummy_layers: 3
fluid:
  - min: [0, 0]
    max: [0.146, 0.292]
probes:
  - {name: front, type: front, axis: 0}
  - {name: wall, type: pressure, at: [0.584, 0.016]}   # far wall, near the bed
  - {name: column, type: gauge, at: [0.006]}             # residual column at the back wall
  - {name: fluid, type: energy}                          # kinetic + potential [J/m]
