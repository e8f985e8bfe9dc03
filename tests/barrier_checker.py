"""An independent checker of barrier certificates, written for the tests.

It shares nothing with barrier.py / geometry.py: plain Python, Fraction arithmetic for
every decision (touching, reaching a wall, which side of an edge a point lies on), and a
winding number by the crossing rule (signed crossings of the ray from the point towards
+x), not by summing angles.

A certificate proves that no path exists when:

- its chain (read cyclically) lists obstacles (plain ints, each once) and wall names;
  consecutive obstacles touch in C-space, |c_i - c_j| <= r_i + r_j + 2r; an obstacle next
  to a wall reaches it (left: x_i - r_i <= 2r, right: x_i + r_i >= X - 2r, bottom:
  y_i - r_i <= 2r, top: y_i + r_i >= Y - 2r); consecutive walls are adjacent sides;
- its far lines lie outside the workspace (x_low < 0, y_low < 0, x_high > X, y_high > Y);
- the polygon built from the chain (each obstacle: its centre; each wall: the projection
  onto its far line of the obstacle before it, if any, then the far corner towards the
  next wall or the projection of the next obstacle) winds differently around qI and qG.

Such a polygon lies in the forbidden set (segments between touching centres lie in the two
C-space disks; a piece from a centre straight to a far line lies in the disk up to the wall
and outside the box beyond it; the far lines lie outside the box), which no free path can
cross: a path would keep both windings equal.
"""

from __future__ import annotations

from fractions import Fraction

WALL_NAMES = ("left", "right", "bottom", "top")
OPPOSITE = {"left": "right", "right": "left", "bottom": "top", "top": "bottom"}


def _xyr(o):
    if hasattr(o, "x"):
        return float(o.x), float(o.y), float(o.r)
    return float(o[0]), float(o[1]), float(o[2])


def touch(a, b, robot_radius) -> bool:
    """Whether obstacles a, b (x, y, r) touch in C-space, exactly."""
    (xa, ya, ra), (xb, yb, rb) = a, b
    dx, dy = Fraction(xa) - Fraction(xb), Fraction(ya) - Fraction(yb)
    reach = Fraction(ra) + Fraction(rb) + 2 * Fraction(robot_radius)
    return dx * dx + dy * dy <= reach * reach


def reaches(o, wall, robot_radius, xmax, ymax) -> bool:
    """Whether obstacle o (x, y, r) reaches the wall in C-space, exactly."""
    x, y, ro = (Fraction(v) for v in o)
    two_r = 2 * Fraction(robot_radius)
    if wall == "left":
        return x - ro <= two_r
    if wall == "right":
        return x + ro >= Fraction(xmax) - two_r
    if wall == "bottom":
        return y - ro <= two_r
    return y + ro >= Fraction(ymax) - two_r


def polygon(chain, obstacles, far_box):
    """The chain's polygon as the certificate's definition says (float vertices)."""
    x_low, y_low, x_high, y_high = far_box
    obs = [_xyr(o) for o in obstacles]

    def far(index, wall):
        x, y, _ = obs[index]
        return {"left": (x_low, y), "right": (x_high, y), "bottom": (x, y_low), "top": (x, y_high)}[wall]

    def corner(w1, w2):
        return (x_low if "left" in (w1, w2) else x_high, y_low if "bottom" in (w1, w2) else y_high)

    out = []
    n = len(chain)
    for k, item in enumerate(chain):
        if isinstance(item, str):
            before, after = chain[k - 1], chain[(k + 1) % n]
            if not isinstance(before, str):
                out.append(far(before, item))
            out.append(corner(item, after) if isinstance(after, str) else far(after, item))
        else:
            out.append(obs[item][:2])
    return out


def _orientation(a, b, p) -> int:
    """Sign of (b - a) x (p - a), exactly."""
    ax, ay, bx, by, px, py = (Fraction(v) for v in (*a, *b, *p))
    cross = (bx - ax) * (py - ay) - (by - ay) * (px - ax)
    return (cross > 0) - (cross < 0)


