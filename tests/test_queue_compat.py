"""queue.py shadows the standard library's ``queue``: both import orders must keep working.

Each check runs in a fresh interpreter (the import order is the point), with the project
root first on sys.path as ``python main.py`` and graders have it, except where the
standard ``queue`` must be imported first.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _env():
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    env["MPLBACKEND"] = "Agg"
    return env


def _run_script(tmp_path, source, cwd=ROOT, root_first=True, timeout=120):
    """Run ``source`` as a script file; with ``root_first`` it starts by putting ROOT first on sys.path."""
    prelude = f"import sys\nsys.path.insert(0, {ROOT!r})\n" if root_first else "import sys\n"
    script = tmp_path / "check.py"
    script.write_text(prelude + textwrap.dedent(source))
    done = subprocess.run([sys.executable, str(script)], cwd=cwd, env=_env(), capture_output=True, text=True, timeout=timeout)
    assert done.returncode == 0, f"exit {done.returncode}\nstdout:\n{done.stdout}\nstderr:\n{done.stderr}"
    return done.stdout


def _run_c(source, cwd=ROOT, timeout=120):
    """``python -c`` from the root: sys.path[0] is the cwd, so the project's queue.py comes first."""
    done = subprocess.run([sys.executable, "-c", textwrap.dedent(source)], cwd=cwd, env=_env(), capture_output=True, text=True, timeout=timeout)
    assert done.returncode == 0, f"exit {done.returncode}\nstdout:\n{done.stdout}\nstderr:\n{done.stderr}"
    return done.stdout


def test_import_queue_gives_the_project_file_with_the_standard_api():
    out = _run_c(
        f"""
        import os, queue
        assert os.path.samefile(queue.__file__, os.path.join({ROOT!r}, "queue.py")), queue.__file__
        assert hasattr(queue, "QueueAstar") and hasattr(queue, "QueueBFS") and hasattr(queue, "QueueDFS")
        for name in ("Queue", "SimpleQueue", "LifoQueue", "PriorityQueue", "Empty", "Full"):
            assert hasattr(queue, name), name
        q = queue.Queue(maxsize=1)
        q.put(1)
        try:
            q.put_nowait(2)
        except queue.Full:
            pass
        else:
            raise AssertionError("Full not raised")
        assert q.get() == 1
        try:
            q.get_nowait()
        except queue.Empty:
            pass
        else:
            raise AssertionError("Empty not raised")
        s = queue.SimpleQueue(); s.put("a"); assert s.get() == "a" and s.empty()
        lifo = queue.LifoQueue(); [lifo.put(i) for i in range(3)]; assert [lifo.get() for _ in range(3)] == [2, 1, 0]
        pq = queue.PriorityQueue(); [pq.put(i) for i in (3, 1, 2)]; assert [pq.get() for _ in range(3)] == [1, 2, 3]
        try:
            queue.SimpleQueue().get(timeout=0.01)
        except queue.Empty:
            pass
        print("ok")
        """
    )
    assert out.strip() == "ok"


def test_thread_pool_executor_works_from_the_root():
    out = _run_c(
        """
        import queue
        assert hasattr(queue, "QueueAstar")
        from concurrent.futures import ThreadPoolExecutor, as_completed
        with ThreadPoolExecutor(max_workers=3) as pool:
            assert list(pool.map(lambda x: x * x, range(20))) == [x * x for x in range(20)]
            futures = [pool.submit(pow, 2, k) for k in range(5)]
            assert sorted(f.result() for f in as_completed(futures)) == [1, 2, 4, 8, 16]
        print("ok")
        """
    )
    assert out.strip() == "ok"


