"""Running submissions: one child process per submission and chunk of worlds, in parallel.

Each child (:mod:`diskplan.grade.child`) imports the submission's ``midterm.py`` with the
submission's folder first on ``sys.path`` and as its working directory, then takes worlds
one at a time on a private pipe and answers on another. The parent (this module) never
imports submission code; it enforces the time limit per call (a call that does not answer
in time is killed with its process group, and a new child takes the chunk's remaining
worlds), caps memory (``RLIMIT_AS`` in the child) and judges every answer
(:func:`diskplan.grade.judge.judge`).

Determinism: worlds are cut into chunks of ``worlds_per_child`` consecutive worlds,
whatever ``jobs`` is, and a child sees exactly its chunk in order; so a deterministic
submission gives the same results with ``jobs=1`` as with ``jobs=8``, and the results are
returned in the order of the submissions and worlds.
"""

from __future__ import annotations

import json
import os
import select
import signal
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field

from diskplan.grade.judge import WorldResult, failed_result, judge
from diskplan.random_worlds import GeneratedWorld

__all__ = ["GradeOptions", "SubmissionResult", "SubmissionProcess", "grade_submissions", "kill_all_children", "CHILD_SCRIPT"]

#: seconds a G.draw(ax) may take at least (the first one imports matplotlib)
DRAW_LIMIT = 30.0
#: the child's script, run by path (it must not be imported as part of the package)
CHILD_SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "child.py")


@dataclass
class GradeOptions:
    """How submissions are run.

    Attributes:
        time_limit: seconds per call (constructor and ``plan``), wall clock.
        memory_mb: the child's address-space cap in MiB (0: none).
        draw: check ``G.draw(ax)`` (matplotlib, Agg) after each call.
        obstacles_as: ``"tuples"`` (``(x, y, r)``) or ``"objects"`` (with ``.x .y .r``).
        output_limit: characters of each call's printed output kept.
        worlds_per_child: consecutive worlds one child takes (a new child per chunk).
        max_ratio: a valid path longer than this times the optimum is ``too_long`` (None: any).
        startup_limit: seconds for a child to import the submission.
        python: the interpreter the children run.
    """

    time_limit: float = 30.0
    memory_mb: int = 4096
    draw: bool = True
    obstacles_as: str = "tuples"
    output_limit: int = 4000
    worlds_per_child: int = 20
    max_ratio: float | None = None
    startup_limit: float = 120.0
    python: str = sys.executable


