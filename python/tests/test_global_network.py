"""cellfly.GlobalNetwork against `cellfly plan --method global` (one query, and --queries), and
query_many against single queries."""

import json
import threading

import numpy as np
import pytest

import cellfly
from conftest import cli_json, without_timing


def random_queries(sc, count, seed):
    """Start and goal points drawn around the stations (some outside the coverage)."""
    rng = np.random.default_rng(seed)
    lo = sc.stations.min(axis=0) - sc.radii.max()
    hi = sc.stations.max(axis=0) + sc.radii.max()
    return rng.uniform(lo, hi, (count, 2)), rng.uniform(lo, hi, (count, 2))


def test_query_equals_the_global_method(bundled):
    sc = cellfly.load_scenario(bundled)
    net = cellfly.GlobalNetwork(sc)
    q = net.query(sc.start, sc.goal)
    p = cellfly.plan(sc, "global")
    assert q.status == p.status
    assert q.length == pytest.approx(p.length, rel=1e-12) if p.feasible else q.length is None
    assert q.sequence == p.sequence


def test_queries_equal_the_commands(tmp_path, default_path):
    sc = cellfly.load_scenario(default_path)
    starts, goals = random_queries(sc, 40, seed=7)
    path = tmp_path / "queries.json"
    path.write_text(json.dumps([{"start": s.tolist(), "goal": g.tolist()} for s, g in zip(starts, goals)]))
    doc = cli_json("plan", default_path, "--method", "global", "--queries", path)
    plans = cellfly.GlobalNetwork(sc).query_many(starts, goals)
    assert len(plans) == len(doc["queries"]) == 40
    statuses = {p.status for p in plans}
    assert "planned" in statuses and len(statuses) > 1  # the draw covers both kinds
    for p, d in zip(plans, doc["queries"]):
        assert p.status == d["status"]
        assert p.sequence == d["sequence"]
        if p.feasible:
            assert p.length == pytest.approx(d["length"], rel=1e-9)
        assert p.to_dict()["start"] == d["start"] and p.to_dict()["goal"] == d["goal"]


def test_query_many_equals_single_queries(default_path):
    sc = cellfly.load_scenario(default_path)
    net = cellfly.GlobalNetwork(sc)
    starts, goals = random_queries(sc, 60, seed=11)
    single = [net.query(s, g) for s, g in zip(starts, goals)]
    for threads in (1, 2):
        many = net.query_many(starts, goals, threads=threads)
        assert [without_timing(p.to_dict()) for p in many] == [without_timing(p.to_dict()) for p in single]
    for p in single:
        assert p.waypoints.dtype == np.float64
        assert p.waypoints.ndim == 2 and p.waypoints.shape[1] == 2
        assert p.waypoints.shape[0] >= 2 if p.feasible else p.waypoints.shape[0] == 0


def test_python_threads_share_one_network(default_path):
    """Python threads querying one network at once (each query borrows a workspace of its own)
    get what one thread gets, in whatever order they ask."""
    sc = cellfly.load_scenario(default_path)
    starts, goals = random_queries(sc, 30, seed=5)
    for search in ("intervals", "corners"):
        net = cellfly.GlobalNetwork(sc, search=search)
        single = [without_timing(net.query(s, g).to_dict()) for s, g in zip(starts, goals)]
        answers = [dict() for _ in range(4)]

        def work(k):
            order = range(len(starts)) if k % 2 == 0 else reversed(range(len(starts)))
            for i in order:
                answers[k][i] = without_timing(net.query(starts[i], goals[i]).to_dict())

        threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for got in answers:
            assert [got[i] for i in range(len(starts))] == single


def test_search_kinds_agree(default_path):
    sc = cellfly.load_scenario(default_path)
    starts, goals = random_queries(sc, 20, seed=3)
    a = cellfly.GlobalNetwork(sc, search="intervals").query_many(starts, goals)
    b = cellfly.GlobalNetwork(sc, search="corners").query_many(starts, goals)
    assert [p.status for p in a] == [p.status for p in b]
    for p, q in zip(a, b):
        if p.feasible:
            assert p.length == pytest.approx(q.length, rel=1e-9)


def test_bad_queries(default_path):
    net = cellfly.GlobalNetwork(cellfly.load_scenario(default_path))
    with pytest.raises(ValueError, match="starts must be an"):
        net.query_many(np.zeros((3, 3)), np.zeros((3, 2)))
    with pytest.raises(ValueError, match="starts and goals differ in length"):
        net.query_many(np.zeros((3, 2)), np.zeros((2, 2)))
    with pytest.raises(ValueError, match="start is not finite"):
        net.query((np.nan, 0), (0, 0))
    with pytest.raises(ValueError, match='search must be "auto", "intervals" or "corners"'):
        cellfly.GlobalNetwork(cellfly.load_scenario(default_path), search="fast")
    assert net.query_many(np.zeros((0, 2)), np.zeros((0, 2))) == []
