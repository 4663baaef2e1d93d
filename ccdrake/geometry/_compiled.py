"""Compiled (numba) twins of the batched distance kernels of `ccdrake.geometry.distance`.

Profiling a planner collision query (32 Franka waypoints, tool and rack) showed the numpy
kernels spending most of their time in per-call dispatch over small arrays, and running in
lockstep until the slowest pair converges. These kernels loop over pairs in compiled code, each
pair iterating only as long as it needs. Same algorithms, same results (tested against the numpy
versions): GJK with the closest point of each simplex taken over the sub-faces that contain the
newest support point. Still pure numerics: no pydrake, no scene objects.
"""

from __future__ import annotations

import numpy as np
from ccdrake._jit import njit  # numba.njit with a per-machine cache (ccdrake._jit)

__all__ = ["gjk_batch", "gjk_indexed", "fw_interpolated"]

@njit(cache=True, inline="always")
def _dot3(w, i, j):  # pragma: no cover - compiled
    return w[i, 0] * w[j, 0] + w[i, 1] * w[j, 1] + w[i, 2] * w[j, 2]


@njit(cache=True)
def _project(w, valid, lam_out, D):  # pragma: no cover - compiled
    """Closest point to the origin of conv(w[valid]) over the faces containing slot 0.

    w (4, 3); valid (4,) bool; D (4, 4) scratch; writes the weights into lam_out (4,).
    With d_i = w_i - w_0, the nearest point of a face's affine hull is w_0 + sum mu_i d_i with
    G mu = -d . w_0 (G the Gram matrix of the d_i), solved in closed form per face; the face
    whose weights are all positive and whose point is nearest wins.
    """
    for i in range(4):
        for j in range(4):
            D[i, j] = _dot3(w, i, j)
    best = np.inf
    b0 = 1.0
    b1 = 0.0
    b2 = 0.0
    b3 = 0.0
    # Gram entries relative to slot 0: g(i, j) = (w_i - w_0).(w_j - w_0), r_i = -(w_i - w_0).w_0
    for f in range(8):
        if f == 0:
            nn = D[0, 0]
            if nn < best:
                best, b0, b1, b2, b3 = nn, 1.0, 0.0, 0.0, 0.0
            continue
        if f <= 3:
            i = f
            if not valid[i]:
                continue
            gii = D[i, i] - 2 * D[0, i] + D[0, 0]
            if gii <= 1e-300:
                continue
            mu = -(D[i, 0] - D[0, 0]) / gii
            if mu <= -1e-12 or mu >= 1.0 + 1e-12:
                continue
            l0 = 1.0 - mu
            nn = l0 * l0 * D[0, 0] + 2 * l0 * mu * D[0, i] + mu * mu * D[i, i]
            if nn < best:
                best = nn
                b0, b1, b2, b3 = l0, 0.0, 0.0, 0.0
                if i == 1:
                    b1 = mu
                elif i == 2:
                    b2 = mu
                else:
                    b3 = mu
            continue
        if f <= 6:
            if f == 4:
                i, j = 1, 2
            elif f == 5:
                i, j = 1, 3
            else:
                i, j = 2, 3
            if not (valid[i] and valid[j]):
                continue
            a = D[i, i] - 2 * D[0, i] + D[0, 0]
            c = D[j, j] - 2 * D[0, j] + D[0, 0]
            bb = D[i, j] - D[0, i] - D[0, j] + D[0, 0]
            det = a * c - bb * bb
            if det <= 1e-12 * a * c:
                continue
            ri = -(D[i, 0] - D[0, 0])
            rj = -(D[j, 0] - D[0, 0])
            mi = (ri * c - bb * rj) / det
            mj = (a * rj - ri * bb) / det
            l0 = 1.0 - mi - mj
            if mi <= -1e-12 or mj <= -1e-12 or l0 <= -1e-12:
                continue
            px = l0 * w[0, 0] + mi * w[i, 0] + mj * w[j, 0]
            py = l0 * w[0, 1] + mi * w[i, 1] + mj * w[j, 1]
            pz = l0 * w[0, 2] + mi * w[i, 2] + mj * w[j, 2]
            nn = px * px + py * py + pz * pz
            if nn < best:
                best = nn
                b0, b1, b2, b3 = l0, 0.0, 0.0, 0.0
                if i == 1:
                    b1 = mi
                else:
                    b2 = mi
                if j == 2:
                    b2 = mj
                else:
                    b3 = mj
            continue
        # Tetrahedron: barycentric coordinates of the origin.
        if not (valid[1] and valid[2] and valid[3]):
            continue
        d1x, d1y, d1z = w[1, 0] - w[0, 0], w[1, 1] - w[0, 1], w[1, 2] - w[0, 2]
        d2x, d2y, d2z = w[2, 0] - w[0, 0], w[2, 1] - w[0, 1], w[2, 2] - w[0, 2]
        d3x, d3y, d3z = w[3, 0] - w[0, 0], w[3, 1] - w[0, 1], w[3, 2] - w[0, 2]
        c1x, c1y, c1z = d2y * d3z - d2z * d3y, d2z * d3x - d2x * d3z, d2x * d3y - d2y * d3x
        c2x, c2y, c2z = d3y * d1z - d3z * d1y, d3z * d1x - d3x * d1z, d3x * d1y - d3y * d1x
        c3x, c3y, c3z = d1y * d2z - d1z * d2y, d1z * d2x - d1x * d2z, d1x * d2y - d1y * d2x
        det = d1x * c1x + d1y * c1y + d1z * c1z
        vol = np.sqrt((d1x * d1x + d1y * d1y + d1z * d1z) * (d2x * d2x + d2y * d2y + d2z * d2z)
                      * (d3x * d3x + d3y * d3y + d3z * d3z))
        if abs(det) <= 1e-12 * vol:
            continue
        m1 = -(c1x * w[0, 0] + c1y * w[0, 1] + c1z * w[0, 2]) / det
        m2 = -(c2x * w[0, 0] + c2y * w[0, 1] + c2z * w[0, 2]) / det
        m3 = -(c3x * w[0, 0] + c3y * w[0, 1] + c3z * w[0, 2]) / det
        l0 = 1.0 - m1 - m2 - m3
        if m1 <= -1e-12 or m2 <= -1e-12 or m3 <= -1e-12 or l0 <= -1e-12:
            continue
        best = 0.0
        b0, b1, b2, b3 = l0, m1, m2, m3
    b0 = max(b0, 0.0)
    b1 = max(b1, 0.0)
    b2 = max(b2, 0.0)
    b3 = max(b3, 0.0)
    tot = b0 + b1 + b2 + b3
    lam_out[0] = b0 / tot
    lam_out[1] = b1 / tot
    lam_out[2] = b2 / tot
    lam_out[3] = b3 / tot
    return best


