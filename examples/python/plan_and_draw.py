"""Plans the bundled map with the paper's method and with Method I, and draws both paths over the
coverage disks.

    python examples/python/plan_and_draw.py [OUT_DIR]     -> OUT_DIR/plan_and_draw.png
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import cellfly  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
SCENARIO = HERE.parent / "scenarios" / "default.json"


def draw(scenario, plans, path):
    fig, ax = plt.subplots(figsize=(6, 6))
    for (x, y), r in zip(scenario.stations, scenario.radii):
        ax.add_patch(plt.Circle((x, y), r, color="#9ecae1", alpha=0.35, lw=0))
        ax.plot(x, y, "^", color="#3182bd", ms=5)
    for (label, plan), colour in zip(plans.items(), ["#d62728", "#2ca02c"]):
        w = plan.waypoints
        ax.plot(w[:, 0], w[:, 1], "-o", color=colour, ms=3, label=f"{label}: {plan.length:.1f} m")
    ax.plot(*scenario.start, "ks", label="start")
    ax.plot(*scenario.goal, "k*", ms=10, label="goal")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(loc="lower right")
    fig.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(fig)


def main(out_dir):
    scenario = cellfly.load_scenario(SCENARIO)
    plans = {"paper": cellfly.plan(scenario, "paper"), "Method I": cellfly.plan(scenario, "method1")}
    for label, plan in plans.items():
        print(f"{label}: {plan.length:.6f} m, {len(plan.sequence)} stations: {' -> '.join(plan.sequence_ids)}")
    out = pathlib.Path(out_dir) / "plan_and_draw.png"
    draw(scenario, plans, out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
