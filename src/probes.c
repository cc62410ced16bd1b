#include "mps_probes.h"
#include "mps_kernel.h"

/* A gauge that reads the water's volume under a window (else the highest particle at its station). */
static inline PetscBool VolumeGauge(const MpsProbe *pr)
{
  return (PetscBool)(pr->type == MPS_PROBE_GAUGE && pr->width > 0);
}

PetscErrorCode MpsProbesEvaluate(MPI_Comm comm, const MpsScene *sc, const MpsOperatorConstants *k, const MpsParticles *P, PetscReal value[])
{
  const PetscInt  np = sc->nprobe, up = sc->dim - 1;
  const PetscReal half = 0.5 * sc->l0, vol = PetscPowRealInt(sc->l0, sc->dim), m = sc->rho * vol;
  PetscReal      *sum, *mx, *lo, *bed;
  PetscBool       volume = PETSC_FALSE;

  PetscFunctionBegin;
  if (!np) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscCalloc4(2 * np, &sum, np, &mx, np, &lo, np, &bed));
  for (PetscInt q = 0; q < np; q++) {
    mx[q]  = -PETSC_MAX_REAL;
    lo[q]  = PETSC_MAX_REAL;
    bed[q] = -PETSC_MAX_REAL;
    volume = (PetscBool)(volume || VolumeGauge(&sc->probe[q]));
  }
  for (PetscInt i = 0; i < P->nown; i++) {
    const PetscReal *x = &P->x[3 * i];
    for (PetscInt q = 0; q < np; q++) {
      const MpsProbe *pr = &sc->probe[q];
      switch (pr->type) {
      case MPS_PROBE_PRESSURE: {
        if (P->kind[i] == MPS_DUMMY) break;
        const PetscReal w = MpsKernelW(PetscSqrtReal(MpsDist2(x, pr->at)), k->re_n);
        sum[2 * q] += w * P->p[i];
        sum[2 * q + 1] += w;
      } break;
      case MPS_PROBE_GAUGE:
        if (P->kind[i] != MPS_FLUID) break;
        if (pr->width > 0) { /* water volume under a triangular window, and its lowest particle */
          PetscReal w = 1;
          for (PetscInt d = 0; d < up; d++) w *= PetscMax(0, 1 - PetscAbsReal(x[d] - pr->at[d]) / pr->width);
          if (w > 0) {
            sum[2 * q] += w * vol;
            lo[q] = PetscMin(lo[q], x[up] - half);
          }
        } else { /* the highest fluid particle within l0/2 of the station */
          PetscBool in = PETSC_TRUE;
          for (PetscInt d = 0; d < up && in; d++) in = (PetscBool)(PetscAbsReal(x[d] - pr->at[d]) <= half);
          if (in) mx[q] = PetscMax(mx[q], x[up] + half);
        }
        break;
      case MPS_PROBE_FRONT: /* leading edge of the connected fluid (spray excluded) */
        if (P->kind[i] == MPS_FLUID && P->n[i] >= 0.5 * k->n0) mx[q] = PetscMax(mx[q], x[pr->axis] + half);
        break;
      case MPS_PROBE_ENERGY:
      case MPS_PROBE_KINETIC:
        if (P->kind[i] == MPS_FLUID) {
          const PetscReal *v = &P->v[3 * i];
          sum[2 * q] += 0.5 * m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
          if (pr->type == MPS_PROBE_ENERGY) sum[2 * q] -= m * (sc->g[0] * x[0] + sc->g[1] * x[1] + sc->g[2] * x[2]);
        }
        break;
      }
    }
  }
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, sum, 2 * np, MPIU_REAL, MPI_SUM, comm));
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, mx, np, MPIU_REAL, MPI_MAX, comm));
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, lo, np, MPIU_REAL, MPI_MIN, comm));
  if (volume) { /* the bed: the top of the highest wall particle under the window whose centre lies at least l0/4
                 * below the lowest fluid particle's (a side wall's particle beside the first row does not count;
                 * fluid the clamp put on the bed does not hide it). The lowest fluid particle alone sits up to l0/2
                 * low where the first row settles towards the wall, and the gauge would read that low. Without a
                 * wall below, that particle. */
    for (PetscInt i = 0; i < P->nown; i++) {
      const PetscReal *x = &P->x[3 * i];
      if (P->kind[i] != MPS_WALL) continue;
      for (PetscInt q = 0; q < np; q++) {
        const MpsProbe *pr = &sc->probe[q];
        PetscBool       in = (PetscBool)(VolumeGauge(pr) && x[up] <= lo[q] + 0.25 * sc->l0);
        for (PetscInt d = 0; d < up && in; d++) in = (PetscBool)(PetscAbsReal(x[d] - pr->at[d]) < pr->width);
        if (in) bed[q] = PetscMax(bed[q], x[up] + half);
      }
    }
    PetscCall(MPIU_Allreduce(MPI_IN_PLACE, bed, np, MPIU_REAL, MPI_MAX, comm));
  }
  for (PetscInt q = 0; q < np; q++) {
    const MpsProbe *pr = &sc->probe[q];
    if (pr->type == MPS_PROBE_PRESSURE) value[q] = sum[2 * q + 1] > 0 ? sum[2 * q] / sum[2 * q + 1] : 0;
    else if (pr->type == MPS_PROBE_ENERGY || pr->type == MPS_PROBE_KINETIC) value[q] = sum[2 * q];
    else if (VolumeGauge(pr)) value[q] = lo[q] < PETSC_MAX_REAL ? (bed[q] > -PETSC_MAX_REAL ? bed[q] : lo[q]) + sum[2 * q] / PetscPowRealInt(pr->width, up) : NAN;
    else value[q] = mx[q] > -PETSC_MAX_REAL ? mx[q] : NAN;
  }
  PetscCall(PetscFree4(sum, mx, lo, bed));
  PetscFunctionReturn(PETSC_SUCCESS);
}
