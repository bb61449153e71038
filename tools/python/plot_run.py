#!/usr/bin/python3
"""PNG plots of a hydrofrac run, drawn with matplotlib from the run's own series.csv and fields.h5:
pressure.png (injection or cavity pressure against time), fracture_length.png (broken length against
time), load.png (support reactions, for runs without a fluid) and fracture_map.png (the last frame's
crack damage and aperture). Each plot is drawn only when its data is in the run. Usage: plot_run.py DIR"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

folder = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(folder, "series.csv"))))
columns = rows[0].keys() if rows else []
time = np.array([float(r["time"]) for r in rows])
written = []


def line_plot(name, ylabel, series):
    fig, ax = plt.subplots(figsize=(6, 4))
    for label, values in series:
        ax.plot(time, values, label=label)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    if len(series) > 1:
        ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(folder, name), dpi=120)
    plt.close(fig)
    written.append(name)


def column(name):
    return np.array([float(r[name]) for r in rows])


for key, label in (("injection_pressure", "injection pressure"), ("cavity_pressure", "cavity pressure")):
    if key in columns:
        line_plot("pressure.png", "pressure (MPa)", [(label, column(key) / 1e6)])
        break
broken = [c for c in ("broken_length_tensile", "broken_length_shear", "broken_length_mixed") if c in columns]
if broken:
    series = [(c.replace("broken_length_", ""), column(c)) for c in broken]
    series.append(("total", sum(s for _, s in series)))
    if "wet_length" in columns:
        series.append(("wet (filled)", column("wet_length")))
    line_plot("fracture_length.png", "broken length (m)", series)
elif "fracture_length" in columns:  # a lubrication-coupled run
    line_plot("fracture_length.png", "fracture length (m)",
              [("broken", column("broken_length")), ("wet (whole elements)", column("wet_length")),
               ("tip from the near-tip opening", column("fracture_length"))])
reactions = [c for c in columns if c.startswith("reaction_") and c.endswith("_y")]
if reactions and "injection_pressure" not in columns and "cavity_pressure" not in columns:
    line_plot("load.png", "reaction (MN/m)", [(c[9:-2], column(c) / 1e6) for c in reactions])

with h5py.File(os.path.join(folder, "fields.h5"), "r") as f:
    frames = sorted(k for k in f if k.startswith("frame_"))
    if frames and len(f["mesh/cracks"]) > 0:
        xy, cracks, last = f["mesh/xy"][:], f["mesh/cracks"][:], f[frames[-1]]
        segments = np.stack([xy[cracks[:, 0]], xy[cracks[:, 1]]], axis=1)
        maps = [(name, label) for name, label in (("crack_damage", "damage (-)"), ("crack_aperture", "aperture (m)"),
                                                  ("aperture", "aperture (m)")) if name in last]
        if maps:
            fig, axes = plt.subplots(1, len(maps), figsize=(5.5 * len(maps), 5), squeeze=False)
            for ax, (name, label) in zip(axes[0], maps):
                values = last[name][:]
                shown = values > 0 if name != "crack_damage" else values >= 0
                order = np.argsort(values[shown])
                lines = LineCollection(segments[shown][order], array=values[shown][order], cmap="viridis",
                                       linewidths=np.where(values[shown][order] > 0, 1.6, 0.2))
                ax.add_collection(lines)
                ax.set_xlim(xy[:, 0].min(), xy[:, 0].max())
                ax.set_ylim(xy[:, 1].min(), xy[:, 1].max())
                ax.set_aspect("equal")
                ax.set_title(f"{name} at t = {float(last.attrs['time']):.4g} s")
                fig.colorbar(lines, ax=ax, label=label, shrink=0.8)
            fig.tight_layout()
            fig.savefig(os.path.join(folder, "fracture_map.png"), dpi=120)
            plt.close(fig)
            written.append("fracture_map.png")
print("plots: " + (", ".join(written) if written else "none (nothing to plot)"))
