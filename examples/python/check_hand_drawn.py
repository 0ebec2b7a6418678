"""Checks a path drawn by hand round the hole of examples/scenarios/hole.json: is it covered, how
long is it, who serves it, and how far is it from the optimum; draws it with the optimum.

    python examples/python/check_hand_drawn.py [OUT_DIR]  -> OUT_DIR/check_hand_drawn.png
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import cellfly  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
SCENARIO = HERE.parent / "scenarios" / "hole.json"

# Start, one point in each lens of neighbouring ring stations, goal (as
# examples/trajectories/hole_hand_drawn.csv), and a short cut that leaves the coverage.
ROUND_THE_HOLE = np.array([[-1000, 0], [-850, 350], [-350, 850], [350, 850], [850, 350], [1000, 0]], dtype=float)
SHORT_CUT = np.array([[-1000, 0], [-850, 350], [850, 350], [1000, 0]], dtype=float)


def main(out_dir):
    scenario = cellfly.load_scenario(SCENARIO)
    fig, ax = plt.subplots(figsize=(6, 6))
    for (x, y), r in zip(scenario.stations, scenario.radii):
        ax.add_patch(plt.Circle((x, y), r, color="#9ecae1", alpha=0.35, lw=0))
    for label, path, colour in [("round the hole", ROUND_THE_HOLE, "#2ca02c"), ("short cut", SHORT_CUT, "#d62728")]:
        c = cellfly.check(scenario, path)
        served = " -> ".join(leg["station"] or "none" for leg in c["legs"])
        print(f"{label}: feasible {c['feasible']}, {c['length']:.3f} m, gap {c['gap']:.4f} to the optimum "
              f"{c['optimum']['length']:.3f} m, uncovered {c['uncovered_length']:.3f} m; served by {served}")
        ax.plot(path[:, 0], path[:, 1], "-o", color=colour, ms=3, label=f"{label}: {c['length']:.0f} m")
        for stretch in c["uncovered"]:
            ax.plot(*zip(stretch["from"], stretch["to"]), color="magenta", lw=4)
    optimum = np.array(c["optimum"]["waypoints"])
    ax.plot(optimum[:, 0], optimum[:, 1], "--", color="#1f77b4", label=f"optimum: {c['optimum']['length']:.0f} m")
    ax.set_aspect("equal")
    ax.legend(loc="lower center")
    out = pathlib.Path(out_dir) / "check_hand_drawn.png"
    fig.savefig(out, dpi=100, bbox_inches="tight")
    plt.close(fig)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
