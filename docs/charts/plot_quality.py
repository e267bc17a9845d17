#!/usr/bin/env python3
"""Charts of `renderlab bench quality` (app/bench/bench_quality.cpp).

    build/bin/renderlab bench quality --out bench-out/quality
    python3 docs/charts/plot_quality.py bench-out/quality/quality.csv docs/charts

Writes, per scene:
  quality_frontier_<scene>.png  error (RMSE against the 16x16 reference) against time per
                                frame, log-log, every algorithm x pattern x filter, with the
                                speed-accuracy frontier (the points no other point beats in
                                both time and error) as a line;
  quality_samples_<scene>.png   error against samples per pixel, per pattern (z-buffer),
                                whole image and edge pixels.
Also copies the CSV next to the charts (quality.csv).
"""
import csv
import shutil
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MARKERS = {"zbuffer": "o", "painter-bsp": "s", "raycast-bvh": "^", "gl": "D"}
COLOURS = {"none": "#000000", "grid": "#1f77b4", "rotated": "#ff7f0e", "jittered": "#2ca02c", "msaa": "#d62728"}


def load(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in ("median_ms", "rmse", "psnr_db", "edge_rmse", "edge_psnr_db"):
            r[k] = float(r[k]) if r[k] not in ("", "null") else float("nan")
        r["samples"] = int(r["samples"])
        r["kind"] = r["pattern"].split()[0]
    return rows


def frontier(points):
    """Pareto front of (time, error): sorted by time, keep each point that lowers the error."""
    best, out = float("inf"), []
    for t, e, label in sorted(points):
        if e < best:
            out.append((t, e, label))
            best = e
    return out


def label_of(r):
    text = f"{r['algorithm']} {r['pattern']}"
    if r["filter"] != "bilinear":
        text += f" {r['filter']}"
    return text


def plot_frontier(rows, scene, out_dir):
    rs = [r for r in rows if r["scene"] == scene and r["rmse"] > 0]
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.2))
    for ax, key, title in ((axes[0], "rmse", "whole image"), (axes[1], "edge_rmse", "edge pixels")):
        pts = []
        for r in rs:
            filt = r["filter"]
            face = COLOURS.get(r["kind"], "grey") if filt == "bilinear" else "none"
            ax.scatter(r["median_ms"], r[key], marker=MARKERS.get(r["algorithm"], "x"),
                       facecolors=face, edgecolors=COLOURS.get(r["kind"], "grey"),
                       s=28 + 6 * r["samples"] ** 0.5, linewidths=1.2, zorder=3)
            pts.append((r["median_ms"], r[key], label_of(r)))
        front = frontier(pts)
        ax.plot([p[0] for p in front], [p[1] for p in front], "-", color="#777777", lw=1.2, zorder=2,
                label="speed-accuracy frontier")
        for t, e, label in front:
            ax.annotate(label, (t, e), textcoords="offset points", xytext=(5, 4), fontsize=7, color="#333333")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("median time per frame (ms, 2 shared cores)")
        ax.set_ylabel("RMSE vs 16x16 grid reference (linear)")
        ax.set_title(f"{scene}: {title}")
        ax.grid(True, which="both", alpha=0.25)
    # Legends: algorithms (markers), patterns (colours), filters (filled = bilinear).
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], marker=m, ls="", color="#444444", label=a) for a, m in MARKERS.items()]
    handles += [Line2D([], [], marker="o", ls="", color=c, label=k) for k, c in COLOURS.items()]
    handles += [Line2D([], [], marker="o", ls="", markerfacecolor="none", color="#444444",
                       label="hollow: nearest / trilinear filter")]
    handles += [Line2D([], [], ls="-", color="#777777", label="frontier")]
    axes[1].legend(handles=handles, fontsize=7, loc="upper right")
    fig.tight_layout()
    path = out_dir / f"quality_frontier_{scene}.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_samples(rows, scene, out_dir):
    rs = [r for r in rows if r["scene"] == scene and r["algorithm"] == "zbuffer" and r["filter"] == "bilinear"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
    for ax, key, title in ((axes[0], "rmse", "whole image"), (axes[1], "edge_rmse", "edge pixels")):
        for kind in ("grid", "rotated", "jittered", "msaa"):
            pts = sorted((r["samples"], r[key]) for r in rs if r["kind"] in (kind, "none"))
            if len(pts) < 2 and kind != "rotated":
                continue
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color=COLOURS[kind], label=kind)
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xlabel("samples per pixel")
        ax.set_ylabel("RMSE vs 16x16 grid reference")
        ax.set_title(f"{scene} (z-buffer): {title}")
        ax.grid(True, which="both", alpha=0.25)
        ax.legend(fontsize=8)
    fig.tight_layout()
    path = out_dir / f"quality_samples_{scene}.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main():
    csv_path = Path(sys.argv[1] if len(sys.argv) > 1 else "bench-out/quality/quality.csv")
    out_dir = Path(sys.argv[2] if len(sys.argv) > 2 else Path(__file__).parent)
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = load(csv_path)
    for scene in sorted({r["scene"] for r in rows}):
        print(plot_frontier(rows, scene, out_dir))
        print(plot_samples(rows, scene, out_dir))
    if csv_path.resolve() != (out_dir / "quality.csv").resolve():
        shutil.copy(csv_path, out_dir / "quality.csv")


if __name__ == "__main__":
    main()
