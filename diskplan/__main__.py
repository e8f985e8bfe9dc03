"""``python -m diskplan``: the command line (:mod:`diskplan.cli`)."""

import sys

from diskplan.cli import main

if __name__ == "__main__":
    sys.exit(main())
