"""Compiled (numba) penetration depth of overlapping convex pairs, batched over pairs.

Two kernels, each one compiled loop over every pair of a query (issue 16, "a compiled
iteration"); the Python wrappers and their documentation are in `ccdrake.geometry.distance`
(`sat_penetration_batch`, `epa_penetration_batch`).

* `sat_batch`: polytopes whose hulls are known (robot pieces, obstacles): the separating-axis
  theorem over the face normals of both and the cross products of those edge pairs that form a
  face of the Minkowski difference (their arcs on the Gauss map cross, Gregorius, "The
  Separating Axis Test between Convex Polyhedra", GDC 2013), among the edges that can carry the
  contact at all (an edge farther than the face-axis depth from the other body, by the
  1-Lipschitz plane bound at its endpoints, cannot). The candidates, their order and the witness
  rules are those of `sat_penetration`, so the results agree with it.
* `epa_batch`: vertex sets without a hull (the swept hull of a piece between two waypoints, the
  union of its two placements): the expanding polytope algorithm on the support function of the
  Minkowski difference A - B, seeded from the GJK simplex that encloses the origin. On polytopes
  it ends on a face of A - B, so its depth is exact to rounding; the witnesses then follow the
  same rules as the SAT kernel, from the contact features along the normal.

Sign convention of `ccdrake.geometry.distance`: distance < 0 when overlapping, normal u from B to
A, ``point_a - point_b = distance * u``. Pure numerics: no pydrake, no scene objects.
"""

from __future__ import annotations

import numpy as np
from ccdrake._jit import njit

from ccdrake.geometry._compiled import _project

__all__ = ["sat_batch", "epa_batch", "swept_split", "planar_batch"]

# Kinds of the axis that won (also `PairDistance.kind`): a face of A, a face of B, an edge pair.
KIND_A = 0
KIND_B = 1
KIND_EDGE = 2


@njit(cache=True)
def _line_closest(p0, p1, q0, q1, out_p):  # pragma: no cover - compiled
    """Closest point on the line (p0, p1) to the line (q0, q1) (non-parallel) into out_p."""
    d1x, d1y, d1z = p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]
    d2x, d2y, d2z = q1[0] - q0[0], q1[1] - q0[1], q1[2] - q0[2]
    rx, ry, rz = p0[0] - q0[0], p0[1] - q0[1], p0[2] - q0[2]
    a = d1x * d1x + d1y * d1y + d1z * d1z
    b = d1x * d2x + d1y * d2y + d1z * d2z
    c = d2x * d2x + d2y * d2y + d2z * d2z
    d = d1x * rx + d1y * ry + d1z * rz
    e = d2x * rx + d2y * ry + d2z * rz
    den = a * c - b * b
    s = (b * e - c * d) / den if den > 0.0 else 0.0
    out_p[0] = p0[0] + s * d1x
    out_p[1] = p0[1] + s * d1y
    out_p[2] = p0[2] + s * d1z


@njit(cache=True)
def _face_witness(w, n, ux, uy, uz, take_min, out):  # pragma: no cover - compiled
    """Mean of the vertices w[:n] on the support plane along u (min or max projection), with
    `sat_penetration`'s tolerance 1e-12 * max(1, max |projection|)."""
    best = np.inf if take_min else -np.inf
    amax = 0.0
    for i in range(n):
        p = w[i, 0] * ux + w[i, 1] * uy + w[i, 2] * uz
        if abs(p) > amax:
            amax = abs(p)
        if take_min:
            if p < best:
                best = p
        elif p > best:
            best = p
    tol = 1e-12 * max(1.0, amax)
    sx = 0.0
    sy = 0.0
    sz = 0.0
    cnt = 0
    for i in range(n):
        p = w[i, 0] * ux + w[i, 1] * uy + w[i, 2] * uz
        if (take_min and p <= best + tol) or ((not take_min) and p >= best - tol):
            sx += w[i, 0]
            sy += w[i, 1]
            sz += w[i, 2]
            cnt += 1
    out[0] = sx / cnt
    out[1] = sy / cnt
    out[2] = sz / cnt