@njit(cache=True)
def gjk_batch(va, vb, rel_tol, max_iter, dist, pa, pb, normal, iters, simplex_a,
              weights, inter):  # pragma: no cover - compiled
    """GJK distance of conv(va[m]) and conv(vb[m]) for every pair, results in place.

    va (M, Ka, 3), vb (M, Kb, 3). Outputs as `ccdrake.geometry.distance.PairDistance` plus
    ``inter`` (M,) for overlapping or touching pairs (distance 0, normal 0).
    """
    m = va.shape[0]
    ka = va.shape[1]
    kb = vb.shape[1]
    w = np.zeros((4, 3))
    ia = np.zeros(4, dtype=np.int64)
    ib = np.zeros(4, dtype=np.int64)
    lam = np.zeros(4)
    lam_g = np.zeros(4)
    valid = np.zeros(4, dtype=np.bool_)
    v = np.zeros(3)
    D = np.zeros((4, 4))
    nw = np.zeros((4, 3))
    nia = np.zeros(4, dtype=np.int64)
    nib = np.zeros(4, dtype=np.int64)
    nl = np.zeros(4)
    for p in range(m):
        for j in range(4):
            ia[j] = 0
            ib[j] = 0
            lam[j] = 0.0
        lam[1] = 1.0
        for c in range(3):
            w[1, c] = va[p, 0, c] - vb[p, 0, c]
            v[c] = w[1, c]
        it = 0
        touching = False
        for _ in range(max_iter):
            it += 1
            sa = 0
            best = np.inf
            for i in range(ka):
                d = va[p, i, 0] * v[0] + va[p, i, 1] * v[1] + va[p, i, 2] * v[2]
                if d < best:
                    best = d
                    sa = i
            sb = 0
            best = -np.inf
            for i in range(kb):
                d = vb[p, i, 0] * v[0] + vb[p, i, 1] * v[1] + vb[p, i, 2] * v[2]
                if d > best:
                    best = d
                    sb = i
            wn0 = va[p, sa, 0] - vb[p, sb, 0]
            wn1 = va[p, sa, 1] - vb[p, sb, 1]
            wn2 = va[p, sa, 2] - vb[p, sb, 2]
            vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
            gap = vv - (v[0] * wn0 + v[1] * wn1 + v[2] * wn2)
            if vv <= 1e-24:
                touching = True
                break
            dup = False
            for j in range(4):
                if lam[j] > 0.0 and ia[j] == sa and ib[j] == sb:
                    dup = True
            if gap <= rel_tol * vv or dup:
                break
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
            v[0] = 0.0
            v[1] = 0.0
            v[2] = 0.0
            for j in range(4):
                for c in range(3):
                    v[c] += lam_g[j] * w[j, c]
            # Compact the used points into slots 1..3 (stable), freeing slot 0.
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
            if used == 4:  # origin inside a tetrahedron: overlap
                touching = True
                for j in range(4):
                    ia[j] = nia[j]
                    ib[j] = nib[j]
                    lam[j] = nl[j]
                break
            for j in range(4):
                for c in range(3):
                    w[j, c] = nw[j, c]
                ia[j] = nia[j]
                ib[j] = nib[j]
                lam[j] = nl[j]
        iters[p] = it
        inter[p] = touching
        a0 = 0.0
        a1 = 0.0
        a2 = 0.0
        b0 = 0.0
        b1 = 0.0
        b2 = 0.0
        for j in range(4):
            simplex_a[p, j] = ia[j]
            weights[p, j] = lam[j]
            a0 += lam[j] * va[p, ia[j], 0]
            a1 += lam[j] * va[p, ia[j], 1]
            a2 += lam[j] * va[p, ia[j], 2]
            b0 += lam[j] * vb[p, ib[j], 0]
            b1 += lam[j] * vb[p, ib[j], 1]
            b2 += lam[j] * vb[p, ib[j], 2]
        pa[p, 0] = a0
        pa[p, 1] = a1
        pa[p, 2] = a2
        pb[p, 0] = b0
        pb[p, 1] = b1
        pb[p, 2] = b2
        dx = a0 - b0
        dy = a1 - b1
        dz = a2 - b2
        dd = np.sqrt(dx * dx + dy * dy + dz * dz)
        if touching or dd == 0.0:
            dist[p] = 0.0
            normal[p, 0] = 0.0
            normal[p, 1] = 0.0
            normal[p, 2] = 0.0
        else:
            dist[p] = dd
            normal[p, 0] = dx / dd
            normal[p, 1] = dy / dd
            normal[p, 2] = dz / dd


