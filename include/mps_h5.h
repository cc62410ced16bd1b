#pragma once
#include "mps_compat.h"
/* Small wrappers of parallel HDF5 (negative return = failure): collective
 * slices of one global dataset, scalar attributes. */
#include <hdf5.h>

#define MpsH5Call(call) \
  do { \
    if ((call) < 0) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "HDF5 call failed: %s", #call); \
  } while (0)

/* Call before MPI_Init (PetscInitialize): MPI-IO settings read there. */
void MpsH5BeforeInit(void);
/* Creates (write) or opens (read) a file for collective access on comm;
 * *file < 0 when it cannot be opened. */
PetscErrorCode MpsH5Create(MPI_Comm, const char path[], hid_t *file);
PetscErrorCode MpsH5Open(MPI_Comm, const char path[], hid_t *file);
/* Rows [off, off + nloc) of an nglob x ncomp dataset, collectively. */
PetscErrorCode MpsH5WriteSlice(hid_t file, const char *name, hid_t type, hsize_t nglob, hsize_t off, hsize_t nloc, hsize_t ncomp, const void *data);
/* Reads rows [off, off + nloc); fails with a message naming the dataset when
 * it is missing or has another shape. */
PetscErrorCode MpsH5ReadSlice(hid_t file, const char *path, const char *name, hid_t type, hsize_t nglob, hsize_t off, hsize_t nloc, hsize_t ncomp, void *data);
PetscErrorCode MpsH5WriteAttr(hid_t file, const char *name, hid_t type, hsize_t n, const void *data);
PetscErrorCode MpsH5ReadAttr(hid_t file, const char *path, const char *name, hid_t type, hsize_t n, void *data);
