"""Search frontiers for graph search (BFS, DFS, A*), plus the standard library's ``queue``.

This file shares its name with the standard library's ``queue`` module and shadows it
whenever the project root comes first on ``sys.path`` (``python main.py``, pytest from
the root). So that ``concurrent.futures``, ``multiprocessing`` and ``logging.handlers``
keep working then, it loads the real standard module and re-exports everything it
provides (``Queue``, ``SimpleQueue``, ``LifoQueue``, ``PriorityQueue``, ``Empty``,
``Full``, ...): the very same objects, so exceptions raised by one import are caught
by the other. The frontiers themselves live in the package (:mod:`diskplan.graphs.frontiers`), which
never imports this file, so the package works whichever ``queue`` was imported first.
"""

from __future__ import annotations

import importlib.util
import os
import sys


def _standard_queue_module():
    """The standard library's ``queue`` module: the one already imported, else loaded by path."""
    existing = sys.modules.get("queue")
    if existing is not None and existing is not sys.modules.get(__name__) and not hasattr(existing, "QueueAstar"):
        return existing
    cached = sys.modules.get("_standard_library_queue")
    if cached is not None:
        return cached
    # os.py lives in the standard library's directory, whatever the installation.
    path = os.path.join(os.path.dirname(os.__file__), "queue.py")
    spec = importlib.util.spec_from_file_location("_standard_library_queue", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules["_standard_library_queue"] = module
    spec.loader.exec_module(module)
    return module


_standard = _standard_queue_module()
for _name in dir(_standard):
    if not _name.startswith("__"):
        globals()[_name] = getattr(_standard, _name)
_STANDARD_NAMES = list(getattr(_standard, "__all__", [n for n in dir(_standard) if not n.startswith("_")]))
del _name

# The course's frontiers, after the standard names are in place: importing the package
# may import standard modules that use ``queue`` (concurrent.futures, logging.handlers).
from diskplan.graphs.frontiers import Frontier, QueueAstar, QueueBFS, QueueDFS, get_frontier  # noqa: E402

__all__ = _STANDARD_NAMES + ["Frontier", "QueueBFS", "QueueDFS", "QueueAstar", "get_frontier"]
