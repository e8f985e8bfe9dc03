"""State and motion validity: the collision checkers the planners ask.

A :class:`CollisionChecker` answers for points and for whole segments (free or not,
where the first contact is, how far a motion may go); :class:`DiskCollisionChecker` is
the exact one for a disk robot among disk obstacles. :func:`stopping_parameters` and
:func:`segments_free` ask any checker in one batched call where it offers one.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.random  # noqa: F401  (numpy imports it lazily: pay that at import, not in plan())

from diskplan.collision.disk_set import DiskObstacleSet
from diskplan.world.world import World

__all__ = ["CollisionChecker", "EmptyCollisionChecker", "DiskCollisionChecker", "stopping_parameters", "segments_free"]


# ------------------------------------------------------------------ collision checking
class CollisionChecker:
    """State and motion validity for a point robot in C-space.

    ``is_in_collision`` and ``is_checking_required`` are the course's interface; the
    segment methods are what exact planners need.
    """

    def is_in_collision(self, state: Sequence[float]) -> bool:
        """Whether the state is in collision (outside the free space)."""
        raise NotImplementedError

    def is_checking_required(self) -> bool:
        """Whether any state can be in collision at all."""
        return True

    def is_state_valid(self, state: Sequence[float]) -> bool:
        """Whether the state is collision-free."""
        return not self.is_in_collision(state)

    def is_segment_free(self, a: Sequence[float], b: Sequence[float]) -> bool:
        """Whether every point of the straight segment a-b is collision-free."""
        raise NotImplementedError

    def first_contact(self, a: Sequence[float], b: Sequence[float]) -> float | None:
        """Smallest t in [0, 1] where a + t (b - a) is in collision, or None."""
        raise NotImplementedError

    def stopping_parameter(self, a: np.ndarray, b: np.ndarray) -> float:
        """How far a planner may move from collision-free a toward b: 1.0 (all the way) or t < 1."""
        raise NotImplementedError

    def stopping_parameters(self, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
        """:meth:`stopping_parameter` for many motions: (K, 2) starts and ends -> (K,)."""
        return np.array([self.stopping_parameter(a, b) for a, b in zip(starts, ends)], dtype=float).reshape(len(starts))

    def stopping_configuration(self, a: Sequence[float], b: Sequence[float]) -> tuple[np.ndarray, bool]:
        """The stopping configuration q_s of the motion from a toward b.

        Returns ``(q_s, reached)``: ``q_s`` of shape (2,) is ``b`` itself if the whole
        segment is free (``reached`` True), else the last configuration before the
        first contact, backed off so that it is strictly free (possibly ``a``).
        """
        a = np.asarray(a, dtype=float)[:2]
        b = np.asarray(b, dtype=float)[:2]
        t = self.stopping_parameter(a, b)
        if t >= 1.0:
            return b.copy(), True
        return a + t * (b - a), False


class EmptyCollisionChecker(CollisionChecker):
    """No obstacles at all."""

    def is_in_collision(self, state: Sequence[float]) -> bool:
        return False

    def is_checking_required(self) -> bool:
        return False

    def is_segment_free(self, a: Sequence[float], b: Sequence[float]) -> bool:
        return True

    def first_contact(self, a: Sequence[float], b: Sequence[float]) -> float | None:
        return None

    def stopping_parameter(self, a: np.ndarray, b: np.ndarray) -> float:
        return 1.0

    def stopping_parameters(self, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
        return np.ones(len(starts))


class DiskCollisionChecker(CollisionChecker):
    """Exact collision checking for a disk robot among disk obstacles in a rectangle.

    A centre position is free iff it lies in [r, Xmax - r] x [r, Ymax - r] (walls may be
    touched) and farther than r + r_o from every obstacle centre (obstacles may not).
    A segment with both ends in the box stays in it (the box is convex), so segments are
    checked against the obstacles only, analytically.

    Args:
        world: the robot, its box and the obstacles (:class:`diskplan.world.World`; the
            robot's planning radius ``world.radius`` includes its margin).
        clearance: the margin (a length) that planners keep from obstacles at stopping
            configurations; default ``1e-9 * max(xmax, ymax)``, far above rounding
            error and far below any gap worth planning through.
    """

    def __init__(self, world: World, clearance: float | None = None):
        self.world = world
        self.clearance = 1e-9 * world.scale if clearance is None else float(clearance)
        self.obstacles = DiskObstacleSet.from_world(world, self.clearance)
        self.bounds = world.bounds

    def in_bounds(self, state: Sequence[float]) -> bool:
        """Whether the centre position lies in the closed box [R, Xmax - R] x [R, Ymax - R], exactly."""
        return self.world.in_box(state)

    def colliding_obstacle(self, state: Sequence[float]) -> int | None:
        """Index (in the caller's obstacle list) of an obstacle the robot at ``state``
        touches or overlaps, decided exactly (:meth:`diskplan.world.World.colliding_obstacle`)."""
        return self.world.colliding_obstacle(state)

    def is_in_collision(self, state: Sequence[float]) -> bool:
        return not self.world.in_box(state) or self.world.colliding_obstacle(state) is not None

    def is_checking_required(self) -> bool:
        return True

    def is_segment_free(self, a: Sequence[float], b: Sequence[float]) -> bool:
        return self.in_bounds(a) and self.in_bounds(b) and self.obstacles.segment_free(a, b)

    def first_contact(self, a: Sequence[float], b: Sequence[float]) -> float | None:
        return self.obstacles.first_contact(a, b)

    def stopping_parameter(self, a: np.ndarray, b: np.ndarray) -> float:
        return self.obstacles.stopping_parameter(a, b)

    def stopping_parameters(self, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
        return self.obstacles.stopping_parameters(starts, ends)


# Batched questions for any checker, whether or not it offers the batched method itself:
# the planners ask these rather than a checker's optional methods.
def stopping_parameters(collision_checker: CollisionChecker, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """``stopping_parameter`` of every motion starts[i] -> ends[i] ((K, 2) each): one call
    where the checker offers ``stopping_parameters``; (K,) array."""
    if len(starts) == 0:
        return np.ones(0)
    batched = getattr(collision_checker, "stopping_parameters", None)
    if batched is not None:
        return np.asarray(batched(starts, ends), dtype=float).reshape(len(starts))
    return np.array([collision_checker.stopping_parameter(a, b) for a, b in zip(starts, ends)], dtype=float)


def segments_free(collision_checker: CollisionChecker, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """Exact freeness of the segments starts[i]-ends[i] ((K, 2) each, starts free): (K,) bool.

    One batched call where the checker offers ``stopping_parameters`` (a motion that may
    be driven all the way is free; the test keeps the checker's clearance, so it can only
    err on the safe side), else ``is_segment_free`` segment by segment.
    """
    if len(starts) == 0:
        return np.zeros(0, dtype=bool)
    if getattr(collision_checker, "stopping_parameters", None) is not None:
        return stopping_parameters(collision_checker, starts, ends) >= 1.0
    return np.array([collision_checker.is_segment_free(a, b) for a, b in zip(starts, ends)], dtype=bool)
