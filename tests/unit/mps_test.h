#pragma once
/* cmocka under MPI: every rank runs the tests; the failure count is reduced
 * so that every rank (and ctest) agrees. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include "mps_compat.h"

/* A PETSc call inside a void cmocka test. */
#define T(call) assert_int_equal((int)(call), 0)

/* |a - b| <= tol in double precision (cmocka's assert_float_equal casts its
 * arguments, unparenthesised, to float and passes within float rounding). */
#define assert_real_equal(a, b, tol) mps_assert_real_equal((double)(a), (double)(b), (double)(tol), #a, __FILE__, __LINE__)
static inline void mps_assert_real_equal(double a, double b, double tol, const char *expr, const char *file, int line)
{
  if (!(fabs(a - b) <= tol)) {
    print_error("%s = %.17g, expected %.17g within %g\n", expr, a, b, tol);
    _fail(file, line);
  }
}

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
