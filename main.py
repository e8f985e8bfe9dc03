"""The course's ``main.py``: plan a world, print the path and the motion plan, show or save
the figure. The command line itself is :mod:`diskplan.cli` (also ``python -m diskplan``);
``python main.py --help`` lists the options."""

import signal
import sys

from diskplan.cli import build_parser, format_path, main, plan_world

__all__ = ["build_parser", "format_path", "main", "plan_world"]

if __name__ == "__main__":
    if hasattr(signal, "SIGPIPE"):
        # `python main.py | head` ends quietly, as a Unix tool does, not with a traceback.
        signal.signal(signal.SIGPIPE, signal.SIG_DFL)
    sys.exit(main())
