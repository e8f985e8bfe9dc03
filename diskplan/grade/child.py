"""The grader's child process: runs one submission's ``midterm.py``, one world at a time.

Run as a script by :mod:`diskplan.grade.runner` (never imported by the package)::

    python child.py SUBMISSION_FOLDER TASK_FD RESULT_FD MEMORY_MB OUTPUT_LIMIT

It puts the submission's folder first on ``sys.path`` (and makes it the working directory)
before anything else, so the submission's own ``queue.py``, ``graph.py``, ... shadow the
standard library's and nothing of the grader's; it imports only standard modules that do
not import ``queue`` before the submission does, and never imports ``diskplan``. It judges
nothing: it calls the submission and sends back what it returned, encoded faithfully
(:func:`encode`), on a private pipe (``RESULT_FD``), one JSON line per event; tasks come
on another (``TASK_FD``). The submission's prints go to a bounded capture per call, not to
the grader. The parent enforces the time limit (it kills this process).
"""

import importlib
import io
import json
import os
import sys
import time
import traceback
from numbers import Integral, Real

#: vertices of a returned path encoded at most (a longer path is reported as such)
MAX_VERTICES = 1_000_000


class Capture:
    """A text stream that keeps the first ``limit`` characters written and counts the rest."""

    encoding = "utf-8"
    errors = "replace"

    def __init__(self, limit):
        self.limit, self.kept, self.total, self.parts = limit, 0, 0, []

    def write(self, text):
        text = str(text)
        self.total += len(text)
        if self.kept < self.limit:
            part = text[: self.limit - self.kept]
            self.parts.append(part)
            self.kept += len(part)
        return len(text)

    def writelines(self, lines):
        for line in lines:
            self.write(line)

    def flush(self):
        pass

    def isatty(self):
        return False

    def fileno(self):
        raise io.UnsupportedOperation("the grader captures this stream: it has no file descriptor")

    def text(self):
        return "".join(self.parts)


def _type_name(value):
    kind = type(value)
    module = getattr(kind, "__module__", "")
    return kind.__name__ if module in ("builtins", "") else f"{module}.{kind.__name__}"


def _short_repr(value, limit=120):
    try:
        text = repr(value)
    except BaseException as error:  # a broken __repr__ is the submission's business
        text = f"<repr failed: {type(error).__name__}>"
    return text if len(text) <= limit else text[: limit - 3] + "..."


def encode(value, depth=0):
    """``value`` as JSON data the parent decodes into the same structure: floats and ints
    as numbers, bools, None and strings as themselves, lists / tuples / numpy arrays as
    tagged containers (3 levels deep: path, vertex, entry), numpy scalars tagged with their
    type, anything else as its type's name and repr."""
    if value is None or isinstance(value, bool):
        return value
    if isinstance(value, str):
        return value[:200]
    if type(value) is float:
        return value
    if type(value) is int:
        return value if abs(value) < (1 << 1000) else {"opaque": "int", "repr": _short_repr(value)}
    kind = type(value)
    if kind.__module__ == "numpy" and hasattr(value, "dtype") and hasattr(value, "tolist"):
        if getattr(value, "ndim", 0) == 0:
            item = value.item()
            if isinstance(item, (bool, int, float)) and not (isinstance(item, int) and abs(item) >= (1 << 1000)):
                return {"scalar": str(value.dtype), "value": item}
        elif depth < 3 and value.dtype.kind in "biuf" and value.size <= 3 * MAX_VERTICES:
            return {"ndarray": str(value.dtype), "shape": list(value.shape), "items": value.reshape(-1).tolist()}
        elif depth < 3 and value.dtype.kind == "O" and value.ndim == 1 and len(value) <= MAX_VERTICES:
            return {"ndarray": "object", "shape": list(value.shape), "items": [encode(v, depth + 1) for v in value]}
    if depth < 3 and kind in (list, tuple):
        items = value[:MAX_VERTICES]
        return {kind.__name__: [encode(v, depth + 1) for v in items], **({"length": len(value)} if len(value) > MAX_VERTICES else {})}
    if isinstance(value, Real) and not isinstance(value, Integral):
        try:
            return {"scalar": _type_name(value), "value": float(value)}
        except BaseException:
            pass
    return {"opaque": _type_name(value), "repr": _short_repr(value)}


def _send(stream, event):
    stream.write(json.dumps(event, allow_nan=True) + "\n")
    stream.flush()


def _exception(error):
    lines = traceback.format_exception(type(error), error, error.__traceback__)
    try:
        message = str(error)
    except BaseException:
        message = "<str failed>"
    message = message if len(message) <= 300 else message[:297] + "..."
    return {"type": type(error).__name__, "message": message, "traceback": "".join(lines)[-4000:]}


class _Obstacle:
    """An obstacle as the course's ``main.py`` makes them: an object with ``.x .y .r``."""

    __slots__ = ("x", "y", "r")

    def __init__(self, x, y, r):
        self.x, self.y, self.r = x, y, r

    def __repr__(self):
        return f"CircularObstacle(x={self.x!r}, y={self.y!r}, r={self.r!r})"


def _graph_facts(G):
    facts = {"type": _type_name(G), "draw": callable(getattr(G, "draw", None))}
    counter = getattr(G, "num_vertices", None)
    if callable(counter):
        try:
            count = counter()
            facts["vertices"] = count if isinstance(count, Integral) and not isinstance(count, bool) else _short_repr(count)
        except BaseException as error:
            facts["vertices_error"] = f"{type(error).__name__}: {_short_repr(str(error))}"
    return facts


