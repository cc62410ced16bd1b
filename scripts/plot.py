"""Figures from an mpsfloat output directory: time series of every probe and
body column, snapshots of the particles coloured by pressure or speed at
chosen times, and an animated GIF when asked (needs Pillow).
Usage: plot.py DIR [--out DIR] [--times t1,t2,...] [--field pressure|speed] [--gif]"""
import argparse, glob, os, sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def load_series(d):
    return np.genfromtxt(os.path.join(d, "series.csv"), delimiter=",", names=True)


def snapshots(d):
    out = []
    for f in sorted(glob.glob(os.path.join(d, "snap_*.h5"))):
        with h5py.File(f, "r") as h:
            out.append((float(h.attrs["time"]), f))
    return out


def plot_series(ser, out):
    cols = [c for c in ser.dtype.names if c not in ("t", "dt", "ksp_rnorm", "n_particles")]
    n = len(cols)
    fig, axs = plt.subplots(n, 1, figsize=(8, 1.9 * n), sharex=True, squeeze=False)
    units = {"_p": "Pa", "_eta": "m", "_x": "m", "_y": "m", "_z": "m", "_roll": "deg", "_pitch": "deg", "_yaw": "deg",
             "_fx": "N/m", "_fy": "N", "_fz": "N/m", "_m": "N m/m", "_mx": "N m", "_my": "N m", "_mz": "N m",
             "_energy": "J/m", "_kinetic": "J/m"}
    if any(c.endswith("_pitch") for c in cols):  # 3D: totals, not per metre of span
        units = {k: v.replace("/m", "") for k, v in units.items()}
    for ax, c in zip(axs[:, 0], cols):
        ax.plot(ser["t"], ser[c], lw=0.8)
        u = next((v for k, v in units.items() if c.endswith(k)), "")
        ax.set_ylabel(f"{c}\n[{u}]" if u else c, fontsize=8)
        ax.grid(alpha=0.3)
    axs[-1, 0].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def draw(ax, f, field, vmax, lim):
    with h5py.File(f, "r") as h:
        x, k = h["position"][:], h["kind"][:]
        val = h["pressure"][:] if field == "pressure" else np.linalg.norm(h["velocity"][:], axis=1)
        t = float(h.attrs["time"])
    fl = k == 0
    ax.scatter(x[~fl, 0], x[~fl, 1], s=1, c="0.6", lw=0)
    sc = ax.scatter(x[fl, 0], x[fl, 1], s=1.5, c=val[fl], cmap="viridis", vmin=0, vmax=vmax, lw=0)
    ax.set_xlim(*lim[0])
    ax.set_ylim(*lim[1])
    ax.set_aspect("equal")
    ax.set_title(f"t = {t:.3f} s", fontsize=9)
    return sc


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--out")
    ap.add_argument("--times")
    ap.add_argument("--field", choices=["pressure", "speed"], default="pressure")
    ap.add_argument("--gif", action="store_true")
    a = ap.parse_args()
    out = a.out or os.path.join(a.dir, "plots")
    os.makedirs(out, exist_ok=True)
    ser = load_series(a.dir)
    plot_series(ser, os.path.join(out, "series.png"))
    snaps = snapshots(a.dir)
    if not snaps:
        sys.exit(f"no snapshots in {a.dir}")
    with h5py.File(snaps[0][1], "r") as h:
        x0 = h["position"][:]
        if x0[:, 2].std() > 0:
            print("3D output: the snapshots show the particles projected on the x-y plane of the file (x and y columns)")
    pad = 0.03 * (x0[:, 0].max() - x0[:, 0].min())
    lim = [(x0[:, d].min() - pad, x0[:, d].max() + pad) for d in (0, 1)]  # the initial extent: tank and water
    times = [float(v) for v in a.times.split(",")] if a.times else [snaps[i * (len(snaps) - 1) // 3][0] for i in range(4)]
    chosen = [min(snaps, key=lambda s: abs(s[0] - t)) for t in times]
    vals = []
    for _, f in chosen:
        with h5py.File(f, "r") as h:
            k = h["kind"][:] == 0
            v = h["pressure"][:] if a.field == "pressure" else np.linalg.norm(h["velocity"][:], axis=1)
            vals.append(np.percentile(v[k], 95) if k.any() else 1)
    vmax = max(vals) or 1
    ncol = 2 if len(chosen) > 1 else 1
    nrow = (len(chosen) + ncol - 1) // ncol
    aspect = (lim[1][1] - lim[1][0]) / (lim[0][1] - lim[0][0])
    fig, axs = plt.subplots(nrow, ncol, figsize=(5.5 * ncol, 5.5 * aspect * nrow + 0.8), squeeze=False, constrained_layout=True)
    for ax in axs.flat[len(chosen):]:
        ax.axis("off")
    for ax, (_, f) in zip(axs.flat, chosen):
        sc = draw(ax, f, a.field, vmax, lim)
    fig.colorbar(sc, ax=axs.ravel().tolist(), label="pressure [Pa]" if a.field == "pressure" else "speed [m/s]", shrink=0.6)
    fig.savefig(os.path.join(out, f"snapshots_{a.field}.png"), dpi=110)
    plt.close(fig)
    written = ["series.png", f"snapshots_{a.field}.png"]
    if a.gif:
        try:
            from matplotlib.animation import FuncAnimation, PillowWriter
        except ImportError:
            sys.exit("--gif needs Pillow (Debian: python3-pil)")
        fig, ax = plt.subplots(figsize=(7, 3.5))

        def frame(i):
            ax.clear()
            draw(ax, snaps[i][1], a.field, vmax, lim)

        anim = FuncAnimation(fig, frame, frames=len(snaps))
        anim.save(os.path.join(out, f"animation_{a.field}.gif"), writer=PillowWriter(fps=10))
        written.append(f"animation_{a.field}.gif")
    print(f"wrote {', '.join(os.path.join(out, w) for w in written)}")


if __name__ == "__main__":
    main()
