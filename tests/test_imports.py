"""Every module at the project root imports on its own without importing matplotlib, and
planning (import and a whole plan() call) never imports it: graders and servers without
a display, or without matplotlib's start-up cost, must be able to plan."""

from __future__ import annotations

import glob
import os
import subprocess
import sys
import textwrap


ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODULES = sorted(os.path.splitext(os.path.basename(p))[0] for p in glob.glob(os.path.join(ROOT, "*.py")))


def _run(source):
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    env.pop("MPLBACKEND", None)
    done = subprocess.run([sys.executable, "-c", textwrap.dedent(source)], cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, f"stdout:\n{done.stdout}\nstderr:\n{done.stderr}"
    return done.stdout


COURSE_MODULES = {"midterm", "obstacle", "edge", "geometry", "graph", "planning", "queue", "draw_cspace", "main"}


def test_the_root_holds_exactly_the_course_modules():
    assert set(MODULES) == COURSE_MODULES


def test_the_course_modules_reexport_the_packages_objects():
    import draw_cspace
    import graph
    import midterm
    import obstacle
    import planning

    import diskplan
    from diskplan.drawing import cspace
    from diskplan.graphs import components, graph as graph_module, tree
    from diskplan.sampling import bidirectional, roadmap, single_tree

    assert planning.rrt is single_tree.rrt and planning.rrt_connect is bidirectional.rrt_connect
    assert planning.prm is roadmap.prm and planning.ProbabilisticRoadmap is roadmap.ProbabilisticRoadmap
    assert graph.Graph is graph_module.Graph and graph.Tree is tree.Tree and graph.GraphCC is components.GraphCC
    assert midterm.CircularMobileRobotPathPlanning is diskplan.CircularMobileRobotPathPlanning
    assert draw_cspace.draw is cspace.draw and obstacle.parse_circular_obstacles is diskplan.world.parse_circular_obstacles
    for module in (draw_cspace, graph, midterm, obstacle, planning):
        assert all(hasattr(module, name) for name in module.__all__), module.__name__


def test_each_root_module_imports_without_matplotlib():
    # Each module in a fresh interpreter of its own (what it imports must not hide behind an
    # earlier import), all started at once so the wait is one import's, not the sum.
    script = """
        import importlib, sys
        importlib.import_module({name!r})
        loaded = sorted(m for m in sys.modules if m == "matplotlib" or m.startswith("matplotlib."))
        print(repr(loaded))
    """
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    running = {
        name: subprocess.Popen([sys.executable, "-c", textwrap.dedent(script.format(name=name))], cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        for name in MODULES
    }
    problems = []
    for name, process in running.items():
        out, err = process.communicate(timeout=120)
        if process.returncode != 0:
            problems.append(f"{name}: import failed: {err.strip().splitlines()[-1] if err.strip() else process.returncode}")
        elif out.strip() != "[]":
            problems.append(f"{name}.py imports matplotlib at import time ({len(eval(out))} matplotlib modules loaded)")
    assert not problems, problems


def test_planning_a_path_never_imports_matplotlib():
    out = _run(
        """
        import sys
        import planning, midterm
        assert "matplotlib" not in sys.modules
        planner = midterm.CircularMobileRobotPathPlanning(0.5, 6, 5, [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)], seed=0)
        G, p = planner.plan((1, 1), (5, 3))
        assert p
        # Planning a world with no path too, and the graph's non-drawing methods.
        blocked = midterm.CircularMobileRobotPathPlanning(0.5, 6, 5, [(3.0, y, 0.4) for y in range(-1, 7)], seed=0, max_iterations=200)
        assert blocked.plan((1, 1), (5, 3))[1] == []
        G.nearest_in_swath((2, 2)); G.get_path(0, G.num_vertices() - 1)
        assert "matplotlib" not in sys.modules, sorted(m for m in sys.modules if m.startswith("matplotlib"))
        print("ok")
        """
    )
    assert out.strip() == "ok"
