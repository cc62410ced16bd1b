#include "mps_h5.h"
#include <stdlib.h>

/* Open MPI's shared-file-pointer component `sm` guards each MPI-IO file with a
 * POSIX semaphore named after the file's base name alone (/dev/shm/sem.OMPIO_<name>):
 * a run killed while opening snap_00269.h5.tmp leaves it taken, and any later
 * run on the machine hangs for good when it writes its own snapshot 269.
 * HDF5 here never uses shared file pointers, so the component is left out,
 * unless the user has chosen the components (their OMPI_MCA_sharedfp stays). */
void MpsH5BeforeInit(void)
{
  setenv("OMPI_MCA_sharedfp", "^sm", 0);
}

PetscErrorCode MpsH5Create(MPI_Comm comm, const char path[], hid_t *file)
{
  hid_t fapl;

  PetscFunctionBegin;
  MpsH5Call(fapl = H5Pcreate(H5P_FILE_ACCESS));
  MpsH5Call(H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL));
  *file = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  MpsH5Call(H5Pclose(fapl));
  PetscCheck(*file >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot create '%s'", path);
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsH5Open(MPI_Comm comm, const char path[], hid_t *file)
{
  hid_t fapl;

  PetscFunctionBegin;
  MpsH5Call(fapl = H5Pcreate(H5P_FILE_ACCESS));
  MpsH5Call(H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL));
  H5E_BEGIN_TRY { *file = H5Fopen(path, H5F_ACC_RDONLY, fapl); }
  H5E_END_TRY;
  MpsH5Call(H5Pclose(fapl));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsH5WriteSlice(hid_t file, const char *name, hid_t type, hsize_t nglob, hsize_t off, hsize_t nloc, hsize_t ncomp, const void *data)
{
  hsize_t gdims[2] = {nglob, ncomp}, ldims[2] = {nloc, ncomp}, start[2] = {off, 0};
  hid_t   fs, ms, ds, dx;

  PetscFunctionBegin;
  const int rank = ncomp > 1 ? 2 : 1;
  MpsH5Call(fs = H5Screate_simple(rank, gdims, NULL));
  MpsH5Call(ms = H5Screate_simple(rank, ldims, NULL));
  MpsH5Call(ds = H5Dcreate2(file, name, type, fs, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (nloc) MpsH5Call(H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, ldims, NULL));
  else {
    MpsH5Call(H5Sselect_none(fs));
    MpsH5Call(H5Sselect_none(ms));
  }
  if (nglob) { /* an empty dataset has no storage to write */
    MpsH5Call(dx = H5Pcreate(H5P_DATASET_XFER));
    MpsH5Call(H5Pset_dxpl_mpio(dx, H5FD_MPIO_COLLECTIVE));
    MpsH5Call(H5Dwrite(ds, type, ms, fs, dx, data));
    MpsH5Call(H5Pclose(dx));
  }
  MpsH5Call(H5Dclose(ds));
  MpsH5Call(H5Sclose(ms));
  MpsH5Call(H5Sclose(fs));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsH5ReadSlice(hid_t file, const char *path, const char *name, hid_t type, hsize_t nglob, hsize_t off, hsize_t nloc, hsize_t ncomp, void *data)
{
  hsize_t dims[2] = {0, 0}, ldims[2] = {nloc, ncomp}, start[2] = {off, 0};
  hid_t   fs, ms, ds, dx;
  int     nd;

  PetscFunctionBegin;
  H5E_BEGIN_TRY { ds = H5Dopen2(file, name, H5P_DEFAULT); }
  H5E_END_TRY;
  PetscCheck(ds >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "checkpoint '%s': dataset '%s' missing (damaged or not a checkpoint)", path, name);
  MpsH5Call(fs = H5Dget_space(ds));
  nd = H5Sget_simple_extent_dims(fs, dims, NULL);
  PetscCheck(nd == (ncomp > 1 ? 2 : 1) && dims[0] == nglob && (ncomp == 1 || dims[1] == ncomp), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "checkpoint '%s': dataset '%s' has the wrong shape", path, name);
  MpsH5Call(ms = H5Screate_simple(nd, ldims, NULL));
  if (nloc) MpsH5Call(H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, ldims, NULL));
  else {
    MpsH5Call(H5Sselect_none(fs));
    MpsH5Call(H5Sselect_none(ms));
  }
  herr_t st = 0;
  MpsH5Call(dx = H5Pcreate(H5P_DATASET_XFER));
  MpsH5Call(H5Pset_dxpl_mpio(dx, H5FD_MPIO_COLLECTIVE));
  if (nglob) {
    H5E_BEGIN_TRY { st = H5Dread(ds, type, ms, fs, dx, data); }
    H5E_END_TRY;
  }
  PetscCheck(st >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "checkpoint '%s': cannot read dataset '%s' (truncated or damaged)", path, name);
  MpsH5Call(H5Pclose(dx));
  MpsH5Call(H5Sclose(ms));
  MpsH5Call(H5Sclose(fs));
  MpsH5Call(H5Dclose(ds));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsH5WriteAttr(hid_t file, const char *name, hid_t type, hsize_t n, const void *data)
{
  hid_t as, at;

  PetscFunctionBegin;
  MpsH5Call(as = n > 1 ? H5Screate_simple(1, &n, NULL) : H5Screate(H5S_SCALAR));
  MpsH5Call(at = H5Acreate2(file, name, type, as, H5P_DEFAULT, H5P_DEFAULT));
  MpsH5Call(H5Awrite(at, type, data));
  MpsH5Call(H5Aclose(at));
  MpsH5Call(H5Sclose(as));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsH5ReadAttr(hid_t file, const char *path, const char *name, hid_t type, hsize_t n, void *data)
{
  hid_t   at, as;
  hssize_t np;

  PetscFunctionBegin;
  H5E_BEGIN_TRY { at = H5Aopen(file, name, H5P_DEFAULT); }
  H5E_END_TRY;
  PetscCheck(at >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "checkpoint '%s': attribute '%s' missing (damaged or not a checkpoint)", path, name);
  MpsH5Call(as = H5Aget_space(at));
  np = H5Sget_simple_extent_npoints(as);
  PetscCheck(np == (hssize_t)n, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "checkpoint '%s': attribute '%s' has %lld values, expected %lld", path, name, (long long)np, (long long)n);
  MpsH5Call(H5Aread(at, type, data));
  MpsH5Call(H5Sclose(as));
  MpsH5Call(H5Aclose(at));
  PetscFunctionReturn(PETSC_SUCCESS);
}