@njit(cache=True)
def sat_batch(va_t, nva_t, na_t, hia_t, loa_t, ea_t, epa_t, nea_t, nfa_t,
              vb_t, nvb_t, nb_t, hib_t, lob_t, eb_t, epb_t, neb_t, nfb_t,
              ia, ib, Xa, Xb, dist, pa, pb, normal, kind):  # pragma: no cover - compiled
    """Separating-axis depth of the pairs (A = table a entry ia[m] placed by Xa[m], B = table b
    entry ib[m] placed by Xb[m]); results in the world frame, in place.

    Tables (each polytope in its own frame, padded): vertices (N, K, 3) and counts (N,), unit
    outward plane normals (N, F, 3), their largest (hi) and smallest (lo) vertex projections
    (N, F), true edges (N, E, 2) with their two planes (N, E, 2) and counts, plane counts.
    The candidate axes, their order (a's normals, b's normals, their negatives, then edge
    pairs, which must beat the faces by 1e-12) and the witnesses are those of
    `ccdrake.geometry.distance.sat_penetration`.
    """
    m = ia.shape[0]
    ka = va_t.shape[1]
    kb = vb_t.shape[1]
    fa_max = na_t.shape[1]
    fb_max = nb_t.shape[1]
    wa = np.empty((ka, 3))
    wb = np.empty((kb, 3))
    nwa = np.empty((fa_max, 3))
    nwb = np.empty((fb_max, 3))
    s1 = np.empty(fa_max)
    s3 = np.empty(fa_max)
    s2 = np.empty(fb_max)
    s4 = np.empty(fb_max)
    hb_at_a = np.empty(ka)  # plane bound of B's SDF at A's vertices
    ha_at_b = np.empty(kb)
    ca = np.empty(ea_t.shape[1], np.int64)
    cb = np.empty(eb_t.shape[1], np.int64)
    tmp = np.empty(3)
    for p in range(m):
        A = ia[p]
        B = ib[p]
        nva, nvb = nva_t[A], nvb_t[B]
        nfa, nfb = nfa_t[A], nfb_t[B]
        # Place both bodies in the world.
        for i in range(nva):
            for r in range(3):
                wa[i, r] = (Xa[p, r, 0] * va_t[A, i, 0] + Xa[p, r, 1] * va_t[A, i, 1]
                            + Xa[p, r, 2] * va_t[A, i, 2] + Xa[p, r, 3])
        for i in range(nvb):
            for r in range(3):
                wb[i, r] = (Xb[p, r, 0] * vb_t[B, i, 0] + Xb[p, r, 1] * vb_t[B, i, 1]
                            + Xb[p, r, 2] * vb_t[B, i, 2] + Xb[p, r, 3])
        for i in range(nva):
            hb_at_a[i] = -np.inf
        for i in range(nvb):
            ha_at_b[i] = -np.inf
        # Face axes of A: u = n (block 1) and u = -n (block 3), against B's projections.
        for f in range(nfa):
            for r in range(3):
                nwa[f, r] = (Xa[p, r, 0] * na_t[A, f, 0] + Xa[p, r, 1] * na_t[A, f, 1]
                             + Xa[p, r, 2] * na_t[A, f, 2])
            sh = nwa[f, 0] * Xa[p, 0, 3] + nwa[f, 1] * Xa[p, 1, 3] + nwa[f, 2] * Xa[p, 2, 3]
            hi = hia_t[A, f] + sh
            lo = loa_t[A, f] + sh
            mx = -np.inf
            mn = np.inf
            for j in range(nvb):
                d = nwa[f, 0] * wb[j, 0] + nwa[f, 1] * wb[j, 1] + nwa[f, 2] * wb[j, 2]
                if d > mx:
                    mx = d
                if d < mn:
                    mn = d
                if d - hi > ha_at_b[j]:
                    ha_at_b[j] = d - hi
            s1[f] = lo - mx
            s3[f] = mn - hi
        for f in range(nfb):
            for r in range(3):
                nwb[f, r] = (Xb[p, r, 0] * nb_t[B, f, 0] + Xb[p, r, 1] * nb_t[B, f, 1]
                             + Xb[p, r, 2] * nb_t[B, f, 2])
            sh = nwb[f, 0] * Xb[p, 0, 3] + nwb[f, 1] * Xb[p, 1, 3] + nwb[f, 2] * Xb[p, 2, 3]
            hi = hib_t[B, f] + sh
            lo = lob_t[B, f] + sh
            mx = -np.inf
            mn = np.inf
            for i in range(nva):
                d = nwb[f, 0] * wa[i, 0] + nwb[f, 1] * wa[i, 1] + nwb[f, 2] * wa[i, 2]
                if d > mx:
                    mx = d
                if d < mn:
                    mn = d
                if d - hi > hb_at_a[i]:
                    hb_at_a[i] = d - hi
            s2[f] = mn - hi
            s4[f] = lo - mx
        # The first axis, in the order [n_a, n_b, -n_a, -n_b], within 1e-12 of the maximum:
        # `sat_penetration`'s argmax with its exact ties (a face lying on a face) made
        # deterministic rather than left to rounding.
        top = -np.inf
        for f in range(nfa):
            top = max(top, s1[f], s3[f])
        for f in range(nfb):
            top = max(top, s2[f], s4[f])
        thr = top - 1e-12
        best = -np.inf
        bk = -1
        ux = 0.0
        uy = 0.0
        uz = 0.0
        for f in range(nfa):
            if s1[f] >= thr:
                best, bk = s1[f], KIND_A
                ux, uy, uz = nwa[f, 0], nwa[f, 1], nwa[f, 2]
                break
        if bk < 0:
            for f in range(nfb):
                if s2[f] >= thr:
                    best, bk = s2[f], KIND_B
                    ux, uy, uz = nwb[f, 0], nwb[f, 1], nwb[f, 2]
                    break
        if bk < 0:
            for f in range(nfa):
                if s3[f] >= thr:
                    best, bk = s3[f], KIND_A
                    ux, uy, uz = -nwa[f, 0], -nwa[f, 1], -nwa[f, 2]
                    break
        if bk < 0:
            for f in range(nfb):
                if s4[f] >= thr:
                    best, bk = s4[f], KIND_B
                    ux, uy, uz = -nwb[f, 0], -nwb[f, 1], -nwb[f, 2]
                    break
        depth = max(-best, 0.0)
        # Edges that can carry the contact (the plane bound is a lower bound of the SDF).
        nca = 0
        for e in range(nea_t[A]):
            i0, i1 = ea_t[A, e, 0], ea_t[A, e, 1]
            dx, dy, dz = wa[i1, 0] - wa[i0, 0], wa[i1, 1] - wa[i0, 1], wa[i1, 2] - wa[i0, 2]
            half = 0.5 * np.sqrt(dx * dx + dy * dy + dz * dz)
            if min(hb_at_a[i0], hb_at_a[i1]) - half <= depth + 1e-12:
                ca[nca] = e
                nca += 1
        ncb = 0
        for e in range(neb_t[B]):
            i0, i1 = eb_t[B, e, 0], eb_t[B, e, 1]
            dx, dy, dz = wb[i1, 0] - wb[i0, 0], wb[i1, 1] - wb[i0, 1], wb[i1, 2] - wb[i0, 2]
            half = 0.5 * np.sqrt(dx * dx + dy * dy + dz * dz)
            if min(ha_at_b[i0], ha_at_b[i1]) - half <= depth + 1e-12:
                cb[ncb] = e
                ncb += 1
        # Edge pairs whose Gauss-map arcs (a_1 -> a_2 and -b_1 -> -b_2) cross: the only edge
        # axes that can be a face of A - B; the others are never better than some face of it.
        be_p = -np.inf
        ep_p = -1
        eq_p = -1
        upx = 0.0
        upy = 0.0
        upz = 0.0
        for ii in range(nca):
            e = ca[ii]
            fa1, fa2 = epa_t[A, e, 0], epa_t[A, e, 1]
            ax_, ay_, az_ = nwa[fa1, 0], nwa[fa1, 1], nwa[fa1, 2]
            bx_, by_, bz_ = nwa[fa2, 0], nwa[fa2, 1], nwa[fa2, 2]
            bxa_x = by_ * az_ - bz_ * ay_
            bxa_y = bz_ * ax_ - bx_ * az_
            bxa_z = bx_ * ay_ - by_ * ax_
            i0, i1 = ea_t[A, e, 0], ea_t[A, e, 1]
            dax, day, daz = wa[i1, 0] - wa[i0, 0], wa[i1, 1] - wa[i0, 1], wa[i1, 2] - wa[i0, 2]
            la = np.sqrt(dax * dax + day * day + daz * daz)
            dax, day, daz = dax / la, day / la, daz / la
            for jj in range(ncb):
                g = cb[jj]
                fb1, fb2 = epb_t[B, g, 0], epb_t[B, g, 1]
                cx_, cy_, cz_ = nwb[fb1, 0], nwb[fb1, 1], nwb[fb1, 2]
                dx_, dy_, dz_ = nwb[fb2, 0], nwb[fb2, 1], nwb[fb2, 2]
                dxc_x = dy_ * cz_ - dz_ * cy_
                dxc_y = dz_ * cx_ - dx_ * cz_
                dxc_z = dx_ * cy_ - dy_ * cx_
                cba = -(cx_ * bxa_x + cy_ * bxa_y + cz_ * bxa_z)
                dba = -(dx_ * bxa_x + dy_ * bxa_y + dz_ * bxa_z)
                adc = ax_ * dxc_x + ay_ * dxc_y + az_ * dxc_z
                bdc = bx_ * dxc_x + by_ * dxc_y + bz_ * dxc_z
                eps = 1e-12
                if not (cba * dba < eps and adc * bdc < eps and cba * bdc > -eps):
                    continue
                j0, j1 = eb_t[B, g, 0], eb_t[B, g, 1]
                dbx, dby, dbz = wb[j1, 0] - wb[j0, 0], wb[j1, 1] - wb[j0, 1], wb[j1, 2] - wb[j0, 2]
                lb = np.sqrt(dbx * dbx + dby * dby + dbz * dbz)
                dbx, dby, dbz = dbx / lb, dby / lb, dbz / lb
                cx = day * dbz - daz * dby
                cy = daz * dbx - dax * dbz
                cz = dax * dby - day * dbx
                cn = np.sqrt(cx * cx + cy * cy + cz * cz)
                if cn <= 1e-9:
                    continue
                cx, cy, cz = cx / cn, cy / cn, cz / cn
                # The arcs cross at +-c: the sign on A's arc (towards a_1 + a_2) is the face
                # normal v of A - B, where A's edge is A's support and B's edge B's lowest;
                # the axis is u = -v (the other orientation never carries this contact).
                if cx * (ax_ + bx_) + cy * (ay_ + by_) + cz * (az_ + bz_) > 0.0:
                    cx, cy, cz = -cx, -cy, -cz
                amn = np.inf
                for i in range(nva):
                    d = cx * wa[i, 0] + cy * wa[i, 1] + cz * wa[i, 2]
                    if d < amn:
                        amn = d
                bmx = -np.inf
                for j in range(nvb):
                    d = cx * wb[j, 0] + cy * wb[j, 1] + cz * wb[j, 2]
                    if d > bmx:
                        bmx = d
                sp = amn - bmx
                if sp > be_p:
                    be_p, ep_p, eq_p = sp, e, g
                    upx, upy, upz = cx, cy, cz
        e_best = be_p
        e_i = ep_p
        e_j = eq_p
        eux, euy, euz = upx, upy, upz
        if e_best > best + 1e-12:
            best, bk = e_best, KIND_EDGE
            ux, uy, uz = eux, euy, euz
            i0, i1 = ea_t[A, e_i, 0], ea_t[A, e_i, 1]
            j0, j1 = eb_t[B, e_j, 0], eb_t[B, e_j, 1]
            _line_closest(wa[i0], wa[i1], wb[j0], wb[j1], tmp)
            pa[p, 0], pa[p, 1], pa[p, 2] = tmp[0], tmp[1], tmp[2]
            pb[p, 0], pb[p, 1], pb[p, 2] = tmp[0] - best * ux, tmp[1] - best * uy, tmp[2] - best * uz
        elif bk == KIND_A:  # a's face against b's support feature, lifted onto a's plane
            _face_witness(wb, nvb, ux, uy, uz, False, tmp)
            pb[p, 0], pb[p, 1], pb[p, 2] = tmp[0], tmp[1], tmp[2]
            pa[p, 0], pa[p, 1], pa[p, 2] = tmp[0] + best * ux, tmp[1] + best * uy, tmp[2] + best * uz
        else:
            _face_witness(wa, nva, ux, uy, uz, True, tmp)
            pa[p, 0], pa[p, 1], pa[p, 2] = tmp[0], tmp[1], tmp[2]
            pb[p, 0], pb[p, 1], pb[p, 2] = tmp[0] - best * ux, tmp[1] - best * uy, tmp[2] - best * uz
        dist[p] = best
        normal[p, 0], normal[p, 1], normal[p, 2] = ux, uy, uz
        kind[p] = bk


