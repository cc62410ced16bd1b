"""A semaphore left taken by a killed run does not hang the next one.

Open MPI's shared-file-pointer component `sm` names a POSIX semaphore after
the base name of every file it opens (/dev/shm/sem.OMPIO_<name>); a run
killed inside MPI_File_open left /dev/shm/sem.OMPIO_snap_00269.h5.tmp taken,
and the next run to write its snapshot 269 waited on it for ever (session 15).
The solver leaves that component out (src/h5io.c). Here a taken semaphore is
planted for the first snapshot's temporary file: with the component forced
back on the run hangs (the planted lock bites), without it the run finishes
at 1 and 2 ranks and writes its snapshots, and nothing is left in /dev/shm."""
import os, shutil, signal, subprocess, sys
from mpsrun import EXE, MPIEXEC, ROOT, check

SHM = "/dev/shm"
SEM = os.path.join(SHM, "sem.OMPIO_snap_00000.h5.tmp")
CMD = ["-scene", os.path.join(ROOT, "input/dam_break_2d.yaml"), "-spacing", "0.016", "-end_time", "0.02",
       "-output_interval", "0.01", "-quiet", "-overwrite"]

r = subprocess.run([MPIEXEC, "--version"], capture_output=True, text=True)
version = r.stdout + r.stderr
if not ("Open MPI" in version or "OpenRTE" in version) or not os.path.isdir(SHM):
    print("SKIP: not Open MPI on Linux")
    sys.exit(0)


def mps(n, out, env=None, timeout=60):
    shutil.rmtree(out, ignore_errors=True)
    p = subprocess.Popen([MPIEXEC, "-n", str(n), EXE, "-output_dir", out] + CMD, stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL, env={**os.environ, **(env or {})}, start_new_session=True)
    try:
        return p.wait(timeout=timeout)
    except subprocess.TimeoutExpired:   # the whole group: a hung rank must not outlive the test
        os.killpg(p.pid, signal.SIGKILL)
        p.wait()
        return None


ok = True
with open(SEM, "wb") as f:   # a glibc named semaphore of value 0: taken
    f.write(bytes(32))
try:
    rc = mps(1, os.path.abspath("lock_forced"), {"OMPI_MCA_sharedfp": "sm"}, timeout=15)
    ok &= check(rc is None, f"with sharedfp sm forced, the planted semaphore hangs the run (rc {rc}: None = timed out)")
    for n in (1, 2):
        out = os.path.abspath(f"lock_np{n}")
        rc = mps(n, out)
        snaps = sorted(f for f in os.listdir(out) if f.startswith("snap_")) if os.path.isdir(out) else []
        ok &= check(rc == 0 and snaps == ["snap_00000.h5", "snap_00001.h5", "snap_00002.h5"],
                    f"np{n}: finishes past the planted semaphore (rc {rc}), snapshots {snaps}")
    left = sorted(f for f in os.listdir(SHM) if f.startswith("sem.OMPIO_") and f != os.path.basename(SEM))
    ok &= check(not left, f"no semaphore of ours left in {SHM} ({left})")
finally:
    os.remove(SEM)
sys.exit(0 if ok else 1)
