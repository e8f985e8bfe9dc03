"""Graphs, trees and roadmaps in growable arrays, the swath index, search frontiers.
"""
from diskplan.graphs.components import GraphCC
from diskplan.graphs.edge import Edge, EdgeStraight
from diskplan.graphs.frontiers import Frontier, QueueAstar, QueueBFS, QueueDFS, get_frontier
from diskplan.graphs.graph import Graph, SwathNearest
from diskplan.graphs.swath_index import SwathIndex, nearest_segments, segment_projection
from diskplan.graphs.tree import Tree, TreePair

__all__ = ['Edge', 'EdgeStraight', 'Frontier', 'QueueBFS', 'QueueDFS', 'QueueAstar', 'get_frontier', 'nearest_segments', 'segment_projection', 'SwathIndex', 'SwathNearest', 'Graph', 'Tree', 'TreePair', 'GraphCC']