# ---------------------------------------------------------------------------- EPA

_NV_MAX = 192  # EPA polytope vertices
_NF_MAX = 4 * _NV_MAX  # face slots (compacted when full)


@njit(cache=True)
def _support_m(va, p, na, vb, nb, dx, dy, dz):  # pragma: no cover - compiled
    """Support of A - B along d: (i, j) with va[p, i] maximising and vb[p, j] minimising d."""
    bi = 0
    best = -np.inf
    for i in range(na):
        s = va[p, i, 0] * dx + va[p, i, 1] * dy + va[p, i, 2] * dz
        if s > best:
            best = s
            bi = i
    bj = 0
    best = np.inf
    for j in range(nb):
        s = vb[p, j, 0] * dx + vb[p, j, 1] * dy + vb[p, j, 2] * dz
        if s < best:
            best = s
            bj = j
    return bi, bj


@njit(cache=True)
def _gjk_enclose(va, p, na, vb, nb, rel_tol, max_iter, W, IA, IB):  # pragma: no cover
    """GJK on A - B (the iteration of `gjk_batch`) keeping the final simplex: returns the
    number of its points written to W, IA, IB (4 when the origin is inside a tetrahedron,
    fewer when it lies on a lower simplex, i.e. touching), or -1 when the pair is separated."""
    w = np.zeros((4, 3))
    ia = np.zeros(4, np.int64)
    ib = np.zeros(4, np.int64)
    lam = np.zeros(4)
    lam_g = np.zeros(4)
    valid = np.zeros(4, np.bool_)
    D = np.zeros((4, 4))
    v = np.zeros(3)
    nw = np.zeros((4, 3))
    nia = np.zeros(4, np.int64)
    nib = np.zeros(4, np.int64)
    nl = np.zeros(4)
    lam[1] = 1.0
    for c in range(3):
        w[1, c] = va[p, 0, c] - vb[p, 0, c]
        v[c] = w[1, c]
    for _ in range(max_iter):
        sa, sb = _support_m(va, p, na, vb, nb, -v[0], -v[1], -v[2])
        wn0 = va[p, sa, 0] - vb[p, sb, 0]
        wn1 = va[p, sa, 1] - vb[p, sb, 1]
        wn2 = va[p, sa, 2] - vb[p, sb, 2]
        vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
        if vv <= 1e-24:  # touching: the origin is on the current simplex
            n = 0
            for j in range(4):
                if lam[j] > 0.0:
                    for c in range(3):
                        W[n, c] = w[j, c]
                    IA[n] = ia[j]
                    IB[n] = ib[j]
                    n += 1
            return n
        gap = vv - (v[0] * wn0 + v[1] * wn1 + v[2] * wn2)
        dup = False
        for j in range(4):
            if lam[j] > 0.0 and ia[j] == sa and ib[j] == sb:
                dup = True
        if gap <= rel_tol * vv or dup:
            return -1
        w[0, 0] = wn0
        w[0, 1] = wn1
        w[0, 2] = wn2
        ia[0] = sa
        ib[0] = sb
        for j in range(4):
            valid[j] = lam[j] > 0.0
        valid[0] = True
        _project(w, valid, lam_g, D)
        used = 0
        for j in range(4):
            if lam_g[j] > 0.0:
                used += 1
        if used == 4:  # the origin is inside the tetrahedron
            for j in range(4):
                for c in range(3):
                    W[j, c] = w[j, c]
                IA[j] = ia[j]
                IB[j] = ib[j]
            return 4
        for c in range(3):
            v[c] = 0.0
            for j in range(4):
                v[c] += lam_g[j] * w[j, c]
        for j in range(4):
            nia[j] = 0
            nib[j] = 0
            nl[j] = 0.0
            for c in range(3):
                nw[j, c] = 0.0
        s = 1
        for j in range(4):
            if lam_g[j] > 0.0 and s < 4:
                for c in range(3):
                    nw[s, c] = w[j, c]
                nia[s] = ia[j]
                nib[s] = ib[j]
                nl[s] = lam_g[j]
                s += 1
        for j in range(4):
            for c in range(3):
                w[j, c] = nw[j, c]
            ia[j] = nia[j]
            ib[j] = nib[j]
            lam[j] = nl[j]
    return -1


