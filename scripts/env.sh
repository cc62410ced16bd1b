# Shared set-up for the scripts: sourced, not run.
# Open MPI refuses to run as root unless told twice; CI containers run as root.
if [ "$(id -u)" = 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
# Oversubscription lets the 2-rank tests run on machines with fewer cores.
export OMPI_MCA_rmaps_base_oversubscribe=1
MPS_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
MPS_BUILD="${MPS_BUILD:-$MPS_ROOT/build}"

# The first python3 on PATH may lack Debian's numpy/h5py/matplotlib.
mps_find_python() {
  for py in /usr/bin/python3 python3; do
    if command -v "$py" >/dev/null 2>&1 &&
       "$py" -c 'import numpy, h5py, matplotlib' >/dev/null 2>&1; then
      command -v "$py"; return 0
    fi
  done
  echo "error: no python3 with numpy, h5py and matplotlib; install python3-numpy python3-h5py python3-matplotlib" >&2
  return 1
}
