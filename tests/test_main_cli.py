"""main.py run headless as a user runs it: exit status, the PNG, the printed path, bad world files."""

from __future__ import annotations

import ast
import json
import math
import os
import re
import subprocess
import sys

import pytest

from exact_checker import path_type_problems, path_violations
from worlds import ring_world, wall_world

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MAIN = os.path.join(ROOT, "main.py")
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"

# The course's example, written out here (not read from the package).
COURSE = dict(robot_radius=0.5, Xmax=6.0, Ymax=5.0, obstacles=[(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)], qI=(1.0, 1.0), qG=(5.0, 3.0))


def _headless_env(backend="Agg"):
    env = dict(os.environ)
    for key in ("DISPLAY", "WAYLAND_DISPLAY", "PYTHONPATH"):
        env.pop(key, None)
    if backend is None:
        env.pop("MPLBACKEND", None)
    else:
        env["MPLBACKEND"] = backend
    return env


def _main(args, cwd=ROOT, backend="Agg", timeout=120):
    return subprocess.run([sys.executable, MAIN, *args], cwd=cwd, env=_headless_env(backend), capture_output=True, text=True, timeout=timeout)


def _printed_path(stdout):
    """The path line of main.py's output, ``(x, y) -> (x, y) ...``, as a list of tuples."""
    lines = stdout.splitlines()
    for k, line in enumerate(lines):
        if line.startswith("path ("):
            return [ast.literal_eval(piece.strip()) for piece in lines[k + 1].split("->")]
    raise AssertionError(f"no path printed:\n{stdout}")


def _assert_png(path):
    with open(path, "rb") as handle:
        data = handle.read()
    assert data[:8] == PNG_MAGIC
    assert len(data) > 10_000  # a real figure, not an empty canvas


def test_save_writes_a_png_and_prints_a_valid_path(tmp_path):
    target = tmp_path / "out.png"
    done = _main(["--save", str(target)])
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr
    _assert_png(target)
    path = _printed_path(done.stdout)
    assert path_type_problems(path) == []
    assert path_violations(path, COURSE["robot_radius"], COURSE["Xmax"], COURSE["Ymax"], COURSE["obstacles"], COURSE["qI"], COURSE["qG"]) == []
    assert f"figure saved to {target}" in done.stdout
    # The motion plan drives each straight leg with one translation (the RRT splits edges).
    plan = next(line for line in done.stdout.splitlines() if line.startswith(("R(", "T(")))
    assert not re.search(r"T\([^)]*\) T\(", plan), plan


def test_without_display_the_default_figure_is_saved_in_the_cwd(tmp_path):
    # No DISPLAY, no MPLBACKEND, no --save: as on a headless grader.
    done = _main([], cwd=str(tmp_path), backend=None)
    assert done.returncode == 0, done.stderr
    _assert_png(tmp_path / "rrt_plan.png")
    assert "rrt_plan.png" in done.stdout and "no display" in done.stdout
    path = _printed_path(done.stdout)
    assert path_violations(path, COURSE["robot_radius"], COURSE["Xmax"], COURSE["Ymax"], COURSE["obstacles"], COURSE["qI"], COURSE["qG"]) == []


def _write_world(tmp_path, world, solvable):
    data = {
        "name": world.name,
        "robot_radius": world.robot_radius,
        "Xmax": world.xmax,
        "Ymax": world.ymax,
        "obstacles": [list(o) for o in world.obstacles],
        "qI": list(world.qI) + [0.0],
        "qG": list(world.qG),
        "solvable": solvable,
    }
    path = tmp_path / f"{world.name}.json"
    path.write_text(json.dumps(data))
    return path


def test_world_file_and_options(tmp_path):
    world = wall_world(3, "normal", 60, 0.1, 20)
    file = _write_world(tmp_path, world, True)
    done = _main(["--world", str(file), "--seed", "7", "--pr", "0.2", "--max-iterations", "30000", "--time-limit", "60", "--save", str(tmp_path / "w.png")])
    assert done.returncode == 0, done.stderr
    path = _printed_path(done.stdout)
    assert path_violations(path, world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qI, world.qG) == []
    assert f"world {world.name}: solved" in done.stdout
    _assert_png(tmp_path / "w.png")


def test_unsolvable_world_prints_no_path_and_still_saves(tmp_path):
    world = ring_world(4, "normal", 10)
    file = _write_world(tmp_path, world, False)
    done = _main(["--world", str(file), "--max-iterations", "300", "--save", str(tmp_path / "none.png")])
    assert done.returncode == 0, done.stderr
    assert f"world {world.name}: no path exists, proved in " in done.stdout, done.stdout
    assert "form a closed barrier around qG: every path from qI to qG would cross it." in done.stdout, done.stdout
    _assert_png(tmp_path / "none.png")