@njit(cache=True)
def _add_support(va, p, na, vb, nb, dx, dy, dz, W, IA, IB, k):  # pragma: no cover
    i, j = _support_m(va, p, na, vb, nb, dx, dy, dz)
    for c in range(3):
        W[k, c] = va[p, i, c] - vb[p, j, c]
    IA[k] = i
    IB[k] = j


@njit(cache=True)
def _expand_simplex(va, p, na, vb, nb, n, W, IA, IB, eps):  # pragma: no cover - compiled
    """Grow a simplex of n points that holds the origin into a tetrahedron (which then holds
    it too) by support points along directions that leave its affine hull; False if A - B is
    flat (never for solids)."""
    if n == 1:
        ok = False
        for k in range(6):
            sg = 1.0 if k % 2 == 0 else -1.0
            ax = k // 2
            _add_support(va, p, na, vb, nb, sg if ax == 0 else 0.0, sg if ax == 1 else 0.0,
                         sg if ax == 2 else 0.0, W, IA, IB, 1)
            ex, ey, ez = W[1, 0] - W[0, 0], W[1, 1] - W[0, 1], W[1, 2] - W[0, 2]
            if ex * ex + ey * ey + ez * ez > eps * eps:
                ok = True
                break
        if not ok:
            return False
        n = 2
    if n == 2:
        dx, dy, dz = W[1, 0] - W[0, 0], W[1, 1] - W[0, 1], W[1, 2] - W[0, 2]
        dl = np.sqrt(dx * dx + dy * dy + dz * dz)
        # v1 = d x (the axis along d's smallest component), v2 = d x v1: both normal to d.
        if abs(dx) <= abs(dy) and abs(dx) <= abs(dz):
            v1x, v1y, v1z = 0.0, dz, -dy
        elif abs(dy) <= abs(dz):
            v1x, v1y, v1z = -dz, 0.0, dx
        else:
            v1x, v1y, v1z = dy, -dx, 0.0
        v2x, v2y, v2z = dy * v1z - dz * v1y, dz * v1x - dx * v1z, dx * v1y - dy * v1x
        n1 = np.sqrt(v1x * v1x + v1y * v1y + v1z * v1z)
        n2 = np.sqrt(v2x * v2x + v2y * v2y + v2z * v2z)
        ok = False
        for t in range(8):  # directions around the line, 45 degrees apart
            c, s = np.cos(t * np.pi / 4.0), np.sin(t * np.pi / 4.0)
            ex = c * v1x / n1 + s * v2x / n2
            ey = c * v1y / n1 + s * v2y / n2
            ez = c * v1z / n1 + s * v2z / n2
            _add_support(va, p, na, vb, nb, ex, ey, ez, W, IA, IB, 2)
            rx, ry, rz = W[2, 0] - W[0, 0], W[2, 1] - W[0, 1], W[2, 2] - W[0, 2]
            cx, cy, cz = ry * dz - rz * dy, rz * dx - rx * dz, rx * dy - ry * dx
            if np.sqrt(cx * cx + cy * cy + cz * cz) > eps * dl:  # off the line
                ok = True
                break
        if not ok:
            return False
        n = 3
    if n == 3:
        ax_, ay_, az_ = W[1, 0] - W[0, 0], W[1, 1] - W[0, 1], W[1, 2] - W[0, 2]
        bx_, by_, bz_ = W[2, 0] - W[0, 0], W[2, 1] - W[0, 1], W[2, 2] - W[0, 2]
        nx, ny, nz = ay_ * bz_ - az_ * by_, az_ * bx_ - ax_ * bz_, ax_ * by_ - ay_ * bx_
        nl = np.sqrt(nx * nx + ny * ny + nz * nz)
        if nl <= 0.0:
            return False
        ok = False
        for k in range(2):
            sgn = 1.0 - 2.0 * k
            _add_support(va, p, na, vb, nb, sgn * nx, sgn * ny, sgn * nz, W, IA, IB, 3)
            h = (nx * (W[3, 0] - W[0, 0]) + ny * (W[3, 1] - W[0, 1]) + nz * (W[3, 2] - W[0, 2])) / nl
            if abs(h) > eps:
                ok = True
                break
        if not ok:
            return False
    return True