# ---------------------------------------------------------------------------- Frank-Wolfe

@njit(cache=True, inline="always")
def _shape(kind, eta, cap, s):  # pragma: no cover - compiled
    """(f(s), f'(s)) of the shaping function: kind 0 linear, 1 exponential with a cap."""
    if kind == 0:
        return s, 1.0
    z = eta * s
    if z > cap:
        ec = np.exp(cap)
        return (np.expm1(cap) + ec * (z - cap)) / eta, ec
    return np.expm1(z) / eta, np.exp(z)


@njit(cache=True)
def _tri_closest(px, py, pz, tri):  # pragma: no cover - compiled
    """Closest point of triangle tri (3, 3) to p (Ericson, Real-Time Collision Detection 5.1.5)."""
    ax, ay, az = tri[0, 0], tri[0, 1], tri[0, 2]
    abx, aby, abz = tri[1, 0] - ax, tri[1, 1] - ay, tri[1, 2] - az
    acx, acy, acz = tri[2, 0] - ax, tri[2, 1] - ay, tri[2, 2] - az
    apx, apy, apz = px - ax, py - ay, pz - az
    d1 = abx * apx + aby * apy + abz * apz
    d2 = acx * apx + acy * apy + acz * apz
    if d1 <= 0.0 and d2 <= 0.0:
        return ax, ay, az
    bpx, bpy, bpz = px - tri[1, 0], py - tri[1, 1], pz - tri[1, 2]
    d3 = abx * bpx + aby * bpy + abz * bpz
    d4 = acx * bpx + acy * bpy + acz * bpz
    if d3 >= 0.0 and d4 <= d3:
        return tri[1, 0], tri[1, 1], tri[1, 2]
    vc = d1 * d4 - d3 * d2
    if vc <= 0.0 and d1 >= 0.0 and d3 <= 0.0:
        v = d1 / (d1 - d3)
        return ax + v * abx, ay + v * aby, az + v * abz
    cpx, cpy, cpz = px - tri[2, 0], py - tri[2, 1], pz - tri[2, 2]
    d5 = abx * cpx + aby * cpy + abz * cpz
    d6 = acx * cpx + acy * cpy + acz * cpz
    if d6 >= 0.0 and d5 <= d6:
        return tri[2, 0], tri[2, 1], tri[2, 2]
    vb = d5 * d2 - d1 * d6
    if vb <= 0.0 and d2 >= 0.0 and d6 <= 0.0:
        w = d2 / (d2 - d6)
        return ax + w * acx, ay + w * acy, az + w * acz
    va = d3 * d6 - d5 * d4
    if va <= 0.0 and (d4 - d3) >= 0.0 and (d5 - d6) >= 0.0:
        w = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        bx, by, bz = tri[1, 0], tri[1, 1], tri[1, 2]
        return bx + w * (tri[2, 0] - bx), by + w * (tri[2, 1] - by), bz + w * (tri[2, 2] - bz)
    denom = 1.0 / (va + vb + vc)
    v = vb * denom
    w = vc * denom
    return ax + abx * v + acx * w, ay + aby * v + acy * w, az + abz * v + acz * w


