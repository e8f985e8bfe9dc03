"""The course's ``graph`` module: graphs and trees, from :mod:`diskplan.graphs`.

``frontiers`` is the module of search frontiers (:mod:`diskplan.graphs.frontiers`), the
ones the top-level ``queue.py`` offers too.
"""

from diskplan.graphs import frontiers
from diskplan.graphs.components import GraphCC
from diskplan.graphs.graph import Graph, SwathNearest
from diskplan.graphs.tree import Tree, TreePair

__all__ = ["Graph", "Tree", "TreePair", "GraphCC", "SwathNearest", "frontiers"]