@njit(cache=True)
def _set_face(W, F, FN, FD, f, i, j, k):  # pragma: no cover - compiled
    F[f, 0] = i
    F[f, 1] = j
    F[f, 2] = k
    ax, ay, az = W[j, 0] - W[i, 0], W[j, 1] - W[i, 1], W[j, 2] - W[i, 2]
    bx, by, bz = W[k, 0] - W[i, 0], W[k, 1] - W[i, 1], W[k, 2] - W[i, 2]
    nx, ny, nz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
    nl = np.sqrt(nx * nx + ny * ny + nz * nz)
    if nl <= 1e-30:  # a sliver: never chosen, never visible
        FN[f, 0] = 0.0
        FN[f, 1] = 0.0
        FN[f, 2] = 0.0
        FD[f] = np.inf
        return
    FN[f, 0] = nx / nl
    FN[f, 1] = ny / nl
    FN[f, 2] = nz / nl
    FD[f] = FN[f, 0] * W[i, 0] + FN[f, 1] * W[i, 1] + FN[f, 2] * W[i, 2]


@njit(cache=True)
def _epa_one(va, p, na, vb, nb, rel_tol, W, IA, IB, F, FN, FD, alive, EB, out):  # pragma: no cover
    """EPA of one overlapping pair. Returns 0 on success with out = (support value h of A - B
    along the normal n of the closest face, n (3), barycentric weights (3)) and the face's
    vertex slots in out[7:10]; a positive code on failure (1 separated, 2 flat, 3 no
    convergence, 4 numerical trouble)."""
    n = _gjk_enclose(va, p, na, vb, nb, rel_tol, 64, W, IA, IB)
    if n < 0:
        return 1
    if n < 4:
        if not _expand_simplex(va, p, na, vb, nb, n, W, IA, IB, 1e-10):
            return 2
    # Orient the tetrahedron: its faces' normals point away from the opposite vertex.
    d1x, d1y, d1z = W[1, 0] - W[0, 0], W[1, 1] - W[0, 1], W[1, 2] - W[0, 2]
    d2x, d2y, d2z = W[2, 0] - W[0, 0], W[2, 1] - W[0, 1], W[2, 2] - W[0, 2]
    d3x, d3y, d3z = W[3, 0] - W[0, 0], W[3, 1] - W[0, 1], W[3, 2] - W[0, 2]
    det = (d1x * (d2y * d3z - d2z * d3y) - d1y * (d2x * d3z - d2z * d3x)
           + d1z * (d2x * d3y - d2y * d3x))
    if det == 0.0:
        return 2
    if det > 0.0:
        for c in range(3):
            t = W[1, c]
            W[1, c] = W[2, c]
            W[2, c] = t
        t2 = IA[1]
        IA[1] = IA[2]
        IA[2] = t2
        t2 = IB[1]
        IB[1] = IB[2]
        IB[2] = t2
    nv = 4
    _set_face(W, F, FN, FD, 0, 0, 1, 2)
    _set_face(W, F, FN, FD, 1, 0, 3, 1)
    _set_face(W, F, FN, FD, 2, 0, 2, 3)
    _set_face(W, F, FN, FD, 3, 1, 3, 2)
    nf = 4
    for f in range(4):
        alive[f] = True
    nf_max = F.shape[0]
    nv_max = W.shape[0]
    scale = 0.0
    for i in range(4):
        for c in range(3):
            scale = max(scale, abs(W[i, c]))
    scale = max(scale, 1e-3)
    for _ in range(nv_max):
        # The closest live face.
        f = -1
        best = np.inf
        for g in range(nf):
            if alive[g] and FD[g] < best:
                best = FD[g]
                f = g
        if f < 0 or best == np.inf:
            return 4
        if best < -1e-9 * scale:  # the origin left the polytope: rounding trouble
            return 4
        nx, ny, nz = FN[f, 0], FN[f, 1], FN[f, 2]
        i, j = _support_m(va, p, na, vb, nb, nx, ny, nz)
        wx = va[p, i, 0] - vb[p, j, 0]
        wy = va[p, i, 1] - vb[p, j, 1]
        wz = va[p, i, 2] - vb[p, j, 2]
        h = nx * wx + ny * wy + nz * wz
        known = False
        for k in range(nv):
            if IA[k] == i and IB[k] == j:
                known = True
        if h - best <= 1e-12 * scale or known:
            # The face's plane supports A - B: a face of it (within rounding).
            i0, i1, i2 = F[f, 0], F[f, 1], F[f, 2]
            qx, qy, qz = best * nx, best * ny, best * nz
            # Barycentric coordinates of q in the triangle (Cramer on the Gram system).
            e1x, e1y, e1z = W[i1, 0] - W[i0, 0], W[i1, 1] - W[i0, 1], W[i1, 2] - W[i0, 2]
            e2x, e2y, e2z = W[i2, 0] - W[i0, 0], W[i2, 1] - W[i0, 1], W[i2, 2] - W[i0, 2]
            rx, ry, rz = qx - W[i0, 0], qy - W[i0, 1], qz - W[i0, 2]
            g11 = e1x * e1x + e1y * e1y + e1z * e1z
            g12 = e1x * e2x + e1y * e2y + e1z * e2z
            g22 = e2x * e2x + e2y * e2y + e2z * e2z
            r1 = e1x * rx + e1y * ry + e1z * rz
            r2 = e2x * rx + e2y * ry + e2z * rz
            dg = g11 * g22 - g12 * g12
            if dg <= 0.0:
                return 4
            l1 = (r1 * g22 - r2 * g12) / dg
            l2 = (r2 * g11 - r1 * g12) / dg
            l0 = 1.0 - l1 - l2
            # Clip to the triangle (the projection lies in it up to rounding).
            l0 = max(l0, 0.0)
            l1 = max(l1, 0.0)
            l2 = max(l2, 0.0)
            tot = l0 + l1 + l2
            out[0] = max(h, best)
            out[1] = nx
            out[2] = ny
            out[3] = nz
            out[4] = l0 / tot
            out[5] = l1 / tot
            out[6] = l2 / tot
            out[7] = i0
            out[8] = i1
            out[9] = i2
            return 0
        if nv >= nv_max:
            return 3
        W[nv, 0] = wx
        W[nv, 1] = wy
        W[nv, 2] = wz
        IA[nv] = i
        IB[nv] = j
        # Faces that see the new point go; the boundary of what goes (the horizon) is coned.
        ne = 0
        for g in range(nf):
            if not alive[g]:
                continue
            s = (FN[g, 0] * (wx - W[F[g, 0], 0]) + FN[g, 1] * (wy - W[F[g, 0], 1])
                 + FN[g, 2] * (wz - W[F[g, 0], 2]))
            if g == f or s > 1e-14 * scale:
                alive[g] = False
                for e in range(3):
                    EB[ne, 0] = F[g, e]
                    EB[ne, 1] = F[g, (e + 1) % 3]
                    ne += 1
        # Compact the face slots when the new faces might not fit.
        if nf + ne > nf_max:
            k = 0
            for g in range(nf):
                if alive[g]:
                    F[k, 0], F[k, 1], F[k, 2] = F[g, 0], F[g, 1], F[g, 2]
                    FN[k, 0], FN[k, 1], FN[k, 2] = FN[g, 0], FN[g, 1], FN[g, 2]
                    FD[k] = FD[g]
                    alive[k] = True
                    k += 1
            nf = k
            if nf + ne > nf_max:
                return 3
        for e in range(ne):
            a, b = EB[e, 0], EB[e, 1]
            twin = False
            for e2 in range(ne):
                if EB[e2, 0] == b and EB[e2, 1] == a:
                    twin = True
                    break
            if not twin:
                _set_face(W, F, FN, FD, nf, a, b, nv)
                alive[nf] = True
                nf += 1
        nv += 1
    return 3


