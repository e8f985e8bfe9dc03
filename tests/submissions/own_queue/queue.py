"""This submission's own queue.py (as the course's): it shadows the standard library's
``queue``, re-exports the standard names (so that ``concurrent.futures`` keeps working) and
adds the course's BFS frontier."""

import collections
import importlib.util
import os
import sys

_spec = importlib.util.spec_from_file_location("_standard_queue", os.path.join(os.path.dirname(os.__file__), "queue.py"))
_standard = importlib.util.module_from_spec(_spec)
sys.modules["_standard_queue"] = _standard
_spec.loader.exec_module(_standard)
for _name in ("Queue", "SimpleQueue", "LifoQueue", "PriorityQueue", "Empty", "Full"):
    globals()[_name] = getattr(_standard, _name)


class QueueBFS:
    def __init__(self):
        self.items = collections.deque()

    def insert(self, item, parent=None):
        self.items.append(item)

    def pop(self):
        return self.items.popleft()

    def __len__(self):
        return len(self.items)
