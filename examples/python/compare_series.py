#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A simplification series compared with its original, as a table and a picture.

    python3 examples/python/compare_series.py [MESH] [--out DIR]

MESH is any file meshdiff reads or a gen: URI (default: the built-in isosurface). Each
simplifier reduces it to 50, 20 and 5 % of its faces; every level is compared with the
original (exact distance, certified Hausdorff bounds, mean curvature through the paper's
comparison pairs). The table goes to standard output; DIR gets series.csv and a picture of
the distance on the original for the coarsest quadric level (distance.png).
"""
import argparse
import csv
import pathlib

import meshdiff

RATIOS = (0.5, 0.2, 0.05)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mesh", nargs="?", default="gen:isosurface")
    ap.add_argument("--out", default="series-out")
    ap.add_argument("--methods", default="quadric,meshoptimizer,openmesh")
    args = ap.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    original = meshdiff.load(args.mesh)
    diag = sum((hi - lo) ** 2 for lo, hi in zip(*original.bounding_box)) ** 0.5
    print(f"{args.mesh}: {original.n_vertices} vertices, {original.n_faces} faces, "
          f"diagonal {diag:.4g}\n")
    rows = []
    coarsest = None
    for method in args.methods.split(","):
        for ratio in RATIOS:
            coarse, info = meshdiff.simplify(original, method, ratio=ratio)
            r = meshdiff.compare(original, coarse, metrics=["distance", "hausdorff",
                                                            "mean_curvature"], seed=1)
            d = r.stats["distance"]
            lo, hi = r.hausdorff["symmetric"]
            rows.append({
                "method": method, "ratio": ratio, "faces": coarse.n_faces,
                "time_s": info["time_s"],
                "mean_pct_diag": 100 * d["mean"] / diag,
                "max_pct_diag": 100 * d["max"] / diag,
                "hausdorff_lower": lo, "hausdorff_upper": hi,
                "mean_curv_diff_median": r.stats["mean_curvature_difference"]["median"],
            })
            if method == "quadric" and ratio == RATIOS[-1]:
                coarsest = r

    header = (f"{'method':<14}{'ratio':>6}{'faces':>8}{'time s':>9}{'mean %d':>9}"
              f"{'max %d':>9}{'Hausdorff [lower, upper]':>30}{'dH median':>10}")
    print(header)
    print("-" * len(header))
    for row in rows:
        print(f"{row['method']:<14}{row['ratio']:>6}{row['faces']:>8}{row['time_s']:>9.3f}"
              f"{row['mean_pct_diag']:>9.4f}{row['max_pct_diag']:>9.4f}"
              f"   [{row['hausdorff_lower']:.6g}, {row['hausdorff_upper']:.6g}]"
              f"{row['mean_curv_diff_median']:>10.4g}")
    with open(out / "series.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    if coarsest is not None:
        try:
            picture = meshdiff.render(coarsest, field="distance", size=(800, 600))
            meshdiff.write_png(out / "distance.png", picture)
            print(f"\nwrote {out / 'series.csv'} and {out / 'distance.png'}")
        except meshdiff.ComputationError as e:  # no headless OpenGL on this machine
            print(f"\nwrote {out / 'series.csv'} (no picture: {e})")


if __name__ == "__main__":
    main()