@njit(cache=True)
def _feature(w, n, ux, uy, uz, take_min, tol, idx):  # pragma: no cover - compiled
    """Vertices of w[:n] within tol of the support plane along u (min or max projection):
    their count, written to idx, and whether they span a face (three not on a line)."""
    best = np.inf if take_min else -np.inf
    for i in range(n):
        s = w[i, 0] * ux + w[i, 1] * uy + w[i, 2] * uz
        if (take_min and s < best) or ((not take_min) and s > best):
            best = s
    c = 0
    for i in range(n):
        s = w[i, 0] * ux + w[i, 1] * uy + w[i, 2] * uz
        if (take_min and s <= best + tol) or ((not take_min) and s >= best - tol):
            idx[c] = i
            c += 1
    return c


@njit(cache=True)
def _extent(w, idx, c, tol):  # pragma: no cover - compiled
    """Dimension (0, 1, 2) of the points w[idx[:c]] at tolerance tol, and the two farthest
    apart of them (from the first: the farthest from it, then the farthest from that)."""
    i0 = idx[0]
    far = i0
    dbest = -1.0
    for k in range(c):
        i = idx[k]
        d = (w[i, 0] - w[i0, 0]) ** 2 + (w[i, 1] - w[i0, 1]) ** 2 + (w[i, 2] - w[i0, 2]) ** 2
        if d > dbest:
            dbest = d
            far = i
    a = far
    b = a
    dbest = -1.0
    for k in range(c):
        i = idx[k]
        d = (w[i, 0] - w[a, 0]) ** 2 + (w[i, 1] - w[a, 1]) ** 2 + (w[i, 2] - w[a, 2]) ** 2
        if d > dbest:
            dbest = d
            b = i
    L = np.sqrt(dbest)
    if L <= tol:
        return 0, a, b
    ex, ey, ez = (w[b, 0] - w[a, 0]) / L, (w[b, 1] - w[a, 1]) / L, (w[b, 2] - w[a, 2]) / L
    for k in range(c):
        i = idx[k]
        rx, ry, rz = w[i, 0] - w[a, 0], w[i, 1] - w[a, 1], w[i, 2] - w[a, 2]
        cx, cy, cz = ry * ez - rz * ey, rz * ex - rx * ez, rx * ey - ry * ex
        if cx * cx + cy * cy + cz * cz > tol * tol:
            return 2, a, b
    return 1, a, b


