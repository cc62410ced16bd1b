# Stress case (a): the dam break with the time step limited only by the
# Courant number (dt_max large); scripts/stress sweeps -courant.
# Pass at a Courant number: the run finishes, no particle lost, mechanical
# energy never rises above its initial value by more than 1 % of the energy
# available, and the front stays within 0.1 (RMS of Z = x/L) of the run at
# the smallest Courant number.
name: courant_dam_break_2d
dimension: 2
spacing: 0.008
end_time: 0.6
output_interval: 0.05
courant: 0.2
dt_max: 0.01
walls:
  - {type: tank, min: [0, 0], max: [0.584, 0.4]}
fluid:
  - {min: [0, 0], max: [0.146, 0.292]}
probes:
  - {name: front, type: front, axis: 0}
  - {name: fluid, type: energy}