@njit(cache=True)
def polytope_sdf(px, py, pz, normals, offsets, tris, tau):  # pragma: no cover - compiled
    """Exact SDF of a convex polytope at p and its gradient: (value, gx, gy, gz).

    Inside: the largest plane value (with ``tau`` > 0 its log-sum-exp, smooth across the
    medial axis, as `ConvexObject.signed_distance_and_gradient(smooth_inside=tau)`). Outside:
    the Euclidean distance, the nearest of the boundary triangles.
    """
    P = normals.shape[0]
    top = -np.inf
    im = 0
    for i in range(P):
        h = normals[i, 0] * px + normals[i, 1] * py + normals[i, 2] * pz - offsets[i]
        if h > top:
            top = h
            im = i
    if top <= 0.0:
        if tau <= 0.0:
            return top, normals[im, 0], normals[im, 1], normals[im, 2]
        tot = 0.0
        gx = 0.0
        gy = 0.0
        gz = 0.0
        for i in range(P):
            h = normals[i, 0] * px + normals[i, 1] * py + normals[i, 2] * pz - offsets[i]
            e = np.exp((h - top) / tau)
            tot += e
            gx += e * normals[i, 0]
            gy += e * normals[i, 1]
            gz += e * normals[i, 2]
        return top + tau * np.log(tot), gx / tot, gy / tot, gz / tot
    best = np.inf
    bx = 0.0
    by = 0.0
    bz = 0.0
    for f in range(tris.shape[0]):
        cx, cy, cz = _tri_closest(px, py, pz, tris[f])
        d2 = (px - cx) ** 2 + (py - cy) ** 2 + (pz - cz) ** 2
        if d2 < best:
            best = d2
            bx, by, bz = cx, cy, cz
    d = np.sqrt(best)
    if d == 0.0:
        return 0.0, normals[im, 0], normals[im, 1], normals[im, 2]
    return d, (px - bx) / d, (py - by) / d, (pz - bz) / d


