# A piston (a box wall) driven by a time series from series_wall.csv.
dimension: 2
spacing: 0.01
end_time: 0.5
output_interval: 0.05
walls:
  - {type: tank, min: [0, 0], max: [0.5, 0.3]}
  - {type: box, min: [0.02, 0.0], max: [0.04, 0.28], motion: series, series_file: series_wall.csv, series_dof: sway}
fluid:
  - {min: [0.04, 0], max: [0.5, 0.15]}