def _plan(cls, task, limit):
    """One world: construct, plan, describe what came back."""
    world = task["world"]
    if task.get("obstacles_as") == "objects":
        obstacles = [_Obstacle(float(x), float(y), float(r)) for x, y, r in world["obstacles"]]
    else:
        obstacles = [(float(x), float(y), float(r)) for x, y, r in world["obstacles"]]
    qI, qG = tuple(float(v) for v in world["qI"]), tuple(float(v) for v in world["qG"])
    event = {"event": "planned", "id": task["id"]}
    capture = Capture(limit)
    saved = sys.stdout, sys.stderr
    sys.stdout = sys.stderr = capture
    began = time.perf_counter()
    G = None
    try:
        planner = cls(float(world["robot_radius"]), float(world["Xmax"]), float(world["Ymax"]), obstacles)
        built = time.perf_counter()
        event["construct_seconds"] = built - began
        returned = planner.plan(qI, qG)
        event["plan_seconds"] = time.perf_counter() - built
        event["status"] = "returned"
        event["returned_type"] = _type_name(returned)
        if type(returned) in (tuple, list) and len(returned) == 2:
            G, path = returned
            event["path"] = encode(path)
            event["graph"] = _graph_facts(G)
        else:
            event["returned"] = {"type": _type_name(returned), "length": len(returned) if type(returned) in (tuple, list) else None, "repr": _short_repr(returned)}
    except BaseException as error:  # SystemExit and KeyboardInterrupt too: the grader survives
        event["status"] = "raised"
        event["exception"] = _exception(error)
    finally:
        event["seconds"] = time.perf_counter() - began
        sys.stdout, sys.stderr = saved
    event["output"], event["output_chars"] = capture.text(), capture.total
    return event, G


def _draw(G, limit):
    capture = Capture(limit)
    saved = sys.stdout, sys.stderr
    sys.stdout = sys.stderr = capture
    began = time.perf_counter()
    event = {"event": "drawn"}
    try:
        from matplotlib.figure import Figure  # the first draw pays for the import

        figure = Figure()
        G.draw(figure.add_subplot())
        event["ok"] = True
    except BaseException as error:
        event["ok"] = False
        info = _exception(error)
        event["error"] = f"{info['type']}: {info['message']}"
    finally:
        sys.stdout, sys.stderr = saved
    event["seconds"] = time.perf_counter() - began
    return event


def _watch_parent():
    """End this process when the grader is gone (a submission stuck in a loop would
    otherwise outlive it): a daemon thread that looks once a second."""
    import threading

    parent = os.getppid()

    def watch():
        while True:
            time.sleep(1.0)
            if os.getppid() != parent:
                os._exit(70)

    threading.Thread(target=watch, name="grader-watchdog", daemon=True).start()


def main(argv):
    folder, task_fd, result_fd, memory_mb, limit = argv[1], int(argv[2]), int(argv[3]), int(argv[4]), int(argv[5])
    _watch_parent()
    here = os.path.dirname(os.path.abspath(__file__))
    # The submission first; this file's folder (diskplan/grade) never.
    sys.path[:] = [folder] + [p for p in sys.path if p and os.path.abspath(p) != here]
    os.chdir(folder)
    sys.argv = [os.path.join(folder, "midterm.py")]
    results = os.fdopen(result_fd, "w", encoding="utf-8")
    tasks = os.fdopen(task_fd, "r", encoding="utf-8")
    notes = []
    try:
        import resource
        import signal

        if memory_mb > 0:
            cap = memory_mb * 1024 * 1024
            resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
        # Output at the level of file descriptors goes to a file; keep it bounded.
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (64 << 20, 64 << 20))
    except (ImportError, ValueError, OSError, AttributeError) as error:
        notes.append(f"limits not set: {type(error).__name__}: {error}")
    capture = Capture(limit)
    saved = sys.stdout, sys.stderr
    sys.stdout = sys.stderr = capture
    began = time.perf_counter()
    ready = {"event": "ready", "notes": notes}
    try:
        # The submission's midterm.py (its folder is first on sys.path), by name: this
        # package never imports the course's top-level modules, and the child is no part
        # of the package's import graph.
        midterm = importlib.import_module("midterm")
        cls = getattr(midterm, "CircularMobileRobotPathPlanning", None)
        if cls is None:
            names = sorted(n for n in vars(midterm) if not n.startswith("_"))
            ready = {"event": "broken", "reason": "midterm.py has no CircularMobileRobotPathPlanning" + (f" (it defines: {', '.join(names[:12])}{', ...' if len(names) > 12 else ''})" if names else " (it defines nothing)")}
        elif not callable(cls):
            ready = {"event": "broken", "reason": f"midterm.CircularMobileRobotPathPlanning is a {type(cls).__name__}, not a class"}
    except BaseException as error:
        info = _exception(error)
        ready = {"event": "broken", "reason": f"importing midterm.py raised {info['type']}: {info['message']}", "exception": info}
    finally:
        sys.stdout, sys.stderr = saved
    ready.update(seconds=time.perf_counter() - began, output=capture.text(), output_chars=capture.total)
    _send(results, ready)
    if ready["event"] != "ready":
        return 0
    for line in tasks:
        task = json.loads(line)
        if task.get("op") == "quit":
            break
        event, G = _plan(cls, task, limit)
        _send(results, event)
        if task.get("draw") and event.get("graph", {}).get("draw"):
            drawn = _draw(G, limit)
            drawn["id"] = task["id"]
            _send(results, drawn)
        del G
    return 0


if __name__ == "__main__":
    code = main(sys.argv)
    sys.stdout.flush()
    os._exit(code)  # no atexit handlers of the submission's
