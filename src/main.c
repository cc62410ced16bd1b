/* mpsfloat: mpiexec -n N mpsfloat -scene FILE.yaml -output_dir DIR [options] */
#include "mps_sim.h"
#include "mps_log.h"
#include "mps_h5.h"
#include <sys/resource.h>

static PetscErrorCode Run(int argc, char **argv, int *status)
{
  char      scene[PETSC_MAX_PATH_LEN] = "", outdir[PETSC_MAX_PATH_LEN] = "", restart[PETSC_MAX_PATH_LEN] = "";
  PetscBool set, help, overwrite, has_restart;
  MpsSim    sim;
  double    t0 = MPI_Wtime();
  struct rusage u;

  PetscFunctionBegin;
  getrusage(RUSAGE_SELF, &u);
  PetscCall(PetscOptionsHasHelp(NULL, &help));
  if (help) {
    PetscCall(MpsSceneHelp(PETSC_COMM_WORLD));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  PetscCall(PetscOptionsGetString(NULL, NULL, "-scene", scene, sizeof(scene), &set));
  PetscCheck(set && scene[0], PETSC_COMM_SELF, PETSC_ERR_USER, "missing option -scene FILE.yaml (see -help)");
  PetscCall(PetscOptionsGetString(NULL, NULL, "-output_dir", outdir, sizeof(outdir), &set));
  PetscCheck(set && outdir[0], PETSC_COMM_SELF, PETSC_ERR_USER, "missing option -output_dir DIR (see -help)");
  PetscCall(PetscOptionsHasName(NULL, NULL, "-overwrite", &overwrite));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-restart", restart, sizeof(restart), &has_restart));
  PetscCall(MpsSimInstallSignals());
  PetscCall(MpsLogRegister());
  MpsHeapSetUp();
  PetscCall(MpsSimCreate(PETSC_COMM_WORLD, scene, outdir, overwrite, has_restart ? restart : NULL, &sim));
  sim.setup_time = MPI_Wtime() - t0;
  for (int i = 0; i < argc; i++) { /* JSON-safe: quotes and backslashes dropped */
    size_t n = strlen(sim.command);
    for (const char *c = argv[i]; *c && n + 2 < sizeof(sim.command); c++)
      if (*c != '"' && *c != '\\') sim.command[n++] = *c;
    if (n + 2 < sizeof(sim.command) && i + 1 < argc) sim.command[n++] = ' ';
    sim.command[n] = 0;
  }
  sim.rss0       = 1024.0 * (double)u.ru_maxrss;
  PetscCall(MpsSimRun(&sim));
  *status = !strcmp(sim.status, "ok") ? 0 : !strcmp(sim.status, "interrupted") ? 3 : 2;
  PetscCall(MpsSimDestroy(&sim));
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  int            status = 0;
  PetscErrorCode ierr;
  PetscBool      trace;

  MpsH5BeforeInit();
  PetscCall(PetscInitialize(&argc, &argv, NULL, "mpsfloat: MPS solver for violent free-surface flow. Scene keys are listed after the PETSc options.\n"));
  /* Input errors are reported as one clean line; -traceback keeps PETSc's trace. */
  PetscCall(PetscOptionsHasName(NULL, NULL, "-traceback", &trace));
  if (!trace) PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  ierr = Run(argc, argv, &status);
  if (!trace) PetscCall(PetscPopErrorHandler());
  if (ierr) {
    const char *text;
    char       *specific;
    PetscMPIInt rank;
    /* input and output-directory errors are found by every rank alike: exit
     * cleanly; anything else may have left ranks behind, so abort */
    const PetscBool collective = (PetscBool)(ierr == PETSC_ERR_USER || ierr == PETSC_ERR_FILE_OPEN || ierr == PETSC_ERR_FILE_WRITE);
    MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
    PetscErrorMessage(ierr, &text, &specific);
    if (rank == 0 || !collective) fprintf(stderr, "mpsfloat: error: %s\n", specific && specific[0] ? specific : text);
    if (!collective) MPI_Abort(PETSC_COMM_WORLD, 1);
    PetscFinalize();
    return 1;
  }
  PetscCall(PetscFinalize());
  return status;
}
