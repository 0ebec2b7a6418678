"""A small campaign on seeded random instances, turned into a histogram of each method's gap to
the exact optimum (the `global` method).

    python examples/python/campaign_gaps.py [OUT_DIR]     -> OUT_DIR/campaign/ (CSV, summary),
                                                             OUT_DIR/campaign_gaps.png
"""

import pathlib
import shutil
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import cellfly  # noqa: E402

METHODS = ["paper", "method1", "global"]


def main(out_dir):
    out = pathlib.Path(out_dir)
    folder = out / "campaign"
    shutil.rmtree(folder, ignore_errors=True)  # a fresh campaign each run
    rows = cellfly.campaign(folder, instances=8, stations=[10, 15], methods=METHODS, seed=2026)
    fig, ax = plt.subplots(figsize=(6, 4))
    for method in METHODS[:-1]:
        gaps = np.array([r["gap"] for r in rows if r["method"] == method and r["gap"] is not None])
        print(f"{method}: {len(gaps)} feasible instances, median gap {np.median(gaps):.3e}, max {gaps.max():.3e}")
        ax.hist(gaps, bins=12, alpha=0.6, label=method)
    ax.set_xlabel("gap to the exact optimum, (length - optimum) / optimum")
    ax.set_ylabel("instances")
    ax.legend()
    path = out / "campaign_gaps.png"
    fig.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(fig)
    print(f"wrote {path} and {folder / 'results.csv'}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