@njit(cache=True)
def _interp(px, py, pz, n1, o1, t1, n2, o2, t2, alpha, kind, eta, cap, tau, g):  # pragma: no cover
    """Eq. (2) at p: value, gradient into g (3,)."""
    s1, a1, b1, c1 = polytope_sdf(px, py, pz, n1, o1, t1, tau)
    s2, a2, b2, c2 = polytope_sdf(px, py, pz, n2, o2, t2, tau)
    f1, d1 = _shape(kind, eta, cap, s1)
    f2, d2 = _shape(kind, eta, cap, s2)
    w1 = (1.0 - alpha) * d1
    w2 = alpha * d2
    g[0] = w1 * a1 + w2 * a2
    g[1] = w1 * b1 + w2 * b2
    g[2] = w1 * c1 + w2 * c2
    return (1.0 - alpha) * f1 + alpha * f2


@njit(cache=True)
def fw_interpolated(vsets, counts, cold, lam, n1, o1, t1, n2, o2, t2, alpha, kind, eta, cap, tau,
                    gap_tol, max_iter, stop_above, grid, x, val, grad, val_exact, gap,
                    iters):  # pragma: no cover - compiled
    """Pairwise Frank-Wolfe minimising eq. (2) over conv(vsets[m, :counts[m]]) for every m, in
    place.

    The algorithm of `ccdrake.geometry.distance.frank_wolfe_min` on the interpolated SDF of the
    polytopes (n1, o1, t1) -> (n2, o2, t2) (planes, offsets, boundary triangles), smoothed
    inside with ``tau``; ``lam`` (M, K) holds warm-start weights (rows summing to < 0.5 start
    cold) and receives the final ones (zero beyond each row's count). A cold row starts at the
    vertex minimising the linearisation at cold[m] (the centroid of its vertex set). ``val_exact``
    is the unsmoothed value at the final x.
    """
    m, kmax = vsets.shape[0], vsets.shape[1]
    ng = grid.shape[0]
    g = np.zeros(3)
    gb = np.zeros(3)
    sd = np.zeros(kmax)
    for p in range(m):
        k = counts[p]
        for j in range(k, kmax):
            lam[p, j] = 0.0
        tot = 0.0
        for j in range(k):
            tot += lam[p, j]
        if not tot > 0.5:
            _interp(cold[p, 0], cold[p, 1], cold[p, 2], n1, o1, t1, n2, o2, t2, alpha, kind, eta,
                    cap, tau, g)
            best = np.inf
            jb = 0
            for j in range(k):
                lam[p, j] = 0.0
                dd = vsets[p, j, 0] * g[0] + vsets[p, j, 1] * g[1] + vsets[p, j, 2] * g[2]
                if dd < best:
                    best = dd
                    jb = j
            lam[p, jb] = 1.0
        x0 = 0.0
        x1 = 0.0
        x2 = 0.0
        for j in range(k):
            x0 += lam[p, j] * vsets[p, j, 0]
            x1 += lam[p, j] * vsets[p, j, 1]
            x2 += lam[p, j] * vsets[p, j, 2]
        v = _interp(x0, x1, x2, n1, o1, t1, n2, o2, t2, alpha, kind, eta, cap, tau, g)
        gp = np.inf
        it = 0
        for _ in range(max_iter):
            s = 0
            smin = np.inf
            amax = -np.inf
            a = 0
            for j in range(k):
                dd = vsets[p, j, 0] * g[0] + vsets[p, j, 1] * g[1] + vsets[p, j, 2] * g[2]
                sd[j] = dd
                if dd < smin:
                    smin = dd
                    s = j
                if lam[p, j] > 0.0 and dd > amax:
                    amax = dd
                    a = j
            gp = x0 * g[0] + x1 * g[1] + x2 * g[2] - smin
            if gp <= gap_tol or v - gp > stop_above:
                break
            it += 1
            # Pairwise step: weight from the away vertex a to the FW vertex s, on a grid.
            dx = vsets[p, s, 0] - vsets[p, a, 0]
            dy = vsets[p, s, 1] - vsets[p, a, 1]
            dz = vsets[p, s, 2] - vsets[p, a, 2]
            gmax = lam[p, a]
            bv = np.inf
            bgam = 0.0
            for q in range(ng):
                gam = gmax * grid[q]
                vq = _interp(x0 + gam * dx, x1 + gam * dy, x2 + gam * dz, n1, o1, t1, n2, o2,
                             t2, alpha, kind, eta, cap, tau, gb)
                if vq < bv:
                    bv = vq
                    bgam = gam
                    g0, g1, g2 = gb[0], gb[1], gb[2]
            if bv < v:
                lam[p, s] += bgam
                lam[p, a] -= bgam
            else:  # the classic step towards the FW vertex
                dx = vsets[p, s, 0] - x0
                dy = vsets[p, s, 1] - x1
                dz = vsets[p, s, 2] - x2
                bv = np.inf
                for q in range(ng):
                    gam = grid[q]
                    vq = _interp(x0 + gam * dx, x1 + gam * dy, x2 + gam * dz, n1, o1, t1, n2,
                                 o2, t2, alpha, kind, eta, cap, tau, gb)
                    if vq < bv:
                        bv = vq
                        bgam = gam
                        g0, g1, g2 = gb[0], gb[1], gb[2]
                if not bv < v:
                    break
                for j in range(k):
                    lam[p, j] *= 1.0 - bgam
                lam[p, s] += bgam
            tot = 0.0
            for j in range(k):
                lam[p, j] = max(lam[p, j], 0.0)
                tot += lam[p, j]
            x0 = 0.0
            x1 = 0.0
            x2 = 0.0
            for j in range(k):
                lam[p, j] /= tot
                x0 += lam[p, j] * vsets[p, j, 0]
                x1 += lam[p, j] * vsets[p, j, 1]
                x2 += lam[p, j] * vsets[p, j, 2]
            v = bv
            g[0], g[1], g[2] = g0, g1, g2
        x[p, 0] = x0
        x[p, 1] = x1
        x[p, 2] = x2
        val[p] = v
        grad[p, 0] = g[0]
        grad[p, 1] = g[1]
        grad[p, 2] = g[2]
        gap[p] = gp
        iters[p] = it
        val_exact[p] = _interp(x0, x1, x2, n1, o1, t1, n2, o2, t2, alpha, kind, eta, cap, 0.0, gb)


