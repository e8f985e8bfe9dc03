"""Opening circles of a large world's tangent graph, several at once (:class:`CircleOpenings`).

A circle is *opened* when the search first expands a node on it: its tangents to the circles
not opened yet and to the goal are made (those free by the segment test), then its arcs.
:class:`tangent_graph.TangentGraph` inherits these methods; they read its prepared disks,
blocked intervals, thresholds and node lists. The visibility pruning is that of the
tangent graph's module docs: staged unions of the intervals of rays hidden by the disks
wholly within a growing radius.
"""

from __future__ import annotations

import math

import numpy as np

from diskplan.complete.angle_intervals import FIRST_HIDERS, HIDE_MARGIN, HIDER_GROWTH, TWO_PI, AngleUnion, mod2pi
from diskplan.geometry.index_arrays import expand_ranges

__all__ = ["DENSE_STAGES", "CircleOpenings"]


#: up to this many disks, the stages of an opening read every disk (arrays of the batch's
#: circles by all disks); beyond, they gather the disks near each circle from a grid
DENSE_STAGES = 1000


class CircleOpenings:
    """The opening of circles in batches (a mixin of :class:`tangent_graph.TangentGraph`)."""

    def _open_circles(self, batch: list[int]) -> None:
        """Open the circles of ``batch`` (unopened, distinct) together, in one set of array
        operations: each one's tangents to the circles not opened before it (those before
        the batch, and those after it in the batch) and to the goal, then their arcs.

        Per circle (the visibility pruning of the module docs): the disks wholly within a
        radius D of its centre hide intervals of its two ray families; D grows in stages
        (about FIRST_HIDERS disks at first, HIDER_GROWTH times as many each stage; the stages
        of all circles of the batch in one union per stage) until the union covers both
        families; then every disk beyond D is hidden, and a candidate within D is dropped
        when the union of the last stage wholly nearer than its target hides its ray. The
        disks are gathered from a grid of centres, so the work per circle does not grow
        with the world; the segment tests of the whole batch are one call.
        """
        cx, cy, R, n = self.cx, self.cy, self.R, self.n
        before = self.opened.copy()
        for i in batch:
            self.opened[i] = True
            self._open_flags[i] = True
            self.circles_opened += 1
        blocked_lo, blocked_hi, blocked_circle, blocked_start = self._blocked
        alive = []
        for i in batch:
            lo, hi = blocked_lo[blocked_start[i]:blocked_start[i + 1]], blocked_hi[blocked_start[i]:blocked_start[i + 1]]
            if not (lo.size and (hi - lo).max() >= TWO_PI):  # else no free point on it
                alive.append(i)
        if not alive:
            return
        rows = np.array(alive)
        B = len(rows)
        # own blocked intervals of each circle, as families 0 .. B - 1
        own_parts = [np.arange(blocked_start[i], blocked_start[i + 1]) for i in alive]
        own_rows = np.concatenate(own_parts) if own_parts else np.empty(0, dtype=np.int64)
        own_fam = np.repeat(np.arange(B), [len(q) for q in own_parts])
        own_lo, own_hi = blocked_lo[own_rows], blocked_hi[own_rows]
        # the disks near each circle (all of them in a world of few), and the stages' unions
        reach, stages, bb, jj, pdx, pdy, pd = self._stages(rows, own_lo, own_hi, own_fam)
        N = pd - R[jj]
        # candidates: disks within a circle's reach, not opened before the batch nor earlier in it
        mask = (N <= reach[bb]) & ~before[jj]
        rank = np.full(n, len(batch))
        rank[batch] = np.arange(len(batch))
        rank_of = np.array([batch.index(i) for i in alive])
        mask &= rank[jj] > rank_of[bb]
        bb, jj, cd, N = bb[mask], jj[mask], pd[mask], N[mask]
        safe = np.maximum(cd, 1e-300)
        beta = np.arctan2(pdy[mask], pdx[mask])
        Rb, Rj = R[rows[bb]], R[jj]
        a_out = np.arccos(np.clip((Rb - Rj) / safe, -1.0, 1.0))
        # inner tangents of the pairs apart from their circle (exact: not in the overlap lists)
        apart = ~self._partners_of(rows[bb], jj)
        ib, ij, ibeta, iN = bb[apart], jj[apart], beta[apart], N[apart]
        a_in = np.arccos(np.clip((Rb[apart] + Rj[apart]) / safe[apart], -1.0, 1.0))
        gx, gy = self.goal
        gdx, gdy = gx - cx[rows], gy - cy[rows]
        gd = np.hypot(gdx, gdy)
        gb = np.arctan2(gdy, gdx)
        ga = np.arccos(np.minimum(1.0, R[rows] / np.maximum(gd, 1e-300)))
        nc, ni = len(bb), len(ib)
        src = np.concatenate((bb, bb, ib, ib, np.arange(B), np.arange(B)))
        j = np.concatenate((jj, jj, ij, ij, np.full(2 * B, -1)))
        alpha = np.concatenate((beta - a_out, beta + a_out, ibeta - a_in, ibeta + a_in, gb - ga, gb + ga))
        minus = np.concatenate((np.zeros(nc, dtype=np.int64), np.ones(nc, dtype=np.int64), np.zeros(ni, dtype=np.int64), np.ones(ni, dtype=np.int64), np.zeros(B, dtype=np.int64), np.ones(B, dtype=np.int64)))
        outer_kind = np.concatenate((np.ones(2 * nc, dtype=bool), np.zeros(2 * ni + 2 * B, dtype=bool)))
        target_near = np.concatenate((N, N, iN, iN, gd, gd))
        keep = np.ones(len(j), dtype=bool)
        if own_lo.size:
            keep &= ~AngleUnion(flat=(own_lo, own_hi, own_fam, B)).contains(alpha, src)
        if stages:
            # each candidate is tested against the last stage of its circle wholly nearer than
            # its target (the stages' reaches grow)
            stage_of = np.full(len(j), -1)
            place = np.full((len(stages), B), -1)
            for s_, (positions, D, _) in enumerate(stages):
                place[s_, positions] = np.arange(len(positions))
                reach_s = np.full(B, math.inf)
                reach_s[positions] = D
                stage_of[target_near > reach_s[src]] = s_
            for s_, (_, _, union) in enumerate(stages):
                rows_s = np.flatnonzero(keep & (stage_of == s_))
                if rows_s.size:
                    hidden = union.contains(alpha[rows_s], 2 * place[s_, src[rows_s]] + minus[rows_s])
                    keep[rows_s[hidden]] = False
        src, j, alpha, outer_kind = src[keep], j[keep], alpha[keep], outer_kind[keep]
        own = rows[src]
        ux, uy = np.cos(alpha), np.sin(alpha)
        ax = cx[own] + R[own] * ux
        ay = cy[own] + R[own] * uy
        jj = np.maximum(j, 0)
        Rj = np.where(j >= 0, R[jj], 0.0)
        side = np.where(outer_kind, 1.0, -1.0)
        bx = np.where(j >= 0, cx[jj] + side * Rj * ux, gx)
        by = np.where(j >= 0, cy[jj] + side * Rj * uy, gy)
        ok = self._free_segments(ax, ay, bx, by, own, j)
        ok &= self._off_contact(own, ax, ay, alpha)
        angle_j = np.arctan2(by - cy[jj], bx - cx[jj])
        ok &= np.where(j >= 0, self._off_contact(jj, bx, by, angle_j), True)
        idx = np.flatnonzero(ok)
        if idx.size:
            ax_l, ay_l, bx_l, by_l = ax[idx].tolist(), ay[idx].tolist(), bx[idx].tolist(), by[idx].tolist()
            al_l, aj_l, j_l, own_l = alpha[idx].tolist(), angle_j[idx].tolist(), j[idx].tolist(), own[idx].tolist()
            length = np.hypot(bx[idx] - ax[idx], by[idx] - ay[idx]).tolist()
            first = self._add_nodes(ax_l, ay_l, own_l, al_l)
            targets = [k for k in range(len(idx)) if j_l[k] >= 0]
            tfirst = self._add_nodes([bx_l[k] for k in targets], [by_l[k] for k in targets], [j_l[k] for k in targets], [aj_l[k] for k in targets])
            adjacency, circle_nodes, segments = self.adjacency, self.circle_nodes, self.segments
            t = tfirst
            for k in range(len(idx)):
                u = first + k
                circle_nodes.setdefault(own_l[k], []).append(u)
                if j_l[k] < 0:
                    v = self.GOAL
                else:
                    v = t
                    t += 1
                    circle_nodes.setdefault(j_l[k], []).append(v)
                    adjacency[v].append((u, length[k], None))
                adjacency[u].append((v, length[k], None))
                segments.append((u, v))
        self._make_arcs_many(alive)

    def _partners_of(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """(K,) bool: whether disks a[k], b[k] touch or overlap (the exact overlap lists)."""
        keys = self._partner_keys
        if keys.size == 0 or a.size == 0:
            return np.zeros(len(a), dtype=bool)
        want = a * self.n + b
        pos = np.minimum(np.searchsorted(keys, want), keys.size - 1)
        return keys[pos] == want

    def _centre_grid(self) -> tuple:
        """A uniform grid of the disks' centres (CSR: the disks of cell c are
        order[start[c]:start[c + 1]]), cells about two mean spacings wide."""
        cx, cy = self.cx, self.cy
        x0, y0 = float(cx.min()), float(cy.min())
        width, height = max(float(cx.max()) - x0, 1e-300), max(float(cy.max()) - y0, 1e-300)
        cell = max(2.0 * math.sqrt(width * height / self.n), self.Rmax, 1e-300)
        cell = max(cell, math.sqrt(width * height / (1 << 20)))
        nx, ny = int(width / cell) + 1, int(height / cell) + 1
        ix = np.minimum(((cx - x0) / cell).astype(np.int64), nx - 1)
        iy = np.minimum(((cy - y0) / cell).astype(np.int64), ny - 1)
        cid = iy * nx + ix
        order = np.argsort(cid, kind="stable")
        start = np.searchsorted(cid[order], np.arange(nx * ny + 1))
        return x0, y0, cell, nx, ny, start, order

    def _near(self, rows: np.ndarray, radius: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(owner, disk): every disk whose centre may lie within radius[a] of c_{rows[a]} (a
        superset: the grid cells of the square around it), not the circle itself."""
        x0, y0, cell, nx, ny, start, order = self._cgrid
        px, py = self.cx[rows], self.cy[rows]
        ix0 = np.clip(((px - radius - x0) / cell).astype(np.int64), 0, nx - 1)
        ix1 = np.clip(((px + radius - x0) / cell).astype(np.int64), 0, nx - 1)
        iy0 = np.clip(((py - radius - y0) / cell).astype(np.int64), 0, ny - 1)
        iy1 = np.clip(((py + radius - y0) / cell).astype(np.int64), 0, ny - 1)
        lines = iy1 - iy0 + 1
        line_owner, offset = expand_ranges(np.zeros(len(rows), dtype=np.int64), lines)
        iy = iy0[line_owner] + offset
        s0 = start[iy * nx + ix0[line_owner]]
        s1 = start[iy * nx + ix1[line_owner] + 1]
        which, position = expand_ranges(s0, s1 - s0)
        owner, disk = line_owner[which], order[position]
        keep = disk != rows[owner]
        return owner[keep], disk[keep]

    def _stages_dense(self, rows: np.ndarray, own_lo: np.ndarray, own_hi: np.ndarray, own_fam: np.ndarray):
        """:meth:`_stages` for worlds of at most DENSE_STAGES disks: every disk against every
        circle of the batch in (B, n) arrays, the stages by count (the first FIRST_HIDERS
        disks by F, HIDER_GROWTH times as many each stage), which is cheaper than gathering
        from the grid while n is small."""
        B, n = len(rows), self.n
        R, cx, cy = self.R, self.cx, self.cy
        dx, dy = cx[None, :] - cx[rows, None], cy[None, :] - cy[rows, None]
        d = np.hypot(dx, dy)
        F = d + R[None, :]
        F[np.arange(B), rows] = np.inf
        order = np.argsort(F, axis=1, kind="stable")
        reach = np.full(B, math.inf)
        stages = []
        active = np.arange(B)
        count_all = n - 1
        count = min(FIRST_HIDERS, count_all)
        xmin, xmax, ymin, ymax = self.bounds
        while active.size and count_all > 0:
            hid = order[active, :count]
            A = len(active)
            ar = rows[active]
            Ri = R[ar, None]
            Dv = F[active, hid[:, -1]]
            hd = np.maximum(d[active[:, None], hid], 1e-300)
            Rk = R[hid]
            beta = np.arctan2(dy[active[:, None], hid], dx[active[:, None], hid])
            a_out = np.arccos(np.clip((Ri - Rk) / hd, -1.0, 1.0))
            a_in = np.arccos(np.clip((Ri + Rk) / hd, -1.0, 1.0))
            overlap = hd < Ri + Rk
            h = np.arccos(np.clip((Ri * Ri + hd * hd - Rk * Rk) / (2.0 * Ri * hd), -1.0, 1.0))
            far = np.where(overlap, np.maximum(a_out, h), a_out).ravel()
            near = np.where(overlap, -h, a_in).ravel()
            beta = beta.ravel()
            ho = np.repeat(np.arange(A), count)
            lo = [beta - far + HIDE_MARGIN, beta + near + HIDE_MARGIN]
            hi = [beta - near - HIDE_MARGIN, beta + far - HIDE_MARGIN]
            fams = [2 * ho, 2 * ho + 1]
            self._stage_walls(ar, Dv, lo, hi, fams)
            if own_lo.size:
                where = np.full(B, -1)
                where[active] = np.arange(A)
                sel = where[own_fam] >= 0
                for f in (0, 1):
                    lo.append(own_lo[sel])
                    hi.append(own_hi[sel])
                    fams.append(2 * where[own_fam[sel]] + f)
            union = AngleUnion(flat=(np.concatenate(lo), np.concatenate(hi), np.concatenate(fams), 2 * A))
            stages.append((active, Dv, union))
            covered = union.covered[0::2] & union.covered[1::2]
            reach[active[covered]] = Dv[covered]
            if count >= count_all:
                break
            active = active[~covered]
            count = min(count_all, count * HIDER_GROWTH)
        bb = np.repeat(np.arange(B), n)
        jj = np.tile(np.arange(n), B)
        keep = jj != rows[bb]
        return reach, stages, bb[keep], jj[keep], dx.ravel()[keep], dy.ravel()[keep], d.ravel()[keep]

    def _stage_walls(self, ar: np.ndarray, D: np.ndarray, lo: list, hi: list, fams: list) -> None:
        """Append the intervals of tangent rays of circles ``ar`` (A,) that leave B within
        distance D (A,), both families (2 a + f), to lo / hi / fams (in place)."""
        cx, cy, R = self.cx, self.cy, self.R
        xmin, xmax, ymin, ymax = self.bounds
        phi = np.arctan2(np.sqrt(np.maximum(D * D - R[ar] * R[ar], 0.0)), R[ar])
        for dist, direction in ((cx[ar] - xmin, math.pi), (xmax - cx[ar], 0.0), (cy[ar] - ymin, -0.5 * math.pi), (ymax - cy[ar], 0.5 * math.pi)):
            a = dist / D
            hit = np.flatnonzero(a < 1.0)
            if hit.size:
                w = np.where(a[hit] <= -1.0, math.pi, np.arccos(np.clip(a[hit], -1.0, 1.0)))
                for f, sign in ((0, 1.0), (1, -1.0)):
                    lo.append(direction - sign * phi[hit] - w + HIDE_MARGIN)
                    hi.append(direction - sign * phi[hit] + w - HIDE_MARGIN)
                    fams.append(2 * hit + f)

    def _stages(self, rows: np.ndarray, own_lo: np.ndarray, own_hi: np.ndarray, own_fam: np.ndarray):
        """The staged hidden-interval unions of the circles ``rows`` (B,).

        Returns (reach (B,): the radius D of the stage whose union covers both of a circle's
        families, inf when none does; stages: [(positions of the circles in that stage, their
        D, the union of their hidden intervals: families 2 position + (0 for +, 1 for -))];
        and the (circle position, disk, dx, dy, d) pairs gathered at each circle's last
        stage: every disk within its reach (every disk when the reach is inf)).
        In a world of at most small_world disks there are no stages: every disk is a pair.
        """
        B, n = len(rows), self.n
        R, cx, cy = self.R, self.cx, self.cy
        if n <= self.small_world():
            bb = np.repeat(np.arange(B), n)
            jj = np.tile(np.arange(n), B)
            keep = jj != rows[bb]
            bb, jj = bb[keep], jj[keep]
            dx, dy = cx[jj] - cx[rows[bb]], cy[jj] - cy[rows[bb]]
            return np.full(B, math.inf), [], bb, jj, dx, dy, np.hypot(dx, dy)
        if n <= DENSE_STAGES:
            return self._stages_dense(rows, own_lo, own_hi, own_fam)
        if self._cgrid is None:
            self._cgrid = self._centre_grid()
        xmin, xmax, ymin, ymax = self.bounds
        diagonal = math.hypot(float(cx.max() - cx.min()) + 2.0 * self.Rmax, float(cy.max() - cy.min()) + 2.0 * self.Rmax) + math.hypot(xmax - xmin, ymax - ymin)
        # the first radius holds about FIRST_HIDERS disks wholly: pi (D - Rmax)^2 density
        x0, y0, cell, nx, ny, _, _ = self._cgrid
        density = n / max(nx * ny * cell * cell, 1e-300)
        D = np.sqrt(FIRST_HIDERS / (math.pi * density)) + self.Rmax + R[rows]

        reach = np.full(B, math.inf)
        stages = []
        active = np.arange(B)
        gathered = []  # per stage: (circle positions, disks, dx, dy, d) of its pairs
        final = np.full(B, -1)  # the stage whose pairs are each circle's last
        while active.size:
            complete = D[active] >= diagonal  # this stage gathers every disk
            owner, disk = self._near(rows[active], D[active] + self.Rmax)
            src = rows[active][owner]
            dx, dy = cx[disk] - cx[src], cy[disk] - cy[src]
            d = np.hypot(dx, dy)
            gathered.append((active[owner], disk, dx, dy, d))
            final[active] = len(gathered) - 1
            Dv = D[active]
            hider = d + R[disk] <= Dv[owner]
            ho, hk, hd = owner[hider], disk[hider], np.maximum(d[hider], 1e-300)
            Ri, Rk = R[rows[active][ho]], R[hk]
            beta = np.arctan2(dy[hider], dx[hider])
            a_out = np.arccos(np.clip((Ri - Rk) / hd, -1.0, 1.0))
            a_in = np.arccos(np.clip((Ri + Rk) / hd, -1.0, 1.0))
            overlap = hd < Ri + Rk
            h = np.arccos(np.clip((Ri * Ri + hd * hd - Rk * Rk) / (2.0 * Ri * hd), -1.0, 1.0))
            far = np.where(overlap, np.maximum(a_out, h), a_out)
            near = np.where(overlap, -h, a_in)
            A = len(active)
            lo = [beta - far + HIDE_MARGIN, beta + near + HIDE_MARGIN]
            hi = [beta - near - HIDE_MARGIN, beta + far - HIDE_MARGIN]
            fams = [2 * ho, 2 * ho + 1]
            # the walls at distance D, and each circle's own blocked intervals, in both families
            self._stage_walls(rows[active], Dv, lo, hi, fams)
            if own_lo.size:
                where = np.full(B, -1)
                where[active] = np.arange(A)
                sel = where[own_fam] >= 0
                for f in (0, 1):
                    lo.append(own_lo[sel])
                    hi.append(own_hi[sel])
                    fams.append(2 * where[own_fam[sel]] + f)
            union = AngleUnion(flat=(np.concatenate(lo), np.concatenate(hi), np.concatenate(fams), 2 * A))
            stages.append((active, Dv, union))
            covered = union.covered[0::2] & union.covered[1::2]
            reach[active[covered]] = Dv[covered]
            active = active[~covered & ~complete]
            D[active] *= math.sqrt(HIDER_GROWTH)
        parts = []
        for s_, (owner, disk, dx, dy, d) in enumerate(gathered):
            mine = final[owner] == s_
            parts.append((owner[mine], disk[mine], dx[mine], dy[mine], d[mine]))
        bb, jj, pdx, pdy, pd = (np.concatenate([q[k] for q in parts]) for k in range(5))
        return reach, stages, bb, jj, pdx, pdy, pd

    def _make_arcs_many(self, circles: list[int]) -> None:
        """:meth:`_make_arcs` of several circles in one pass (nodes sorted by circle, then
        angle; each node's arc to the next one of its circle tested against that circle's
        blocked intervals in one flat pass)."""
        groups = [(i, self.circle_nodes.get(i, [])) for i in circles]
        groups = [(i, nodes) for i, nodes in groups if len(nodes) >= 2]
        if not groups:
            return
        if len(groups) == 1:
            i = groups[0][0]
            self._make_arcs(i, *self.blocked_intervals(i))
            return
        ids = [u for _, nodes in groups for u in nodes]
        circ = np.repeat(np.array([i for i, _ in groups]), [len(nodes) for _, nodes in groups])
        angle = self.angle
        ang = np.mod(np.array([angle[u] for u in ids]), TWO_PI)
        order = np.lexsort((ang, circ))
        ang, circ = ang[order], circ[order]
        ids = [ids[k] for k in order.tolist()]
        E = len(ids)
        first = np.flatnonzero(np.concatenate(([True], circ[1:] != circ[:-1])))
        sizes = np.diff(np.append(first, E))
        group_first = np.repeat(first, sizes)
        k = np.arange(E)
        last = group_first + np.repeat(sizes, sizes) - 1
        wrap = k == last
        nxt = np.where(wrap, group_first, k + 1)
        sweep = ang[nxt] - ang + np.where(wrap, TWO_PI, 0.0)
        test, span = ang, sweep
        pinched = [g for g, (i, _) in enumerate(groups) if self.junctions.contacts(i)]
        if pinched:
            shift = np.zeros(E)
            for g in pinched:
                i = groups[g][0]
                lo_, hi_ = int(first[g]), int(first[g]) + int(sizes[g])
                snapped, _ = self.junctions.snapped_angles(i, ang[lo_:hi_].tolist(), [self.x[u] for u in ids[lo_:hi_]], [self.y[u] for u in ids[lo_:hi_]])
                shift[lo_:hi_] = (np.array(snapped) - ang[lo_:hi_] + math.pi) % TWO_PI - math.pi
            test, span = ang + shift, sweep + shift[nxt] - shift
        blo, bhi, _, bstart = self._blocked
        free = np.ones(E, dtype=bool)
        counts = bstart[circ + 1] - bstart[circ]
        if counts.any():
            owner, q = expand_ranges(bstart[circ], counts)
            lo = mod2pi(blo[q])
            meets = (mod2pi(test[owner] - lo) <= (bhi[q] - blo[q])) | (mod2pi(lo - test[owner]) <= span[owner])
            free[owner[meets]] = False
        R_l = self._R_list
        adjacency, arcs = self.adjacency, self.arcs
        circ_l, ang_l, sweep_l, nxt_l = circ.tolist(), ang.tolist(), sweep.tolist(), nxt.tolist()
        for e in np.flatnonzero(free).tolist():
            u, v, sw = ids[e], ids[nxt_l[e]], sweep_l[e]
            i = circ_l[e]
            w = R_l[i] * sw
            adjacency[u].append((v, w, sw))
            adjacency[v].append((u, w, -sw))
            arcs.append((i, ang_l[e], sw))

