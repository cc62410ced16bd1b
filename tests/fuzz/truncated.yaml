# 2D dam break of Koshizuka & Oka (1996): a water column L = 0.146 m wide and
# 2L high collapses in a tank 4L wide. Reference fronts: ../shared/reference/
# (Martin & Moyce 1952; K&O 1996 experiment). Finer: -spacing 0.002.
name: dam_break_2d
description: Koshizuka & Oka (1996) dam break, column 0.146 x 0.292 m, tank 0.584 m
dimension: 2
spacing: 0.004          # l0 [m]
density: 1000
gravity: [0,