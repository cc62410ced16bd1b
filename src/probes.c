#include "mps_probes.h"
#include "mps_kernel.h"

PetscErrorCode MpsProbesEvaluate(MPI_Comm comm, const MpsScene *sc, const MpsOperatorConstants *k, const MpsParticles *P, PetscReal value[])
{
  const PetscInt  np = sc->nprobe, up = sc->dim - 1;
  const PetscReal half = 0.5 * sc->l0, m = sc->rho * PetscPowRealInt(sc->l0, sc->dim);
  PetscReal      *sum, *mx;

  PetscFunctionBegin;
  if (!np) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscCalloc2(2 * np, &sum, np, &mx));
  for (PetscInt q = 0; q < np; q++) mx[q] = -PETSC_MAX_REAL;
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
      case MPS_PROBE_GAUGE: { /* column of fluid within l0/2 of the station */
        PetscBool in = (PetscBool)(P->kind[i] == MPS_FLUID);
        for (PetscInt d = 0; d < up && in; d++) in = (PetscBool)(PetscAbsReal(x[d] - pr->at[d]) <= half);
        if (in) mx[q] = PetscMax(mx[q], x[up] + half);
      } break;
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
  for (PetscInt q = 0; q < np; q++) {
    const MpsProbeType t = sc->probe[q].type;
    if (t == MPS_PROBE_PRESSURE) value[q] = sum[2 * q + 1] > 0 ? sum[2 * q] / sum[2 * q + 1] : 0;
    else if (t == MPS_PROBE_ENERGY || t == MPS_PROBE_KINETIC) value[q] = sum[2 * q];
    else value[q] = mx[q] > -PETSC_MAX_REAL ? mx[q] : NAN;
  }
  PetscCall(PetscFree2(sum, mx));
  PetscFunctionReturn(PETSC_SUCCESS);
}
