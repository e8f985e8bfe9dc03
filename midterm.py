"""The course's ``midterm`` module: ``CircularMobileRobotPathPlanning`` and its companions.

Example (the course's)::

    from midterm import CircularMobileRobotPathPlanning
    planner = CircularMobileRobotPathPlanning(0.5, 6, 5, [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)])
    G, p = planner.plan((1, 1), (5, 3))

Every name is the package's own object (``midterm.CircularMobileRobotPathPlanning is
diskplan.CircularMobileRobotPathPlanning``).
"""

from diskplan.complete.certificate import BarrierCertificate
from diskplan.complete.contact_graph import find_barrier
from diskplan.motion.motion_plan import apply_motions, format_motions, motion_parameterisation, motions_from_path
from diskplan.path_planning import (
    ALGORITHMS,
    DEFAULT_LENGTH_TOLERANCE,
    DEFAULT_MAX_ITERATIONS,
    DEFAULT_TIME_LIMIT,
    CircularMobileRobotPathPlanning,
)

__all__ = [
    "ALGORITHMS",
    "BarrierCertificate",
    "CircularMobileRobotPathPlanning",
    "DEFAULT_LENGTH_TOLERANCE",
    "DEFAULT_MAX_ITERATIONS",
    "DEFAULT_TIME_LIMIT",
    "apply_motions",
    "find_barrier",
    "format_motions",
    "motion_parameterisation",
    "motions_from_path",
]
