"""``python -m diskplan.grade``: the grader's command line (:mod:`diskplan.grade.cli`)."""

import sys

from diskplan.grade.cli import main

if __name__ == "__main__":
    sys.exit(main())
