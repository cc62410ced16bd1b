# nested aliases of empty maps: 9^10 visits that set nothing
dimension: 2
spacing: 0.01
end_time: 0.01
petsc:
  l0: &m0 {}
  l1: &m1 {k0: *m0, k1: *m0, k2: *m0, k3: *m0, k4: *m0, k5: *m0, k6: *m0, k7: *m0, k8: *m0}
  l2: &m2 {k0: *m1, k1: *m1, k2: *m1, k3: *m1, k4: *m1, k5: *m1, k6: *m1, k7: *m1, k8: *m1}
  l3: &m3 {k0: *m2, k1: *m2, k2: *m2, k3: *m2, k4: *m2, k5: *m2, k6: *m2, k7: *m2, k8: *m2}
  l4: &m4 {k0: *m3, k1: *m3, k2: *m3, k3: *m3, k4: *m3, k5: *m3, k6: *m3, k7: *m3, k8: *m3}
  l5: &m5 {k0: *m4, k1: *m4, k2: *m4, k3: *m4, k4: *m4, k5: *m4, k6: *m4, k7: *m4, k8: *m4}
  l6: &m6 {k0: *m5, k1: *m5, k2: *m5, k3: *m5, k4: *m5, k5: *m5, k6: *m5, k7: *m5, k8: *m5}
  l7: &m7 {k0: *m6, k1: *m6, k2: *m6, k3: *m6, k4: *m6, k5: *m6, k6: *m6, k7: *m6, k8: *m6}
  l8: &m8 {k0: *m7, k1: *m7, k2: *m7, k3: *m7, k4: *m7, k5: *m7, k6: *m7, k7: *m7, k8: *m7}
  l9: &m9 {k0: *m8, k1: *m8, k2: *m8, k3: *m8, k4: *m8, k5: *m8, k6: *m8, k7: *m8, k8: *m8}
  l10: &m10 {k0: *m9, k1: *m9, k2: *m9, k3: *m9, k4: *m9, k5: *m9, k6: *m9, k7: *m9, k8: *m9}
walls:
  - {type: tank, min: [0, 0], max: [0.2, 0.2]}
fluid:
  - {min: [0, 0], max: [0.1, 0.1]}
