# A closed box full of water: no free surface, so the PPE without the
# compressibility term would be singular.
name: closed_tank
dimension: 2
spacing: 0.01
end_time: 0.01
walls:
  - {type: tank, min: [0, 0], max: [0.1, 0.1], open_top: false}
fluid:
  - {min: [0, 0], max: [0.1, 0.1]}
