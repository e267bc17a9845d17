#!/usr/bin/env python3
"""Charts of `renderlab bench panorama` (app/bench/bench_panorama.cpp, docs/panoramas.md).

    build/bin/renderlab bench panorama --out bench-out/panorama
    /usr/bin/python3 docs/charts/plot_panorama.py bench-out/panorama docs/charts

Writes:
  panorama_capture.png   RMSE of the stitched panorama against the ray-cast one, against the
                         overlap between neighbouring views, per rig (cube, rings of N views)
  panorama_parallax.png  RMSE of the photosphere seen from a moved eye against a true render
                         there, against the distance moved (a fraction of the scene's size)
and copies the CSVs next to them.
"""
import csv
import shutil
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main(src, dst):
    src, dst = Path(src), Path(dst)
    dst.mkdir(parents=True, exist_ok=True)
    capture = rows(src / "panorama_capture.csv")
    series = defaultdict(list)
    for r in capture:
        if int(r["holes"]) == 0:
            key = "cube (6 views)" if r["rig"] == "cube" else f"ring of {r['views']} + up + down"
            series[key].append((float(r["overlap_degrees"]), float(r["rmse"])))
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for key, points in sorted(series.items()):
        points.sort()
        ax.plot([p[0] for p in points], [p[1] for p in points], marker="o", label=key)
    ax.set_xlabel("overlap between neighbouring views (degrees)")
    ax.set_ylabel("RMSE against the ray-cast panorama (linear)")
    ax.set_title("Stitched photosphere vs the spherical ray caster")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(dst / "panorama_capture.png", dpi=110)

    parallax = rows(src / "panorama_parallax.csv")
    series = defaultdict(list)
    for r in parallax:
        series[r["direction"]].append((float(r["relative_distance"]), float(r["rmse"])))
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for key, points in series.items():
        points.sort()
        ax.plot([p[0] for p in points], [p[1] for p in points], marker="o", label=f"eye moved {key}")
    ax.set_xscale("symlog", linthresh=0.005)
    ax.set_xlabel("distance from the capture point (fraction of the scene's size)")
    ax.set_ylabel("RMSE against a render from the moved eye")
    ax.set_title("The moving user: a photosphere has no parallax")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(dst / "panorama_parallax.png", dpi=110)
    for name in ("panorama_speed.csv", "panorama_capture.csv", "panorama_parallax.csv"):
        shutil.copy(src / name, dst / name)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "bench-out/panorama", sys.argv[2] if len(sys.argv) > 2 else "docs/charts")