# ---------------------------------------------------------------------------- indexed GJK

@njit(cache=True)
def gjk_indexed(va, ta, pa_idx, na, swept, vb, tb, pb_idx, nb, rel_tol, max_iter, dist, pa, pb,
                normal, iters, simplex_a, weights, inter):  # pragma: no cover - compiled
    """`gjk_batch` on vertex sets read in place: A is va[ta[m], pa_idx[m], :na[pa_idx[m]]]
    (with ``swept`` also va[ta[m] + 1, ...]: the swept hull, whose vertex i at the second pose
    is numbered K + i, K = va.shape[2]), B is vb[tb[m], pb_idx[m], :nb[pb_idx[m]]]. Same
    iteration and results as `gjk_batch` on the gathered (padded) sets, without gathering
    them, and with supports over the real vertices only."""
    m = ta.shape[0]
    K = va.shape[2]
    w = np.zeros((4, 3))
    ia = np.zeros(4, dtype=np.int64)
    ib = np.zeros(4, dtype=np.int64)
    lam = np.zeros(4)
    lam_g = np.zeros(4)
    valid = np.zeros(4, dtype=np.bool_)
    v = np.zeros(3)
    D = np.zeros((4, 4))
    nw = np.zeros((4, 3))
    nia = np.zeros(4, dtype=np.int64)
    nib = np.zeros(4, dtype=np.int64)
    nl = np.zeros(4)
    for p in range(m):
        t0 = ta[p]
        pp = pa_idx[p]
        nva = na[pp]
        tq = tb[p]
        pq = pb_idx[p]
        nvb = nb[pq]
        for j in range(4):
            ia[j] = 0
            ib[j] = 0
            lam[j] = 0.0
        lam[1] = 1.0
        for c in range(3):
            w[1, c] = va[t0, pp, 0, c] - vb[tq, pq, 0, c]
            v[c] = w[1, c]
        it = 0
        touching = False
        for _ in range(max_iter):
            it += 1
            sa = 0
            best = np.inf
            for h in range(2 if swept else 1):
                for i in range(nva):
                    d = (va[t0 + h, pp, i, 0] * v[0] + va[t0 + h, pp, i, 1] * v[1]
                         + va[t0 + h, pp, i, 2] * v[2])
                    if d < best:
                        best = d
                        sa = i + h * K
            sb = 0
            best = -np.inf
            for i in range(nvb):
                d = vb[tq, pq, i, 0] * v[0] + vb[tq, pq, i, 1] * v[1] + vb[tq, pq, i, 2] * v[2]
                if d > best:
                    best = d
                    sb = i
            ha = sa // K
            ka = sa - ha * K
            wn0 = va[t0 + ha, pp, ka, 0] - vb[tq, pq, sb, 0]
            wn1 = va[t0 + ha, pp, ka, 1] - vb[tq, pq, sb, 1]
            wn2 = va[t0 + ha, pp, ka, 2] - vb[tq, pq, sb, 2]
            vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
            gap = vv - (v[0] * wn0 + v[1] * wn1 + v[2] * wn2)
            if vv <= 1e-24:
                touching = True
                break
            dup = False
            for j in range(4):
                if lam[j] > 0.0 and ia[j] == sa and ib[j] == sb:
                    dup = True
            if gap <= rel_tol * vv or dup:
                break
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
            v[0] = 0.0
            v[1] = 0.0
            v[2] = 0.0
            for j in range(4):
                for c in range(3):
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
            if used == 4:
                touching = True
                for j in range(4):
                    ia[j] = nia[j]
                    ib[j] = nib[j]
                    lam[j] = nl[j]
                break
            for j in range(4):
                for c in range(3):
                    w[j, c] = nw[j, c]
                ia[j] = nia[j]
                ib[j] = nib[j]
                lam[j] = nl[j]
        iters[p] = it
        inter[p] = touching
        a0 = 0.0
        a1 = 0.0
        a2 = 0.0
        b0 = 0.0
        b1 = 0.0
        b2 = 0.0
        for j in range(4):
            simplex_a[p, j] = ia[j]
            weights[p, j] = lam[j]
            ha = ia[j] // K
            ka = ia[j] - ha * K
            a0 += lam[j] * va[t0 + ha, pp, ka, 0]
            a1 += lam[j] * va[t0 + ha, pp, ka, 1]
            a2 += lam[j] * va[t0 + ha, pp, ka, 2]
            b0 += lam[j] * vb[tq, pq, ib[j], 0]
            b1 += lam[j] * vb[tq, pq, ib[j], 1]
            b2 += lam[j] * vb[tq, pq, ib[j], 2]
        pa[p, 0] = a0
        pa[p, 1] = a1
        pa[p, 2] = a2
        pb[p, 0] = b0
        pb[p, 1] = b1
        pb[p, 2] = b2
        dx = a0 - b0
        dy = a1 - b1
        dz = a2 - b2
        dd = np.sqrt(dx * dx + dy * dy + dz * dz)
        if touching or dd == 0.0:
            dist[p] = 0.0
            normal[p, 0] = 0.0
            normal[p, 1] = 0.0
            normal[p, 2] = 0.0
        else:
            dist[p] = dd
            normal[p, 0] = dx / dd
            normal[p, 1] = dy / dd
            normal[p, 2] = dz / dd
