"""This submission's own graph.py: a graph that can draw itself."""


class Graph:
    def __init__(self):
        self.vertices = []

    def add_vertex(self, q):
        self.vertices.append(q)
        return len(self.vertices) - 1

    def num_vertices(self):
        return len(self.vertices)

    def draw(self, ax):
        if self.vertices:
            xs, ys = zip(*self.vertices)
            ax.plot(xs, ys, ".", color="0.5")
