"""scripts/plot turns an output directory into PNG figures (time series,
snapshots coloured by pressure or speed) and, when asked, a GIF."""
import os, subprocess, sys
from mpsrun import ROOT, run, check

out = os.path.abspath("phys_plot")
run("tests/data/tiny_tank.yaml", out, 2, "-end_time", 0.02, "-output_interval", 0.005)
ok = True
for field, gif in (("pressure", True), ("speed", False)):
    cmd = [sys.executable, os.path.join(ROOT, "scripts", "plot.py"), out, "--field", field] + (["--gif"] if gif else [])
    r = subprocess.run(cmd, capture_output=True, text=True)
    print(r.stdout, r.stderr[-1500:])
    files = ["series.png", f"snapshots_{field}.png"] + ([f"animation_{field}.gif"] if gif else [])
    for f in files:
        p = os.path.join(out, "plots", f)
        head = open(p, "rb").read(8) if os.path.exists(p) else b""
        ok &= check(r.returncode == 0 and head[:4] in (b"\x89PNG", b"GIF8"), f"{f} written")
sys.exit(0 if ok else 1)