@njit(cache=True)
def epa_batch(va, nva, vb, nvb, rel_tol, dist, pa, pb, normal, kind, status):  # pragma: no cover
    """Penetration depth of overlapping pairs conv(va[m, :nva[m]]) and conv(vb[m, :nvb[m]]) by
    EPA, results in place (see the module docstring); status[m] = 0 on success, else the code
    of `_epa_one` (the caller then takes another route for that pair).

    Witnesses follow `sat_penetration`'s rules on the two hulls, read from the features of both
    bodies along the normal u at 1e-10 m (which face axes attain the maximum, taken in its
    order): a face of A -> the mean of B's contact feature, lifted onto A's plane by
    distance * u; a face of B -> the mean of A's contact feature; edge against edge -> the
    closest points of the two edge lines; a vertex contact keeps EPA's own witness (the
    barycentric point of the closest face of A - B).
    """
    m = va.shape[0]
    W = np.empty((_NV_MAX, 3))
    IA = np.empty(_NV_MAX, np.int64)
    IB = np.empty(_NV_MAX, np.int64)
    F = np.empty((_NF_MAX, 3), np.int64)
    FN = np.empty((_NF_MAX, 3))
    FD = np.empty(_NF_MAX)
    alive = np.zeros(_NF_MAX, np.bool_)
    EB = np.empty((3 * _NF_MAX, 2), np.int64)
    out = np.empty(10)
    idx_a = np.empty(va.shape[1], np.int64)
    idx_b = np.empty(vb.shape[1], np.int64)
    tmp = np.empty(3)
    tol = 1e-10
    for p in range(m):
        na, nb = nva[p], nvb[p]
        code = _epa_one(va, p, na, vb, nb, rel_tol, W, IA, IB, F, FN, FD, alive, EB, out)
        status[p] = code
        if code != 0:
            dist[p] = 0.0
            continue
        h = out[0]
        ux, uy, uz = -out[1], -out[2], -out[3]
        sep = -h
        dist[p] = sep
        normal[p, 0], normal[p, 1], normal[p, 2] = ux, uy, uz
        # EPA's own witness: the barycentric point of the closest face on A.
        ex = 0.0
        ey = 0.0
        ez = 0.0
        for k in range(3):
            s = int(out[7 + k])
            lam = out[4 + k]
            ex += lam * va[p, IA[s], 0]
            ey += lam * va[p, IA[s], 1]
            ez += lam * va[p, IA[s], 2]
        wa = va[p]
        wb = vb[p]
        # Which axis `sat_penetration` would take on the hulls, in exact arithmetic: the first
        # of [a face of A with normal u (A's top along u a face), a face of B with normal u
        # (B's top), -(a face of A) (A's bottom), -(a face of B) (B's bottom)], else edges.
        c_top = _feature(wa, na, ux, uy, uz, False, tol, idx_a)
        dim_a_top, _, _ = _extent(wa, idx_a, c_top, tol)
        c_bot = _feature(wb, nb, ux, uy, uz, True, tol, idx_b)
        dim_b_bot, _, _ = _extent(wb, idx_b, c_bot, tol)
        cb = _feature(wb, nb, ux, uy, uz, False, tol, idx_b)  # B's contact side (top)
        dim_b, b0, b1 = _extent(wb, idx_b, cb, tol)
        ca = _feature(wa, na, ux, uy, uz, True, tol, idx_a)  # A's contact side (bottom)
        dim_a, a0, a1 = _extent(wa, idx_a, ca, tol)
        if dim_a_top == 2 or (dim_b != 2 and dim_a == 2):
            kind[p] = KIND_A  # A's face against B's feature: B's feature, lifted
            sx = 0.0
            sy = 0.0
            sz = 0.0
            for k in range(cb):
                sx += wb[idx_b[k], 0]
                sy += wb[idx_b[k], 1]
                sz += wb[idx_b[k], 2]
            pa[p, 0], pa[p, 1], pa[p, 2] = sx / cb + sep * ux, sy / cb + sep * uy, sz / cb + sep * uz
        elif dim_b == 2 or dim_b_bot == 2:
            kind[p] = KIND_B  # B's face against A's feature
            sx = 0.0
            sy = 0.0
            sz = 0.0
            for k in range(ca):
                sx += wa[idx_a[k], 0]
                sy += wa[idx_a[k], 1]
                sz += wa[idx_a[k], 2]
            pa[p, 0], pa[p, 1], pa[p, 2] = sx / ca, sy / ca, sz / ca
        elif dim_a == 1 and dim_b == 1:
            kind[p] = KIND_EDGE
            _line_closest(wa[a0], wa[a1], wb[b0], wb[b1], tmp)
            pa[p, 0], pa[p, 1], pa[p, 2] = tmp[0], tmp[1], tmp[2]
        else:
            kind[p] = KIND_EDGE
            pa[p, 0], pa[p, 1], pa[p, 2] = ex, ey, ez
        pb[p, 0] = pa[p, 0] - sep * ux
        pb[p, 1] = pa[p, 1] - sep * uy
        pb[p, 2] = pa[p, 2] - sep * uz


@njit(cache=True)
def swept_split(sv, nv, mult0, normal, dist, wt, pa_t, pa_u):  # pragma: no cover - compiled
    """Split a swept-hull contact between its two poses (`CollisionModel._swept_penetration_rows`).

    sv (M, L, 3): the piece's nv[m] vertices at q_t in slots [0, nv), the same at q_{t+1} in
    [nv, 2 nv). The contact feature is the set of vertices within 1e-9 + 1e-3 * depth of the
    support plane along the normal; wt[m] is the fraction of it at q_t, pa_t / pa_u the means
    of its vertices at each pose (that pose's first vertex if none). Each pose's vertex 0
    counts mult0[m] times (the padded layout's copies of it; 1 to count every vertex once).
    """
    m = sv.shape[0]
    for p in range(m):
        ux, uy, uz = normal[p, 0], normal[p, 1], normal[p, 2]
        n = nv[p]
        lo = np.inf
        for k in range(2 * n):
            s = sv[p, k, 0] * ux + sv[p, k, 1] * uy + sv[p, k, 2] * uz
            if s < lo:
                lo = s
        tol = 1e-9 + 1e-3 * max(0.0, -dist[p])
        c0 = 0.0
        c1 = 0.0
        a0x = 0.0
        a0y = 0.0
        a0z = 0.0
        a1x = 0.0
        a1y = 0.0
        a1z = 0.0
        for k in range(2 * n):
            s = sv[p, k, 0] * ux + sv[p, k, 1] * uy + sv[p, k, 2] * uz
            if s <= lo + tol:
                w = float(mult0[p]) if (k == 0 or k == n) else 1.0
                if k < n:
                    c0 += w
                    a0x += w * sv[p, k, 0]
                    a0y += w * sv[p, k, 1]
                    a0z += w * sv[p, k, 2]
                else:
                    c1 += w
                    a1x += w * sv[p, k, 0]
                    a1y += w * sv[p, k, 1]
                    a1z += w * sv[p, k, 2]
        wt[p] = c0 / (c0 + c1)
        if c0 > 0:
            pa_t[p, 0], pa_t[p, 1], pa_t[p, 2] = a0x / c0, a0y / c0, a0z / c0
        else:
            pa_t[p, 0], pa_t[p, 1], pa_t[p, 2] = sv[p, 0, 0], sv[p, 0, 1], sv[p, 0, 2]
        if c1 > 0:
            pa_u[p, 0], pa_u[p, 1], pa_u[p, 2] = a1x / c1, a1y / c1, a1z / c1
        else:
            pa_u[p, 0], pa_u[p, 1], pa_u[p, 2] = sv[p, n, 0], sv[p, n, 1], sv[p, n, 2]


