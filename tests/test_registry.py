"""The one planner interface: the registry is the only list of planners, every registered
planner answers a sequence of queries on one object right, and its G is always drawable."""

from __future__ import annotations

import os
import re
import subprocess
import sys

import pytest
from barrier_checker import certificate_problems
from exact_checker import path_type_problems, path_violations
from matplotlib.figure import Figure

import diskplan
from diskplan.drawing.cspace import draw_plan
from diskplan.graphs.tree import Tree
from diskplan.planning.planner import Planner
from diskplan.planning.result import PlannerResult
from diskplan.registry import ALGORITHMS, PLANNERS, get_planner
from diskplan.world.scenario import load_world

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BARRIER = load_world(os.path.join(ROOT, "examples", "barrier.json"))
#: in the barrier world: a query with a path, one into the walled-off pocket, and again
QUERIES = [((1.0, 4.0), (7.0, 4.0), True), ((1.0, 4.0), (10.5, 4.0), False)] * 2


def _planner(algorithm, **options):
    w = BARRIER
    return diskplan.CircularMobileRobotPathPlanning(w.robot_radius, w.Xmax, w.Ymax, w.obstacles, algorithm=algorithm, seed=0, time_limit=20.0, **options)


def _check_graph(G, result):
    assert G.num_vertices() == result.tree_size >= 1
    fig = Figure()
    ax = fig.add_subplot()
    G.draw(ax)
    assert ax.lines or ax.collections


@pytest.mark.parametrize("algorithm", PLANNERS)
def test_one_planner_answers_a_sequence_of_queries(algorithm):
    planner = _planner(algorithm)
    w = BARRIER
    for qI, qG, solvable in QUERIES:
        G, p = planner.plan(qI, qG)
        result = planner.last_result
        assert result.algorithm == algorithm
        _check_graph(G, result)
        if solvable:
            assert result.solved and result.certificate is None
            assert path_type_problems(p) == []
            assert path_violations(p, w.robot_radius, w.Xmax, w.Ymax, w.obstacles, qI, qG) == []
        else:
            assert p == [] and not result.solved and result.reason.startswith("no path exists")
            assert certificate_problems(result.certificate, w.robot_radius, w.Xmax, w.Ymax, w.obstacles, qI, qG) == []


def test_prm_answers_no_path_after_its_roadmap_exists():
    # The crash of issue 13: the no-path answer returned the roadmap object itself.
    planner = _planner("prm")
    planner.plan((1.0, 4.0), (7.0, 4.0))
    assert planner.roadmap is not None
    G, p = planner.plan((1.0, 4.0), (10.5, 4.0))
    assert p == [] and G is planner.roadmap.graph and G.num_vertices() == planner.last_result.tree_size


def test_the_registry_is_the_list_of_algorithms():
    assert ALGORITHMS == tuple(PLANNERS) == diskplan.ALGORITHMS
    assert set(ALGORITHMS) >= {"rrt", "rrt_connect", "prm", "shortest"}
    for name, cls in PLANNERS.items():
        assert issubclass(cls, Planner) and cls.name == name and cls.label and cls.graph_label and cls.summary
        assert get_planner(name) is cls
    with pytest.raises(ValueError, match=r"unknown algorithm 'dijkstra'.*'rrt'"):
        get_planner("dijkstra")
    with pytest.raises(TypeError, match=r"algorithm must be a str"):
        get_planner(3)


class _Straight(Planner):
    """A planner for the test: the straight segment when it is free, else nothing."""

    name = "straight"
    label = "straight line"
    graph_label = "segment"
    summary = "the straight segment qI-qG when it is free"
    samples = False

    def solve(self, start, goal, termination, rng):
        a, b = (float(start[0]), float(start[1])), (float(goal[0]), float(goal[1]))
        tree = Tree()
        tree.add_vertex(a)
        free = self.setup.collision_checker.is_segment_free(a, b)
        if free:
            tree.add_child(0, b)
        return tree, [a, b] if free else [], PlannerResult(free, "solved" if free else "iteration limit: the segment is blocked", 1, 0.0, tree.num_vertices())


def test_a_registered_planner_is_reached_by_the_course_class_and_the_command_line(monkeypatch, capsys):
    monkeypatch.setitem(PLANNERS, "straight", _Straight)
    planner = _planner("straight")
    G, p = planner.plan((1.0, 4.0), (7.0, 4.0))
    assert p == [(1.0, 4.0), (7.0, 4.0)] and planner.last_result.algorithm == "straight"
    G, p = planner.plan((1.0, 4.0), (10.5, 4.0))  # the decision comes first, for every planner
    assert p == [] and planner.last_result.certificate is not None and G.num_vertices() == 1
    from diskplan import cli

    assert "straight: the straight segment qI-qG when it is free" in " ".join(cli.build_parser().format_help().split())


def test_help_lists_every_registered_planner():
    done = subprocess.run([sys.executable, "main.py", "--help"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    text = " ".join(done.stdout.split())
    assert done.returncode == 0
    for name, cls in PLANNERS.items():
        assert f"{name}: {' '.join(cls.summary.split())}" in text
    assert "../shared" not in done.stdout


@pytest.mark.parametrize("algorithm", PLANNERS)
def test_the_no_path_figure_names_the_planners_graph(algorithm):
    planner = _planner(algorithm)
    w = BARRIER
    G, p = planner.plan((1.0, 4.0), (10.5, 4.0))
    fig = Figure()
    ax = fig.add_subplot()
    label = PLANNERS[algorithm].graph_label
    draw_plan(ax, w.robot_radius, w.Xmax, w.Ymax, w.obstacles, (1.0, 4.0), (10.5, 4.0), G, p, certificate=planner.last_result.certificate, graph_label=label)
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    count = G.num_vertices()
    assert any(t.startswith(f"{label} ({count} {'vertex' if count == 1 else 'vertices'})") for t in texts), texts
    assert not any(re.search(r"\b1 vertices\b", t) for t in texts)
