#pragma once
/* PETSc 3.18 predates PETSC_SUCCESS (3.19); the code is written for both. */
#include <petscsys.h>
#ifndef PETSC_SUCCESS
  #define PETSC_SUCCESS 0
#endif
