"""What the Python layer adds to the C++ calls it wraps (docs/benchmarks/python.md).

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_python.py \
        examples/scenarios/default.json out/net.json [--plans 200] [--queries 200]

For each call, the time Python sees (time.perf_counter around it) beside the time the C++ call
measures itself (Plan.wall_time_s: the planner's plan(), or GlobalNetwork::query), in the same
run, call by call:
  - cellfly.plan on the first scenario (the paper's method), `--plans` calls;
  - GlobalNetwork.query on the second scenario's network (prepared once), at the start -> goal
    pairs of its "queries" (cycled to `--queries` calls), and query_many over the same pairs.
"""

import argparse
import json
import statistics
import time

import cellfly


def timed(call):
    t0 = time.perf_counter()
    result = call()
    return time.perf_counter() - t0, result


def summary(label, python_s, cpp_s):
    pm, cm = statistics.median(python_s), statistics.median(cpp_s)
    overhead = [p - c for p, c in zip(python_s, cpp_s)]
    print(f"| {label} | {len(python_s)} | {pm * 1e3:.4f} | {cm * 1e3:.4f} | {pm / cm:.3f} | "
          f"{statistics.median(overhead) * 1e3:.4f} | {max(overhead) * 1e3:.4f} |")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("plan_scenario")
    parser.add_argument("network_scenario")
    parser.add_argument("--plans", type=int, default=200)
    parser.add_argument("--queries", type=int, default=200)
    a = parser.parse_args()

    print("| call | calls | Python median ms | C++ median ms | ratio | overhead median ms | overhead max ms |")
    print("|---|---|---|---|---|---|---|")
    sc = cellfly.load_scenario(a.plan_scenario)
    cellfly.plan(sc)  # warm up
    python_s, cpp_s = [], []
    for _ in range(a.plans):
        t, p = timed(lambda: cellfly.plan(sc))
        python_s.append(t)
        cpp_s.append(p.wall_time_s)
    summary(f"plan, {a.plan_scenario}", python_s, cpp_s)

    t_load, net_sc = timed(lambda: cellfly.load_scenario(a.network_scenario))
    t_build, net = timed(lambda: cellfly.GlobalNetwork(net_sc))
    with open(a.network_scenario) as f:
        pairs = json.load(f).get("queries") or [{"start": net_sc.start.tolist(), "goal": net_sc.goal.tolist()}]
    pairs = [pairs[i % len(pairs)] for i in range(a.queries)]
    for q in pairs[:5]:
        net.query(q["start"], q["goal"])  # warm up
    python_s, cpp_s = [], []
    for q in pairs:
        t, p = timed(lambda: net.query(q["start"], q["goal"]))
        python_s.append(t)
        cpp_s.append(p.wall_time_s)
    summary(f"GlobalNetwork.query, {len(net_sc)} stations", python_s, cpp_s)
    starts = [q["start"] for q in pairs]
    goals = [q["goal"] for q in pairs]
    t_many, plans = timed(lambda: net.query_many(starts, goals))
    inner = sum(p.wall_time_s for p in plans)
    print(f"\nquery_many of {len(pairs)}: {t_many * 1e3:.2f} ms in Python, {inner * 1e3:.2f} ms in the queries "
          f"({(t_many - inner) / len(pairs) * 1e3:.4f} ms per query besides)")
    print(f"load_scenario: {t_load:.3f} s, GlobalNetwork: {t_build:.3f} s "
          f"({'corner graph' if net.uses_corner_graph else 'navigation mesh'})")


if __name__ == "__main__":
    main()
