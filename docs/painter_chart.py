#!/usr/bin/env python3
"""Chart for docs/painter.md from `renderlab bench painter --out DIR` (bench_painter_sweep.csv).
usage: python3 docs/painter_chart.py DIR/bench_painter_sweep.csv docs/painter_sweep.png"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

rows = list(csv.DictReader(open(sys.argv[1])))
n = [int(r["triangles"]) for r in rows]
col = lambda k: [float(r[k]) if float(r[k]) > 0 else float("nan") for r in rows]
fig, ax = plt.subplots(1, 3, figsize=(15, 4.4))
ax[0].loglog(n, col("bsp_build_ms"), "o-", label="BSP build, heuristic")
ax[0].loglog(n, col("random_build_ms"), "s--", label="BSP build, random splitter")
ax[0].set_title("BSP build time (ms)")
ax[1].semilogx(n, col("bsp_pieces_per_triangle"), "o-", label="heuristic")
ax[1].semilogx(n, col("random_pieces_per_triangle"), "s--", label="random")
ax[1].set_title("BSP pieces per input triangle")
for key, label in [("zbuffer_ms", "z-buffer"), ("painter_ms", "painter (sort + draw)"),
                   ("painter_bsp_ms", "painter-bsp (walk + draw)"), ("painter_newell_ms", "painter-newell")]:
    ax[2].loglog(n, col(key), "o-", label=label)
ax[2].set_title("frame time at 1280x720 (ms)")
for a in ax:
    a.set_xlabel("triangles (eight interpenetrating spheres)")
    a.grid(True, which="both", alpha=0.3)
    a.legend(fontsize=8)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=110)
