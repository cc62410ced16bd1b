"""mps_ppe_floor, the benchmarks' cost floor: its lattice matrix has exactly
the nonzeros of the MPS stencil inside r_e (counted here independently), in
2D and 3D, and one CG + GAMG solve of it converges to the solver's
tolerance, on 1 and 2 ranks."""
import itertools, json, os, subprocess, sys
import numpy as np
from mpsrun import EXE, MPIEXEC, check

FLOOR = os.path.join(os.path.dirname(EXE), "mps_ppe_floor")


def stencil_nonzeros(m, re):
    """1 (the diagonal) + the lattice points within re of each point, inside the lattice."""
    R = int(np.floor(re))
    offs = [o for o in itertools.product(range(-R, R + 1), repeat=len(m)) if 0 < np.dot(o, o) < re * re]
    grid = np.stack(np.meshgrid(*[np.arange(k) for k in m], indexing="ij"), -1).reshape(-1, len(m))
    total = len(grid)
    for o in offs:
        q = grid + np.array(o)
        total += int(np.sum(np.all((q >= 0) & (q < np.array(m)), axis=1)))
    return total


def floor(np_, *opts):
    cmd = [MPIEXEC, "-n", str(np_), FLOOR, "-repeat", "2"] + [str(o) for o in opts]
    print("$", " ".join(cmd), flush=True)
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(r.stdout[-2000:] + r.stderr[-2000:])
        raise SystemExit(f"FAIL: mps_ppe_floor exited with {r.returncode}")
    return json.loads([l for l in r.stdout.splitlines() if l.startswith("{")][-1])


ok = True
for dim, opts, m in ((2, ["-nx", 23, "-ny", 17], (23, 17)), (3, ["-dim", 3, "-nx", 9, "-ny", 8, "-nz", 7], (9, 8, 7)),
                     (3, ["-dim", 3, "-n", 1000], (10, 10, 10))):
    want = stencil_nonzeros(m, 3.1)
    for np_ in (1, 2):
        r = floor(np_, *opts)
        tag = f"{dim}D {'x'.join(map(str, m))}, {np_} rank{'s' if np_ > 1 else ''}"
        ok &= check(r["dim"] == dim and [r["nx"], r["ny"], r["nz"]] == list(m) + [1] * (3 - len(m))
                    and r["unknowns"] == int(np.prod(m)), f"{tag}: the lattice asked for ({r['unknowns']} unknowns)")
        ok &= check(r["nonzeros"] == want, f"{tag}: {r['nonzeros']:.0f} nonzeros, the stencil's {want}")
        ok &= check(r["converged_reason"] == "CONVERGED_RTOL" and r["rel_residual"] <= 1e-8,
                    f"{tag}: converged in {r['its']} iterations, relative residual {r['rel_residual']:.2e}")
for bad, key in ((["-dim", 4], "-dim must be 2 or 3"), (["-nz", 5], "-nz needs -dim 3")):
    r = subprocess.run([MPIEXEC, "-n", "1", FLOOR] + [str(o) for o in bad], capture_output=True, text=True)
    ok &= check(r.returncode != 0 and key in r.stdout + r.stderr, f"{' '.join(map(str, bad))}: refused ('{key}')")
sys.exit(0 if ok else 1)