@dataclass
class SubmissionResult:
    """Every world's grade for one submission folder, in world order."""

    folder: str
    name: str
    results: list[WorldResult] = field(default_factory=list)
    broken: str | None = None
    load_notes: list = field(default_factory=list)

    def counts(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for r in self.results:
            out[r.status] = out.get(r.status, 0) + 1
        return out

    @property
    def all_right(self) -> bool:
        return self.broken is None and all(r.right for r in self.results)


def _child_environment() -> dict:
    env = dict(os.environ)
    for key in ("PYTHONPATH", "PYTHONSTARTUP", "PYTHONINSPECT", "PYTHONHOME"):
        env.pop(key, None)
    env.update(
        MPLBACKEND="Agg",
        PYTHONDONTWRITEBYTECODE="1",  # no __pycache__ left in the submission's folder
        PYTHONHASHSEED="0",  # set and dict-of-str orders as every run
        PYTHONUNBUFFERED="1",
        OPENBLAS_NUM_THREADS="1",
        OMP_NUM_THREADS="1",
        MKL_NUM_THREADS="1",
    )
    return env


class _Timeout(Exception):
    pass


class _Died(Exception):
    pass


#: the children alive, so that an interrupted run (Ctrl-C) can end them all
_LIVE: set = set()
_LIVE_LOCK = threading.Lock()


def kill_all_children() -> None:
    """Kill every child of this process's grading runs (for an interrupted run)."""
    with _LIVE_LOCK:
        children = list(_LIVE)
    for child in children:
        child.kill()


class SubmissionProcess:
    """One child running one submission: :meth:`start`, then :meth:`request` per world."""

    def __init__(self, folder: str, options: GradeOptions):
        self.folder = os.path.abspath(folder)
        self.options = options
        task_read, self._task_write = os.pipe()
        self._result_read, result_write = os.pipe()
        self._log = tempfile.TemporaryFile()
        arguments = [options.python, CHILD_SCRIPT, self.folder, str(task_read), str(result_write), str(int(options.memory_mb)), str(int(options.output_limit))]
        try:
            self.process = subprocess.Popen(
                arguments, cwd=self.folder, env=_child_environment(), stdin=subprocess.DEVNULL, stdout=self._log, stderr=subprocess.STDOUT,
                pass_fds=(task_read, result_write), start_new_session=True, close_fds=True,
            )
        finally:
            os.close(task_read)
            os.close(result_write)
        self._buffer = b""
        with _LIVE_LOCK:
            _LIVE.add(self)

    def _next_event(self, timeout: float) -> dict:
        deadline = time.monotonic() + timeout
        while b"\n" not in self._buffer:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise _Timeout()
            ready, _, _ = select.select([self._result_read], [], [], remaining)
            if not ready:
                raise _Timeout()
            data = os.read(self._result_read, 1 << 20)
            if not data:
                raise _Died()
            self._buffer += data
        line, self._buffer = self._buffer.split(b"\n", 1)
        try:
            event = json.loads(line)
        except ValueError:  # not the child's own line (the submission wrote to the pipe)
            self.kill()
            raise _Died() from None
        if not isinstance(event, dict):
            self.kill()
            raise _Died()
        return event

    def start(self) -> dict:
        """The child's first event: ``ready`` or ``broken`` (with the reason)."""
        try:
            return self._next_event(self.options.startup_limit)
        except _Timeout:
            self.kill()
            return {"event": "broken", "reason": f"importing midterm.py did not finish within {self.options.startup_limit:g} s"}
        except _Died:
            return {"event": "broken", "reason": f"the process died while importing midterm.py ({self.death()})"}

    def send(self, task: dict) -> None:
        data = (json.dumps(task) + "\n").encode()
        try:
            while data:
                written = os.write(self._task_write, data)
                data = data[written:]
        except OSError as error:
            raise _Died() from error

    def request(self, task: dict, timeout: float) -> dict:
        """Send a task, wait for its answer (raises _Timeout or _Died)."""
        self.send(task)
        return self._next_event(timeout)

    def wait_event(self, timeout: float) -> dict:
        return self._next_event(timeout)

    def death(self) -> str:
        """How the child ended, in words, with the end of its own output."""
        try:
            code = self.process.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.kill()
            code = self.process.returncode
        if code is not None and code < 0:
            name = signal.Signals(-code).name if -code in signal.valid_signals() else str(-code)
            words = f"killed by {name}" + (" (out of memory?)" if name == "SIGKILL" else "")
        else:
            words = f"exit status {code}"
        self._log.seek(0, os.SEEK_END)
        size = self._log.tell()
        self._log.seek(max(0, size - 600))
        lines = [line.strip() for line in self._log.read().decode("utf-8", "replace").splitlines() if line.strip()]
        return words + (f"; its last output: {lines[-1][-300:]}" if lines else "")

    def kill(self) -> None:
        try:
            os.killpg(self.process.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
        self.process.wait()

    def close(self) -> None:
        if self.process.poll() is None:
            try:
                self.send({"op": "quit"})
                self.process.wait(timeout=5)
            except (_Died, subprocess.TimeoutExpired):
                pass
            self.kill()
        for fd in (self._task_write, self._result_read):
            try:
                os.close(fd)
            except OSError:
                pass
        self._log.close()
        with _LIVE_LOCK:
            _LIVE.discard(self)


def _course_configuration(q) -> list[float]:
    """qI / qG as the course passes them: 3 floats (a heading 0 added to a 2-entry one)."""
    values = [float(v) for v in q]
    return values + [0.0] if len(values) == 2 else values


def _world_task(index: int, world: GeneratedWorld, options: GradeOptions) -> dict:
    return {
        "op": "plan", "id": index, "draw": options.draw, "obstacles_as": options.obstacles_as,
        "world": {"robot_radius": world.robot_radius, "Xmax": world.Xmax, "Ymax": world.Ymax, "obstacles": [list(o) for o in world.obstacles], "qI": _course_configuration(world.qI), "qG": _course_configuration(world.qG)},
    }


class _Results(list):
    """The results of a chunk; each one appended is also reported (progress)."""

    def __init__(self, report: Callable[[WorldResult], None]):
        super().__init__()
        self._report = report

    def append(self, result: WorldResult) -> None:
        super().append(result)
        self._report(result)


def _grade_chunk(folder: str, worlds: Sequence[GeneratedWorld], indices: list[int], options: GradeOptions, broken: dict, lock: threading.Lock, report: Callable[[WorldResult], None], stop: threading.Event) -> tuple[list[WorldResult], dict | None]:
    """Grade worlds ``indices`` with one child (a new one after a timeout or a crash)."""
    results: list[WorldResult] = _Results(report)
    pending = list(indices)
    child: SubmissionProcess | None = None
    first_ready = None
    grace = min(1.0, 0.5 * options.time_limit)
    try:
        while pending and not stop.is_set():
            if child is None:
                with lock:
                    known = broken.get(folder)
                if known is not None:
                    ready = known
                else:
                    child = SubmissionProcess(folder, options)
                    ready = child.start()
                if ready.get("event") != "ready":
                    with lock:
                        broken.setdefault(folder, ready)
                    for i in pending:
                        results.append(failed_result(i, worlds[i], "broken", ready.get("reason", "the submission could not be loaded")))
                    return results, ready
                if first_ready is None:
                    first_ready = ready
            i = pending.pop(0)
            world = worlds[i]
            try:
                event = child.request(_world_task(i, world, options), options.time_limit + grace)
            except _Timeout:
                child.kill()
                child.close()
                child = None
                results.append(failed_result(i, world, "timeout", f"no answer within the time limit of {options.time_limit:g} s: killed", seconds=options.time_limit))
                continue
            except _Died:
                words = child.death()
                child.close()
                child = None
                results.append(failed_result(i, world, "crashed", f"the process died during the call ({words})"))
                continue
            try:
                result = judge(i, world, event, max_ratio=options.max_ratio)
            except Exception as error:  # one strange answer must not stop a class's run
                result = failed_result(i, world, "bad_return", f"the grader could not read the answer ({type(error).__name__}: {error})", seconds=event.get("seconds"))
            if result.seconds is not None and result.seconds > options.time_limit:
                result = failed_result(i, world, "timeout", f"answered after {result.seconds:.3g} s, over the time limit of {options.time_limit:g} s", seconds=result.seconds, output=result.output, output_chars=result.output_chars)
            if not options.draw:
                result.draw = "skipped"
            elif not event.get("graph", {}).get("draw"):
                result.draw = f"G (a {event['graph'].get('type')}) has no draw method" if "graph" in event else "not checked"
            else:
                draw_limit = max(options.time_limit, DRAW_LIMIT)  # the first draw imports matplotlib
                try:
                    drawn = child.wait_event(draw_limit + grace)
                    result.draw = "ok" if drawn.get("ok") else f"failed: {drawn.get('error')}"
                except _Timeout:
                    child.kill()
                    child.close()
                    child = None
                    result.draw = f"timed out (over {draw_limit:g} s)"
                except _Died:
                    words = child.death()
                    child.close()
                    child = None
                    result.draw = f"the process died while drawing ({words})"
            results.append(result)
    finally:
        if child is not None:
            child.close()
    return results, first_ready


def _chunks(count: int, size: int) -> list[list[int]]:
    return [list(range(s, min(s + size, count))) for s in range(0, count, max(1, size))]


def grade_submissions(
    folders: Sequence[str],
    worlds: Sequence[GeneratedWorld],
    options: GradeOptions,
    *,
    jobs: int = 1,
    names: Sequence[str] | None = None,
    progress: Callable[[str, WorldResult, int, int], None] | None = None,
) -> list[SubmissionResult]:
    """Grade every submission folder on every world, ``jobs`` children at a time.

    Args:
        folders: submission folders (each checked to hold a ``midterm.py`` by the caller;
            one without is graded ``broken``).
        worlds: the worlds, with their answers.
        options: how to run them (:class:`GradeOptions`).
        jobs: children at once (threads of this process wait for them).
        names: display names of the folders (default: the folders).
        progress: called as ``progress(name, result, done, total)`` after each world.

    Returns:
        One :class:`SubmissionResult` per folder, in order, each with its worlds in order.
    """
    names = list(names) if names is not None else [str(f) for f in folders]
    out = [SubmissionResult(os.path.abspath(f), n) for f, n in zip(folders, names)]
    broken: dict = {}
    lock = threading.Lock()
    total = len(folders) * len(worlds)
    done = 0
    tasks = []
    for s, folder in enumerate(out):
        if not os.path.isfile(os.path.join(folder.folder, "midterm.py")):
            present = sorted(f for f in os.listdir(folder.folder) if f.endswith(".py"))
            folder.broken = "no midterm.py in the folder" + (f" (its Python files: {', '.join(present[:10])})" if present else " (it has no Python files)")
            folder.results = [failed_result(i, w, "broken", folder.broken) for i, w in enumerate(worlds)]
            done += len(worlds)
            continue
        tasks += [(s, chunk) for chunk in _chunks(len(worlds), options.worlds_per_child)]
    gathered: dict[tuple[int, int], WorldResult] = {}
    counter = [done]

    def reporter(s: int) -> Callable[[WorldResult], None]:
        def report(result: WorldResult) -> None:
            with lock:
                counter[0] += 1
                if progress is not None:
                    progress(out[s].name, result, counter[0], total)
        return report

    pool = ThreadPoolExecutor(max_workers=max(1, jobs))
    stop = threading.Event()
    try:
        futures = {pool.submit(_grade_chunk, out[s].folder, worlds, chunk, options, broken, lock, reporter(s), stop): s for s, chunk in tasks}
        for future in as_completed(futures):
            s = futures[future]
            results, ready = future.result()
            if ready is not None and ready.get("event") == "ready" and not out[s].load_notes:
                out[s].load_notes = list(ready.get("notes", []))
            for r in results:
                gathered[(s, r.index)] = r
    except BaseException:
        # Interrupted (or a bug): no chunk is started any more, and no child outlives us.
        stop.set()
        pool.shutdown(wait=False, cancel_futures=True)
        kill_all_children()
        raise
    pool.shutdown()
    for s, submission in enumerate(out):
        if submission.broken is None:
            submission.results = [gathered[(s, i)] for i in range(len(worlds))]
            reasons = {r.message for r in submission.results if r.status == "broken"}
            if reasons:
                submission.broken = sorted(reasons)[0]
    return out