def test_shortest_prints_the_optimum_and_an_exact_path(tmp_path):
    world = wall_world(4, "normal", 40, 1e-6, 10)
    file = _write_world(tmp_path, world, True)
    done = _main(["--world", str(file), "--algorithm", "shortest", "--length-tolerance", "1e-4", "--save", str(tmp_path / "s.png")])
    assert done.returncode == 0, done.stderr
    path = _printed_path(done.stdout)
    assert path_violations(path, world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qI, world.qG) == []
    header = next(line for line in done.stdout.splitlines() if line.startswith("path ("))
    optimum = float(header.split("optimum ")[1].split(")")[0])  # printed to 6 decimals
    length = sum(math.dist(a, b) for a, b in zip(path, path[1:]))
    assert optimum - 5e-7 <= length <= (1 + 1e-4) * (optimum + 5e-7), (length, optimum)
    _assert_png(tmp_path / "s.png")


def test_a_barrier_is_drawn_in_the_figure(tmp_path):
    """The figure of a world without a path shows the proof: the chain's polygon is drawn."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure
    from matplotlib.patches import Polygon

    from diskplan.drawing.cspace import draw_plan
    from diskplan.path_planning import CircularMobileRobotPathPlanning

    world = ring_world(4, "normal", 10)
    planner = CircularMobileRobotPathPlanning(world.robot_radius, world.xmax, world.ymax, world.obstacles, algorithm="shortest")
    G, p = planner.plan(world.qI, world.qG)
    certificate = planner.last_result.certificate
    ax = Figure().add_subplot()
    draw_plan(ax, world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qI, world.qG, G, p, certificate=certificate)
    drawn = [patch for patch in ax.patches if isinstance(patch, Polygon) and patch.get_label().startswith("barrier")]
    assert len(drawn) == 1 and len(drawn[0].get_xy()) >= len(certificate.polygon)


GOOD = {"name": "w", "robot_radius": 0.5, "Xmax": 6.0, "Ymax": 5.0, "obstacles": [[3.0, 1.5, 1.12]], "qI": [1.0, 1.0, 0.0], "qG": [5.0, 3.0, 0.0]}


def _without(key):
    data = dict(GOOD)
    del data[key]
    return json.dumps(data)


def _with(**changes):
    return json.dumps({**GOOD, **changes})


@pytest.mark.parametrize(
    "text, fragments",
    [
        (_without("qG"), ["missing", "qG"]),
        (_without("robot_radius"), ["missing", "robot_radius"]),
        ('{"robot_radius": 0.5, "Xmax": 6', ["not valid JSON"]),
        ("[1, 2, 3]", ["top level", "object"]),
        (_with(Xmax="six"), ["Xmax", "number", "six"]),
        (_with(robot_radius=None), ["robot_radius", "number"]),
        (_with(obstacles=[[3.0, 1.5, 1.12], [1.0, "a", 0.5]]), ["obstacle 1", "number"]),
        (_with(obstacles=[[3.0, 1.5]]), ["obstacle 0", "3 numbers"]),
        (_with(obstacles={"x": 1}), ["obstacles", "list"]),
        (_with(qI=[1.0, 1.0, 0.0, 4.0]), ["qI", "2 or 3 numbers"]),
        (_with(qG=[5.0]), ["qG", "2 or 3 numbers"]),
        (_with(qG=[3.0, 1.5]), ["qG", "collision", "obstacle 0"]),  # valid file, bad geometry
        (_with(obstacles=[[3.0, 1.5, -1.0]]), ["obstacle 0", "radius", "positive"]),
        (_with(Xmax=0.9), ["Xmax", "2r"]),
        (_with(solvable="yes"), ["solvable"]),
    ],
)
def test_bad_world_file_exits_2_with_one_line(tmp_path, text, fragments):
    file = tmp_path / "bad.json"
    file.write_text(text)
    done = _main(["--world", str(file), "--save", str(tmp_path / "never.png")])
    assert done.returncode == 2, (done.returncode, done.stdout, done.stderr)
    assert "Traceback" not in done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), done.stderr
    for fragment in fragments:
        assert fragment in lines[0], (fragment, lines[0])
    assert not (tmp_path / "never.png").exists()


def test_missing_world_file_exits_2(tmp_path):
    done = _main(["--world", str(tmp_path / "nowhere.json")])
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert done.stderr.strip().startswith("error: ") and "no such file" in done.stderr and len(done.stderr.strip().splitlines()) == 1


def test_bad_option_values_exit_2_without_traceback(tmp_path):
    for args in (["--pr", "1.5"], ["--seed", "-3"], ["--max-iterations", "0"], ["--time-limit", "-1"]):
        done = _main(args + ["--save", str(tmp_path / "x.png")])
        assert done.returncode == 2, (args, done.stderr)
        assert "Traceback" not in done.stderr and done.stderr.strip().splitlines()[-1].startswith("error: "), (args, done.stderr)


def test_beside_draws_a_second_planner_on_the_same_world(tmp_path):
    target = tmp_path / "two.png"
    done = _main(["--beside", "shortest", "--save", str(target)])
    assert done.returncode == 0, done.stderr
    assert "beside it, shortest: world course_default: solved" in done.stdout, done.stdout
    _assert_png(target)
    bad = _main(["--beside", "dijkstra", "--save", str(tmp_path / "bad.png")])
    assert bad.returncode == 2 and "unknown algorithm 'dijkstra'" in bad.stderr
