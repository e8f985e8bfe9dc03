"""python -m diskplan.grade: planted submissions (tests/submissions/*) each caught and named
right, this package graded right, the same results for any --jobs, the outputs (JSON,
Gradescope, the report), and clear errors for the grader's own input.

The grader runs every submission in child processes; these tests keep them few (one per
submission and a handful of worlds) and the time limit short."""

from __future__ import annotations

import contextlib
import io
import json
import os
import sys

import pytest

from diskplan.grade import GradeOptions, grade_submissions, main
from diskplan.grade.output import EXIT_BROKEN, EXIT_OK, EXIT_USAGE, EXIT_WRONG
from diskplan.random_worlds import world_series
from diskplan.world.scenario import Scenario, save_world

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLANTED = os.path.join(ROOT, "tests", "submissions")

#: three small worlds: the course's (a path exists, the straight line collides), an open one
#: (the straight line is free) and one whose gaps are narrower than the robot (no path; a
#: planner that forgets the robot's radius goes straight through)
WORLDS = [
    Scenario("course", 0.5, 6.0, 5.0, [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)], (1.0, 1.0, 0.0), (5.0, 3.0, 0.0)),
    Scenario("open", 0.5, 6.0, 5.0, [(3.0, 4.2, 0.5)], (1.0, 1.0, 0.0), (5.0, 2.0, 0.0)),
    Scenario("closed_gaps", 0.5, 8.0, 6.0, [(4.0, 0.4 + 1.6 * k, 0.6) for k in range(5)], (1.0, 2.8, 0.0), (7.0, 2.8, 0.0)),
]