# ---------------------------------------------------------------------------- planar robots

@njit(cache=True)
def _hull2d(x, y, n, order, hull):  # pragma: no cover - compiled
    """Counter-clockwise convex hull of the points (x, y)[:n] (Andrew's monotone chain,
    collinear points dropped): writes point indices to hull, returns their count."""
    # Sort by x, then y (a stable sort on y first, then on x).
    o1 = np.argsort(y[:n], kind="mergesort")
    xs = np.empty(n)
    for i in range(n):
        xs[i] = x[o1[i]]
    o2 = np.argsort(xs, kind="mergesort")
    for i in range(n):
        order[i] = o1[o2[i]]
    h = 0
    for ii in range(n):  # the lower chain, left to right
        i = order[ii]
        while h >= 2 and ((x[hull[h - 1]] - x[hull[h - 2]]) * (y[i] - y[hull[h - 2]])
                          - (y[hull[h - 1]] - y[hull[h - 2]]) * (x[i] - x[hull[h - 2]])) <= 0.0:
            h -= 1
        hull[h] = i
        h += 1
    lower_end = h  # the upper chain starts at the lower's last point, right to left
    for ii in range(n - 2, -1, -1):
        i = order[ii]
        while h >= lower_end + 1 and ((x[hull[h - 1]] - x[hull[h - 2]]) * (y[i] - y[hull[h - 2]])
                                      - (y[hull[h - 1]] - y[hull[h - 2]]) * (x[i] - x[hull[h - 2]])) <= 0.0:
            h -= 1
        hull[h] = i
        h += 1
    h -= 1  # its last point is the first again
    return max(h, 1)


@njit(cache=True)
def planar_batch(va, nva, vb, nvb, e1, e2, dist, pa, pb, normal):  # pragma: no cover - compiled
    """`ccdrake.geometry.distance.planar_penetration` of every pair, in place: the 2-D
    separating-axis depth of the hulls projected on the plane spanned by e1, e2 (axes: the edge
    normals of both projected hulls, then their negatives; the first maximum wins), with its
    witness rule."""
    m = va.shape[0]
    ka, kb = va.shape[1], vb.shape[1]
    xa, ya = np.empty(ka), np.empty(ka)
    xb, yb = np.empty(kb), np.empty(kb)
    oa, ob = np.empty(ka, np.int64), np.empty(kb, np.int64)
    ha, hb = np.empty(2 * ka + 2, np.int64), np.empty(2 * kb + 2, np.int64)
    ax = np.empty((2 * (ka + kb) + 4, 3))
    own = np.empty(2 * (ka + kb) + 4, np.bool_)
    for p in range(m):
        na, nb = nva[p], nvb[p]
        for i in range(na):
            xa[i] = va[p, i, 0] * e1[0] + va[p, i, 1] * e1[1] + va[p, i, 2] * e1[2]
            ya[i] = va[p, i, 0] * e2[0] + va[p, i, 1] * e2[1] + va[p, i, 2] * e2[2]
        for i in range(nb):
            xb[i] = vb[p, i, 0] * e1[0] + vb[p, i, 1] * e1[1] + vb[p, i, 2] * e1[2]
            yb[i] = vb[p, i, 0] * e2[0] + vb[p, i, 1] * e2[1] + vb[p, i, 2] * e2[2]
        ca = _hull2d(xa, ya, na, oa, ha)
        cb = _hull2d(xb, yb, nb, ob, hb)
        c = 0
        for side in range(2):  # edge normals of A's hull, then B's
            cnt = ca if side == 0 else cb
            for k in range(cnt):
                if side == 0:
                    i, j = ha[k], ha[(k + 1) % cnt]
                    dx, dy = xa[j] - xa[i], ya[j] - ya[i]
                else:
                    i, j = hb[k], hb[(k + 1) % cnt]
                    dx, dy = xb[j] - xb[i], yb[j] - yb[i]
                L = np.sqrt(dx * dx + dy * dy)
                if L == 0.0:
                    continue
                nx, ny = dy / L, -dx / L  # outward for a counter-clockwise ring
                for r in range(3):
                    ax[c, r] = nx * e1[r] + ny * e2[r]
                own[c] = side == 0
                c += 1
        for k in range(c):  # and their negatives
            for r in range(3):
                ax[c + k, r] = -ax[k, r]
            own[c + k] = own[k]
        best = -np.inf
        kb_ = 0
        for k in range(2 * c):
            mn = np.inf
            for i in range(na):
                mn = min(mn, ax[k, 0] * va[p, i, 0] + ax[k, 1] * va[p, i, 1] + ax[k, 2] * va[p, i, 2])
            mx = -np.inf
            for i in range(nb):
                mx = max(mx, ax[k, 0] * vb[p, i, 0] + ax[k, 1] * vb[p, i, 1] + ax[k, 2] * vb[p, i, 2])
            if mn - mx > best:
                best = mn - mx
                kb_ = k
        ux, uy, uz = ax[kb_, 0], ax[kb_, 1], ax[kb_, 2]
        if own[kb_]:  # a's edge against b's support vertex
            bi = 0
            mx = -np.inf
            for i in range(nb):
                d = ux * vb[p, i, 0] + uy * vb[p, i, 1] + uz * vb[p, i, 2]
                if d > mx:
                    mx = d
                    bi = i
            for r in range(3):
                pb[p, r] = vb[p, bi, r]
                pa[p, r] = vb[p, bi, r] + best * ax[kb_, r]
        else:
            ai = 0
            mn = np.inf
            for i in range(na):
                d = ux * va[p, i, 0] + uy * va[p, i, 1] + uz * va[p, i, 2]
                if d < mn:
                    mn = d
                    ai = i
            for r in range(3):
                pa[p, r] = va[p, ai, r]
                pb[p, r] = va[p, ai, r] - best * ax[kb_, r]
        dist[p] = best
        normal[p, 0], normal[p, 1], normal[p, 2] = ux, uy, uz
