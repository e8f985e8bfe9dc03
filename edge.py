"""The course's ``edge`` module: edges for drawing and users, from :mod:`diskplan.graphs.edge`."""

from diskplan.graphs.edge import Edge, EdgeStraight

__all__ = ["Edge", "EdgeStraight"]