def _run(argv):
    """main(argv) with stdout and stderr captured: (exit status, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as stop:  # argparse's usage errors
            code = stop.code
    return code, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def world_folder(tmp_path_factory):
    folder = tmp_path_factory.mktemp("worlds")
    for i, world in enumerate(WORLDS):
        save_world(world, str(folder / f"{i}-{world.name}.json"))
    return str(folder)


@pytest.fixture(scope="module")
def worlds(world_folder):
    from diskplan.grade import load_worlds

    return load_worlds(world_folder)


@pytest.fixture(scope="module")
def planted(worlds):
    names = ["vertices_only", "wrong_endpoints", "hangs", "raises", "forgets_radius", "numpy_paths", "own_queue", "no_class", "hogs_memory"]
    options = GradeOptions(time_limit=0.5, draw=False, memory_mb=2048)
    results = grade_submissions([os.path.join(PLANTED, n) for n in names], worlds, options, jobs=2, names=names)
    return {s.name: s for s in results}


def _statuses(submission):
    return [r.status for r in submission.results]


def test_the_worlds_answers(worlds):
    assert [w.solvable for w in worlds] == [True, True, False]
    assert "closed barrier" in str(worlds[2].certificate)


def test_a_submission_that_checks_only_vertices(planted):
    sub = planted["vertices_only"]
    assert _statuses(sub) == ["invalid", "ok", "wrong"]
    (hit,) = sub.results[0].verdict.violations
    assert (hit.kind, hit.segment, hit.obstacle) == ("collision", 0, 0) and hit.clearance < 0
    assert "segment 0" in sub.results[0].message and "obstacle 0" in sub.results[0].message
    assert "no path exists: obstacles 0, 1, 2, 3 and the top, left and bottom walls form a closed barrier" in sub.results[2].message


def test_a_submission_with_wrong_endpoints(planted):
    sub = planted["wrong_endpoints"]
    assert _statuses(sub) == ["invalid", "invalid", "wrong"]
    assert sub.results[1].verdict.kinds == ["start", "goal"]
    assert "is not qI's position" in sub.results[1].message


def test_a_submission_that_hangs_is_killed_at_the_limit(planted):
    sub = planted["hangs"]
    assert _statuses(sub) == ["timeout", "missed", "ok"]  # the next worlds in a new process
    assert "no answer within the time limit of 0.5 s: killed" in sub.results[0].message
    assert "returned [] but a path exists (the shortest is" in sub.results[1].message


def test_a_submission_that_raises_prints_exits_or_dies(planted):
    sub = planted["raises"]
    assert _statuses(sub) == ["raised", "raised", "crashed"]
    first = sub.results[0]
    assert first.exception["type"] == "ZeroDivisionError" and "ZeroDivisionError: division by zero" in first.message
    assert first.output_chars >= 3_000_000 and len(first.output) <= 4000  # captured, truncated
    assert sub.results[1].exception["type"] == "SystemExit" and sub.results[1].output.strip() == "giving up"
    assert "exit status 7" in sub.results[2].message


def test_a_path_where_none_exists_is_shown_with_the_proof(planted):
    sub = planted["forgets_radius"]
    assert _statuses(sub) == ["missed", "ok", "wrong"]
    assert "returned a path but no path exists" in sub.results[2].message and "closed barrier" in sub.results[2].message


def test_numpy_arrays_are_accepted_when_valid(planted):
    sub = planted["numpy_paths"]
    assert _statuses(sub) == ["ok", "ok", "ok"]  # the last an empty (0, 2) array: no path, right
    assert any("numpy array" in note for note in sub.results[0].notes)
    assert sub.results[0].ratio >= 1.0


def test_own_queue_shadows_the_standard_one_in_the_child_only(planted):
    assert _statuses(planted["own_queue"]) == ["ok", "ok", "ok"]
    # This process imported nothing of any submission (its queue.py, graph.py, midterm.py).
    loaded = [name for name, m in list(sys.modules.items()) if (getattr(m, "__file__", None) or "").startswith(PLANTED)]
    assert loaded == []


def test_broken_and_memory_hungry_submissions(planted):
    sub = planted["no_class"]
    assert _statuses(sub) == ["broken"] * 3
    assert sub.broken == "midterm.py has no CircularMobileRobotPathPlanning (it defines: ANSWER, plan)"
    hog = planted["hogs_memory"]
    assert _statuses(hog) == ["raised"] * 3 and hog.results[0].exception["type"] == "MemoryError"


def test_draw_is_checked_in_the_child(worlds):
    subs = grade_submissions([os.path.join(PLANTED, n) for n in ("numpy_paths", "wrong_endpoints")], worlds[1:2], GradeOptions(time_limit=20), jobs=2)
    assert [s.results[0].draw for s in subs] == ["ok", "failed: NotImplementedError: draw is not written yet"]


def test_same_results_for_any_number_of_jobs():
    worlds = world_series(8, 5)
    folders = [os.path.join(PLANTED, n) for n in ("vertices_only", "forgets_radius")]

    def key(subs):
        return [[(r.index, r.status, r.message, r.length, r.ratio) for r in s.results] for s in subs]

    one = grade_submissions(folders, worlds, GradeOptions(draw=False, worlds_per_child=8), jobs=1)
    many = grade_submissions(folders, worlds, GradeOptions(draw=False, worlds_per_child=3), jobs=2)
    assert key(one) == key(many)
    assert {r.status for s in one for r in s.results} >= {"ok", "invalid", "wrong"}


def test_this_package_is_graded_right():
    # The repository root is a submission folder (midterm.py); obstacles as objects with .x .y .r.
    code, out, err = _run([ROOT, "--worlds", "6", "--seed", "2027", "--obstacles", "objects", "--json", "--quiet", "--jobs", "1"])
    data = json.loads(out)
    (sub,) = data["submissions"]
    assert code == EXIT_OK, [(r["status"], r["message"]) for r in sub["results"]]
    assert sub["counts"] == {"ok": 6} and {r["draw"] for r in sub["results"]} == {"ok"}
    assert {r["solvable"] for r in sub["results"]} == {True, False}


def test_the_command_line_outputs(world_folder, tmp_path):
    report, gradescope = tmp_path / "report", tmp_path / "results" / "results.json"
    code, out, err = _run([os.path.join(PLANTED, "vertices_only"), "--worlds", world_folder, "--no-draw", "--jobs", "1", "--json", "--report", str(report), "--gradescope", str(gradescope), "--points-per-world", "2"])
    assert code == EXIT_WRONG
    data = json.loads(out)
    assert data["submissions"][0]["counts"] == {"invalid": 1, "ok": 1, "wrong": 1} and data["exit_status"] == EXIT_WRONG
    assert data["submissions"][0]["results"][0]["path"] == [[1.0, 1.0], [5.0, 3.0]]  # kept for answers not right
    results = json.loads(gradescope.read_text())
    assert results["score"] == 2.0 and [t["max_score"] for t in results["tests"]] == [2.0] * 3
    assert [t["score"] for t in results["tests"]] == [0.0, 2.0, 0.0] and "collision" not in results["tests"][0]["name"]
    assert results["tests"][0]["output"].startswith("invalid: segment 0")
    text = (report / "report.md").read_text()
    assert "segment 0 (1, 1) -> (5, 3): the robot overlaps obstacle 0" in text and "closed barrier" in text
    assert sorted(p.name for p in report.glob("*.png")) == ["vertices_only-world000.png", "vertices_only-world002.png"]
    assert "grade: [3/3] answers graded" in err
    # The table instead of JSON.
    code, out, _ = _run([os.path.join(PLANTED, "vertices_only"), "--worlds", world_folder, "--no-draw", "--quiet"])
    assert code == EXIT_WRONG and out.splitlines()[0].split()[:6] == ["submission", "worlds", "ok", "wrong", "invalid", "draw"]


def test_the_graders_own_input_gets_clear_errors(tmp_path, world_folder):
    code, _, err = _run([str(tmp_path / "missing")])
    assert code == EXIT_USAGE and "no such folder" in err
    (tmp_path / "file.py").write_text("")
    code, _, err = _run([str(tmp_path / "file.py")])
    assert code == EXIT_USAGE and "not a folder" in err
    for bad in ("0", "-3", "many"):
        code, _, err = _run([ROOT, "--worlds", bad])
        assert code == EXIT_USAGE and "--worlds must be" in err, (bad, err)
    code, _, err = _run([ROOT, ROOT, "--gradescope", str(tmp_path / "r.json")])
    assert code == EXIT_USAGE and "--gradescope grades one SUBMISSION, got 2" in err
    (tmp_path / "empty").mkdir()
    code, _, err = _run([ROOT, "--worlds", str(tmp_path / "empty")])
    assert code == EXIT_USAGE and "no .json world files" in err
    (tmp_path / "student").mkdir()
    (tmp_path / "student" / "Midterm.py").write_text("")
    code, out, err = _run([str(tmp_path / "student"), "--worlds", world_folder, "--quiet"])
    assert code == EXIT_BROKEN and "no midterm.py in the folder (its Python files: Midterm.py)" in out
    code, out, err = _run([os.path.join(PLANTED, "no_class"), "--worlds", world_folder])
    assert code == EXIT_BROKEN and "could not be graded: midterm.py has no CircularMobileRobotPathPlanning" in err
