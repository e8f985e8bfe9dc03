"""Random layouts with known answers for pytest: :func:`random_layouts`.

::

    import pytest
    from diskplan import CircularMobileRobotPathPlanning
    from diskplan.testing import random_layouts

    @pytest.mark.parametrize("world", random_layouts(20, seed=1), ids=str)
    def test_my_planner(world):
        planner = CircularMobileRobotPathPlanning(*world.planner_arguments(), seed=0)
        G, p = planner.plan(world.qI, world.qG)
        assert bool(p) == world.solvable

Each layout is a :class:`diskplan.random_worlds.GeneratedWorld` (``str(world)`` is its
name, a good test id), the same on every platform and in every later version
(:mod:`diskplan.random_worlds`, "Stability").
"""

from __future__ import annotations

from diskplan.random_worlds import WORLD_KINDS, GeneratedWorld, world_series

__all__ = ["random_layouts"]


def random_layouts(
    n: int,
    seed: int = 0,
    kinds: str | tuple[str, ...] = WORLD_KINDS,
    *,
    solvable: bool | None | str = "mixed",
    n_obstacles: int | None = None,
    optimum: bool = False,
) -> list[GeneratedWorld]:
    """``n`` random worlds with qI, qG and their answers, for ``pytest.mark.parametrize``.

    Args:
        n: how many (an int in [0, 10^6)).
        seed: an int >= 0; layout i is ``random_world(seed * 1_000_000 + i, ...)``.
        kinds: a kind or kinds of :data:`diskplan.random_worlds.WORLD_KINDS`, cycled.
        solvable: True (every layout has a path), False (none has), None (each kind's
            natural mix) or ``"mixed"`` (with and without a path alternating per round of
            kinds; the default).
        n_obstacles: passed to :func:`diskplan.random_world`.
        optimum: also compute each solvable layout's ``optimal_length`` (slower: the
            exact shortest path; without it the layouts cost about a millisecond each).

    Returns:
        A list of :class:`GeneratedWorld`: ``solvable`` says whether a path exists,
        ``certificate`` proves that none does, ``optimal_length`` (with ``optimum``) is the
        shortest path's length; ``planner_arguments()`` gives (r, Xmax, Ymax, obstacles).

    Raises:
        ValueError: bad arguments.
    """
    return world_series(n, seed, kinds, solvable=solvable, n_obstacles=n_obstacles, optimum=optimum)
