"""Graphs, trees and roadmaps in growable arrays, the swath index, search frontiers.
"""

from diskplan.graphs.edge import Edge, EdgeStraight
from diskplan.graphs.frontiers import Frontier, QueueBFS, QueueDFS, QueueAstar, get_frontier
from diskplan.graphs.swath_index import nearest_segments, SwathIndex
from diskplan.graphs.graph import SwathNearest, Graph
from diskplan.graphs.tree import Tree, TreePair
from diskplan.graphs.components import GraphCC

__all__ = ["Edge", "EdgeStraight", "Frontier", "QueueBFS", "QueueDFS", "QueueAstar", "get_frontier", "nearest_segments", "SwathIndex", "SwathNearest", "Graph", "Tree", "TreePair", "GraphCC"]
