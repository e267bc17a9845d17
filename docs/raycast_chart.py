# Chart of docs/raycast_sweep.csv (written by `renderlab bench raycast --sweep docs/raycast_sweep.csv`).
import csv
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

rows = list(csv.DictReader(open("docs/raycast_sweep.csv")))
n = [int(r["triangles"]) for r in rows]
fig, ax = plt.subplots(figsize=(7, 4.5))
brute = [float(r["brute_ms"]) for r in rows]
sampled = [r["brute_sampled"] == "1" for r in rows]
ax.loglog(n, brute, "o-", color="tab:red", label="brute force (lecture loop)")
ax.loglog([x for x, s in zip(n, sampled) if s], [b for b, s in zip(brute, sampled) if s], "o", mfc="white",
          color="tab:red", label="brute force, sampled rays, scaled (capped)")
ax.loglog(n, [float(r["bvh_ms"]) for r in rows], "s-", color="tab:blue", label="BVH (binned SAH)")
ax.loglog(n, [float(r["kd_ms"]) for r in rows], "^-", color="tab:green", label="kd-tree (SAH)")
ax.set_xlabel("triangles (uv sphere)")
ax.set_ylabel("time per frame, ms (640x360, 2 threads)")
ax.set_title("Ray casting: O(n) per ray against O(log n)")
ax.grid(True, which="both", alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig("docs/raycast_sweep.png", dpi=110)
