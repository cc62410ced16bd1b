#include "mps_log.h"
#if defined(__GLIBC__)
  #include <malloc.h>
#endif

static const char   *names[MPS_PH_COUNT] = {"Neighbours", "HaloMigrate", "PPEAssembly", "PPESolve", "Output", "Explicit", "NumberDensity", "PressureGrad", "RigidBodies"};
static PetscLogEvent events[MPS_PH_COUNT];
static double        started[MPS_PH_COUNT], total[MPS_PH_COUNT];

PetscErrorCode MpsLogRegister(void)
{
  PetscClassId cls;

  PetscFunctionBegin;
  PetscCall(PetscClassIdRegister("mpsfloat", &cls));
  for (int i = 0; i < MPS_PH_COUNT; i++) PetscCall(PetscLogEventRegister(names[i], cls, &events[i]));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsPhaseBegin(MpsPhase ph)
{
  PetscFunctionBegin;
  started[ph] = MPI_Wtime();
  PetscCall(PetscLogEventBegin(events[ph], 0, 0, 0, 0));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsPhaseEnd(MpsPhase ph)
{
  PetscFunctionBegin;
  PetscCall(PetscLogEventEnd(events[ph], 0, 0, 0, 0));
  total[ph] += MPI_Wtime() - started[ph];
  PetscFunctionReturn(PETSC_SUCCESS);
}

double      MpsPhaseSeconds(MpsPhase ph) { return total[ph]; }
const char *MpsPhaseName(MpsPhase ph) { return names[ph]; }
void        MpsPhaseReset(void)
{
  for (int i = 0; i < MPS_PH_COUNT; i++) total[i] = 0;
}

void MpsHeapSetUp(void)
{
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 1 << 18); /* fixed: no dynamic threshold that grows past our arrays */
  mallopt(M_MMAP_MAX, 1 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 22);
#endif
}