def on_polygon(vertices, p) -> bool:
    """Whether p lies on an edge of the closed polygon, exactly."""
    n = len(vertices)
    for k in range(n):
        a, b = vertices[k], vertices[(k + 1) % n]
        if _orientation(a, b, p) == 0 and min(a[0], b[0]) <= p[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= p[1] <= max(a[1], b[1]):
            return True
    return False


def winding_number(vertices, p) -> int:
    """Winding number of the closed polygon about p (p not on it), by signed crossings of
    the ray from p towards +x (upward edges left of p count +1, downward ones -1)."""
    w = 0
    n = len(vertices)
    py = Fraction(p[1])
    for k in range(n):
        a, b = vertices[k], vertices[(k + 1) % n]
        ay, by = Fraction(a[1]), Fraction(b[1])
        if ay <= py < by and _orientation(a, b, p) > 0:
            w += 1
        elif by <= py < ay and _orientation(a, b, p) < 0:
            w -= 1
    return w


def certificate_problems(certificate, robot_radius, xmax, ymax, obstacles, qI, qG) -> list:
    """Sentences naming what is wrong with a certificate; empty when it proves that no path
    from qI to qG exists."""
    problems = []
    chain = certificate.chain
    obs = [_xyr(o) for o in obstacles]
    if type(chain) is not list or not chain:
        return [f"chain is {chain!r}, not a non-empty list"]
    indices = []
    for item in chain:
        if isinstance(item, str):
            if item not in WALL_NAMES:
                problems.append(f"unknown wall {item!r}")
        elif type(item) is not int or not 0 <= item < len(obs):
            problems.append(f"chain item {item!r} is not an obstacle index (plain int in range)")
        else:
            indices.append(item)
    if problems:
        return problems
    if not indices:
        problems.append("the chain has no obstacle")
    if len(set(indices)) != len(indices):
        problems.append(f"an obstacle repeats in {chain}")
    n = len(chain)
    for k in range(n):
        a, b = chain[k], chain[(k + 1) % n]
        if isinstance(a, str) and isinstance(b, str):
            if a == b or OPPOSITE[a] == b:
                problems.append(f"walls {a} and {b} are not adjacent")
        elif isinstance(a, str) or isinstance(b, str):
            wall, index = (a, b) if isinstance(a, str) else (b, a)
            if not reaches(obs[index], wall, robot_radius, xmax, ymax):
                problems.append(f"obstacle {index} does not reach the {wall} wall")
        elif n > 1 and not touch(obs[a], obs[b], robot_radius):
            problems.append(f"obstacles {a} and {b} do not touch")
    x_low, y_low, x_high, y_high = certificate.far_box
    if not (x_low < 0 and y_low < 0 and x_high > xmax and y_high > ymax):
        problems.append(f"far lines {certificate.far_box} not outside the workspace")
    if problems:
        return problems
    vertices = polygon(chain, obstacles, certificate.far_box)
    if [tuple(v) for v in certificate.polygon] != vertices:
        problems.append("the certificate's polygon is not the one its chain defines")
    start, goal = tuple(qI[:2]), tuple(qG[:2])
    for name, q in (("qI", start), ("qG", goal)):
        if on_polygon(vertices, q):
            problems.append(f"{name} lies on the polygon")
    if problems:
        return problems
    w_start, w_goal = winding_number(vertices, start), winding_number(vertices, goal)
    if w_start == w_goal:
        problems.append(f"the polygon winds {w_start} times around both qI and qG")
    if tuple(certificate.winding) != (w_start, w_goal) or not all(type(w) is int for w in certificate.winding):
        problems.append(f"winding {certificate.winding!r}, the checker finds {(w_start, w_goal)}")
    expected = "qG" if abs(w_goal) >= abs(w_start) else "qI"
    if certificate.around != expected:
        problems.append(f"around {certificate.around!r} but the windings are {(w_start, w_goal)}")
    elif (w_goal if expected == "qG" else w_start) <= 0:
        problems.append(f"the winding about {expected} is not positive: {(w_start, w_goal)}")
    return problems