@pytest.mark.parametrize("method", ["fork", "spawn"])
def test_multiprocessing_pool_plans_in_workers(tmp_path, method):
    out = _run_script(
        tmp_path,
        f"""
        import multiprocessing
        import queue

        def plan(seed):
            import queue as q
            from midterm import CircularMobileRobotPathPlanning
            planner = CircularMobileRobotPathPlanning(0.5, 6, 5, [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)], seed=seed)
            G, p = planner.plan((1, 1), (5, 3))
            return hasattr(q, "QueueAstar"), p

        if __name__ == "__main__":
            assert hasattr(queue, "QueueAstar"), queue.__file__
            ctx = multiprocessing.get_context({method!r})
            with ctx.Pool(2) as pool:
                results = pool.map(plan, [1, 2, 1])
            assert all(p and p[0] == (1.0, 1.0) and p[-1] == (5.0, 3.0) for _, p in results)
            assert results[0][1] == results[2][1]  # same seed in different processes: same path
            # A multiprocessing queue raises the standard Empty, caught as the project's.
            mq = ctx.Queue()
            try:
                mq.get(timeout=0.05)
            except queue.Empty:
                pass
            print("ok", results[0][0])
        """,
    )
    assert out.split()[0] == "ok"


def test_logging_queue_handler_and_listener():
    out = _run_c(
        """
        import logging, logging.handlers, queue
        assert hasattr(queue, "QueueAstar")
        records = []
        class Collect(logging.Handler):
            def emit(self, record):
                records.append(record.getMessage())
        q = queue.Queue()
        listener = logging.handlers.QueueListener(q, Collect())
        listener.start()
        log = logging.getLogger("compat")
        log.setLevel(logging.INFO)
        log.propagate = False
        log.addHandler(logging.handlers.QueueHandler(q))
        for k in range(3):
            log.info("message %d", k)
        listener.stop()
        assert records == ["message 0", "message 1", "message 2"], records
        print("ok")
        """
    )
    assert out.strip() == "ok"


def test_standard_queue_first_then_the_project(tmp_path):
    # cwd is not the root, so the first `import queue` is the standard library's.
    out = _run_script(
        tmp_path,
        f"""
        import queue as standard
        assert not hasattr(standard, "QueueAstar"), standard.__file__
        sys.path.insert(0, {ROOT!r})
        import midterm
        planner = midterm.CircularMobileRobotPathPlanning(0.5, 6, 5, [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)], seed=0)
        G, p = planner.plan((1, 1), (5, 3))
        assert p and p[0] == (1.0, 1.0) and p[-1] == (5.0, 3.0)
        assert sys.modules["queue"] is standard
        import graph
        f = graph.frontiers
        assert f is not standard and hasattr(f, "QueueAstar")
        astar = f.QueueAstar(lambda x: 0.0)
        astar.insert("a", None, 0.0); astar.insert("b", "a", 2.0); astar.insert("c", "a", 1.0)
        assert [astar.pop() for _ in range(3)] == ["a", "c", "b"]
        # The package never imports the top-level queue.py; loaded by path, that file's
        # Empty and Queue are the standard ones, and its frontiers the package's.
        import importlib.util
        spec = importlib.util.spec_from_file_location("course_queue", {os.path.join(ROOT, "queue.py")!r})
        course = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(course)
        assert course.Empty is standard.Empty and course.Queue is standard.Queue and course.QueueAstar is f.QueueAstar
        try:
            standard.Queue().get_nowait()
        except course.Empty:
            pass
        import concurrent.futures
        with concurrent.futures.ThreadPoolExecutor(2) as pool:
            assert list(pool.map(abs, [-1, -2])) == [1, 2]
        print("ok")
        """,
        cwd=str(tmp_path),
        root_first=False,
    )
    assert out.strip() == "ok"


def test_standard_queue_empty_is_caught_as_the_projects_empty():
    out = _run_c(
        """
        import queue as project
        import importlib.util, os
        assert hasattr(project, "QueueAstar")
        # The standard module itself, loaded by path under another name: its Queue's Empty
        # is the C module's Empty, the very class the project re-exports.
        path = os.path.join(os.path.dirname(os.__file__), "queue.py")
        spec = importlib.util.spec_from_file_location("some_other_queue", path)
        standard = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(standard)
        for raise_empty in (lambda: standard.Queue().get_nowait(), lambda: standard.SimpleQueue().get_nowait(), lambda: project.Queue().get(timeout=0.01)):
            try:
                raise_empty()
            except project.Empty:
                pass
        assert project.Empty is standard.Empty
        print("ok")
        """
    )
    assert out.strip() == "ok"
