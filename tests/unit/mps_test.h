#pragma once
/* cmocka under MPI: every rank runs the tests; the failure count is reduced
 * so that every rank (and ctest) agrees. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include "mps_compat.h"

/* A PETSc call inside a void cmocka test. */
#define T(call) assert_int_equal((int)(call), 0)

#define MPS_TEST_MAIN(tests) \
  int main(int argc, char **argv) \
  { \
    int failed, any; \
    if (PetscInitialize(&argc, &argv, NULL, NULL)) return 1; \
    failed = cmocka_run_group_tests(tests, NULL, NULL); \
    MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, PETSC_COMM_WORLD); \
    if (PetscFinalize()) return 1; \
    return any ? 1 : 0; \
  }
