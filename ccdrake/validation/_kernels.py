"""Compiled kernels of the certified sweep (`ccdrake.validation.certified`): the robot's point
Jacobians at a state, first-order motion rates along path segments, verified separations along
Drake's witness normals, and the reach of a motion bound (a piecewise quadratic in the joint
travel) against a clearance budget. Plain loops, compiled by numba (`ccdrake._jit`: cached per machine by source hash).
"""

from __future__ import annotations

import math

import numpy as np
from ccdrake._jit import njit

# Obstacle shape codes for `support`.
BOX, SPHERE, CYLINDER, CONVEX = 0, 1, 2, 3


@njit(cache=True)
def state_kinematics(X, frame_body, X_BF, axis, rev, pts, pt_body, rpts, rpt_body, rpt_group,
                     anc, G):
    """At body poses X (B, 4, 4): the coordinates' world axes a (n, 3) and axis points o (n, 3)
    (coordinate j's axis is ``axis[j]`` in the frame ``X_BF[j]`` fixed on body
    ``frame_body[j]``), the bounding points ``rpts`` (each geometry's box corners) in world
    Rw, and per group their largest distance from each revolute axis, r (G, n) (joint
    levers). ``pts`` and ``pt_body`` are unused here (the shape points are placed per pair)."""
    n = rev.shape[0]
    a = np.empty((n, 3))
    o = np.empty((n, 3))
    for j in range(n):
        F = X[frame_body[j]] @ X_BF[j]
        for i in range(3):
            a[j, i] = F[i, 0] * axis[j, 0] + F[i, 1] * axis[j, 1] + F[i, 2] * axis[j, 2]
            o[j, i] = F[i, 3]
    Rw = _placed(X, rpts, rpt_body)
    r = np.zeros((G, n))
    for p in range(Rw.shape[0]):
        g = rpt_group[p]
        for j in range(n):
            if anc[g, j] and rev[j]:
                dx, dy, dz = Rw[p, 0] - o[j, 0], Rw[p, 1] - o[j, 1], Rw[p, 2] - o[j, 2]
                cx = a[j, 1] * dz - a[j, 2] * dy
                cy = a[j, 2] * dx - a[j, 0] * dz
                cz = a[j, 0] * dy - a[j, 1] * dx
                r[g, j] = max(r[g, j], math.sqrt(cx * cx + cy * cy + cz * cz))
    return a, o, Rw, r


@njit(cache=True)
def _placed(X, pts, body):
    P = pts.shape[0]
    out = np.empty((P, 3))
    for p in range(P):
        Xb = X[body[p]]
        for i in range(3):
            out[p, i] = Xb[i, 0] * pts[p, 0] + Xb[i, 1] * pts[p, 1] + Xb[i, 2] * pts[p, 2] + Xb[i, 3]
    return out


@njit(cache=True)
def _twist(a, o, rev, mask, d):
    """The rigid velocity field ``v(x) = omega x x + v0`` of the joint direction d (n,) over
    the coordinates in mask: a revolute column is ``a x (x - o)``, a prismatic one ``a``."""
    om = np.zeros(3)
    v0 = np.zeros(3)
    for j in range(rev.shape[0]):
        if not mask[j] or d[j] == 0.0:
            continue
        if rev[j]:
            om[0] += d[j] * a[j, 0]
            om[1] += d[j] * a[j, 1]
            om[2] += d[j] * a[j, 2]
            v0[0] -= d[j] * (a[j, 1] * o[j, 2] - a[j, 2] * o[j, 1])
            v0[1] -= d[j] * (a[j, 2] * o[j, 0] - a[j, 0] * o[j, 2])
            v0[2] -= d[j] * (a[j, 0] * o[j, 1] - a[j, 1] * o[j, 0])
        else:
            v0[0] += d[j] * a[j, 0]
            v0[1] += d[j] * a[j, 1]
            v0[2] += d[j] * a[j, 2]
    return om, v0


@njit(cache=True)
def group_rates(Pw, a, o, rev, D, g_start, g_end, groups, masks):
    """(E, S): per entry e the largest speed of group groups[e]'s points due to the coordinates
    in masks[e] alone, ``max_p |v(p)|``, for each joint direction D[s] (S, n), at the state of
    (a, o, Pw): the exact first-order rate there (relative to the frame the other coordinates
    move rigidly; the speed is convex in p, so the hull's vertices give its maximum)."""
    E, S = groups.shape[0], D.shape[0]
    out = np.zeros((E, S))
    for e in range(E):
        g = groups[e]
        for s in range(S):
            om, v0 = _twist(a, o, rev, masks[e], D[s])
            best = 0.0
            for p in range(g_start[g], g_end[g]):
                vx = om[1] * Pw[p, 2] - om[2] * Pw[p, 1] + v0[0]
                vy = om[2] * Pw[p, 0] - om[0] * Pw[p, 2] + v0[1]
                vz = om[0] * Pw[p, 1] - om[1] * Pw[p, 0] + v0[2]
                best = max(best, vx * vx + vy * vy + vz * vz)
            out[e, s] = math.sqrt(best)
    return out


@njit(cache=True)
def support(kind, X, par, vs, ve, verts, n):
    """max over an obstacle geometry of n . x: Box (par = half sizes), Sphere (par[0] = radius),
    Cylinder (par = radius, half length; axis z), Convex (vertices verts[vs:ve], geometry frame);
    X (4, 4) the geometry's world pose."""
    nl0 = X[0, 0] * n[0] + X[1, 0] * n[1] + X[2, 0] * n[2]
    nl1 = X[0, 1] * n[0] + X[1, 1] * n[1] + X[2, 1] * n[2]
    nl2 = X[0, 2] * n[0] + X[1, 2] * n[1] + X[2, 2] * n[2]
    h = X[0, 3] * n[0] + X[1, 3] * n[1] + X[2, 3] * n[2]
    if kind == BOX:
        return h + abs(nl0) * par[0] + abs(nl1) * par[1] + abs(nl2) * par[2]
    if kind == SPHERE:
        return h + par[0] * math.sqrt(nl0 * nl0 + nl1 * nl1 + nl2 * nl2)
    if kind == CYLINDER:
        return h + par[1] * abs(nl2) + par[0] * math.sqrt(nl0 * nl0 + nl1 * nl1)
    best = -np.inf
    for k in range(vs, ve):
        v = verts[k, 0] * nl0 + verts[k, 1] * nl1 + verts[k, 2] * nl2
        best = max(best, v)
    return h + best


@njit(cache=True)
def pair_certificates(X, pts, pt_body, a, o, rev, anc, geo_start, geo_end, geo_group, ga, gb,
                      normals, ob_idx, ob_kind, ob_X, ob_par, ob_vs, ob_ve, ob_verts, D):
    """For reported pairs k (robot geometry ga[k] against robot geometry gb[k] >= 0, or against
    obstacle geometry ob_idx[k] when gb[k] < 0), with unit normals[k] pointing from the other
    geometry to ga[k]:

    sep (K,): ``min_{x in A} n.x - max_{y in B} n.y``, a lower bound on the distance whatever
        the normal (the separation of the two sets along n; exact when n is the optimal one);
    rate (K, S): for obstacle pairs, the largest normal speed ``max_{x in A} |n . v(x)|`` of
        A's points for the joint directions D (S, n) (zero rows for robot pairs);
    slope (K, S): the normal speed ``n . v(x*)`` of A's supporting point x* (argmin n . x, the
        witness of a vertex contact), minus that of B's (argmax n . y) for robot pairs: the
        separation's derivative along each direction.
    The robot's shape points ``pts`` (body frames) are placed at the body poses X.
    """
    K, S = ga.shape[0], D.shape[0]
    sep = np.empty(K)
    rate = np.zeros((K, S))
    slope = np.zeros((K, S))
    nmax = 0
    for g in range(geo_start.shape[0]):
        nmax = max(nmax, geo_end[g] - geo_start[g])
    Pw = np.empty((nmax, 3))
    for k in range(K):
        nx, ny, nz = normals[k, 0], normals[k, 1], normals[k, 2]
        lo = np.inf
        g0 = ga[k]
        m = geo_end[g0] - geo_start[g0]
        istar = 0
        for i in range(m):
            p = geo_start[g0] + i
            Xb = X[pt_body[p]]
            for c in range(3):
                Pw[i, c] = Xb[c, 0] * pts[p, 0] + Xb[c, 1] * pts[p, 1] + Xb[c, 2] * pts[p, 2] + Xb[c, 3]
            v = Pw[i, 0] * nx + Pw[i, 1] * ny + Pw[i, 2] * nz
            if v < lo:
                lo, istar = v, i
        if gb[k] >= 0:
            hi = -np.inf
            yb = np.zeros(3)
            for p in range(geo_start[gb[k]], geo_end[gb[k]]):
                Xb = X[pt_body[p]]
                y0 = Xb[0, 0] * pts[p, 0] + Xb[0, 1] * pts[p, 1] + Xb[0, 2] * pts[p, 2] + Xb[0, 3]
                y1 = Xb[1, 0] * pts[p, 0] + Xb[1, 1] * pts[p, 1] + Xb[1, 2] * pts[p, 2] + Xb[1, 3]
                y2 = Xb[2, 0] * pts[p, 0] + Xb[2, 1] * pts[p, 1] + Xb[2, 2] * pts[p, 2] + Xb[2, 3]
                v = y0 * nx + y1 * ny + y2 * nz
                if v > hi:
                    hi = v
                    yb[0], yb[1], yb[2] = y0, y1, y2
            sep[k] = lo - hi
            for s in range(S):
                oa, va = _twist(a, o, rev, anc[geo_group[ga[k]]], D[s])
                ob, vb = _twist(a, o, rev, anc[geo_group[gb[k]]], D[s])
                d = 0.0
                for c in range(3):
                    c1, c2 = (c + 1) % 3, (c + 2) % 3
                    wa = oa[c1] * Pw[istar, c2] - oa[c2] * Pw[istar, c1] + va[c]
                    wb = ob[c1] * yb[c2] - ob[c2] * yb[c1] + vb[c]
                    d += normals[k, c] * (wa - wb)
                slope[k, s] = d
            continue
        i = ob_idx[k]
        sep[k] = lo - support(ob_kind[i], ob_X[i], ob_par[i], ob_vs[i], ob_ve[i], ob_verts,
                              normals[k])
        g = geo_group[ga[k]]
        for s in range(S):
            om, v0 = _twist(a, o, rev, anc[g], D[s])
            # n . (om x x + v0) = x . (n x om) + n . v0
            mx = ny * om[2] - nz * om[1]
            my = nz * om[0] - nx * om[2]
            mz = nx * om[1] - ny * om[0]
            c = nx * v0[0] + ny * v0[1] + nz * v0[2]
            best = 0.0
            for i in range(m):
                best = max(best, abs(Pw[i, 0] * mx + Pw[i, 1] * my + Pw[i, 2] * mz + c))
            rate[k, s] = best
            slope[k, s] = Pw[istar, 0] * mx + Pw[istar, 1] * my + Pw[istar, 2] * mz + c
    return sep, rate, slope


@njit(cache=True)
def sup_radii(r, W, rev, order, down, anc, Rglob):
    """(G, n): bounds on the distance of a group's points from each revolute axis over every
    configuration within joint travel W (n,) of the state where the distances are r (G, n):
    ``C_j = r_j + sum_{k below j} W_k C_k`` (C_k = 1 for a prismatic k), capped at the
    configuration-independent chain bound Rglob. ``order``: coordinates deepest first."""
    G, n = r.shape
    C = np.zeros((G, n))
    for g in range(G):
        for jj in range(n):
            j = order[jj]
            if not anc[g, j]:
                continue
            if not rev[j]:
                C[g, j] = 1.0
                continue
            s = r[g, j]
            for k in range(n):
                if down[j, k] and anc[g, k]:
                    s += W[k] * C[g, k]
            C[g, j] = min(s, Rglob[g, j])
    return C


@njit(cache=True)
def second_order(C, rev, down, anc, masks, diag):
    """(E, n, n) symmetric matrices H of the second-order terms ``1/2 W^T H W`` of motion bounds,
    one per row of masks (E, n) (the coordinates that count), for the group's sup radii C[g]:
    ``H_jk`` bounds ``|d2 x / dq_j dq_k|`` over a group's points, the deeper coordinate's radius
    for two revolute ones, 1 for a prismatic one below a revolute one, 0 otherwise; the diagonal
    (``diag``: Taylor bounds) is the radius of a revolute coordinate."""
    E, n = masks.shape
    H = np.zeros((E, n, n))
    for e in range(E):
        for j in range(n):
            if not masks[e, j]:
                continue
            if diag and rev[j]:
                H[e, j, j] = C[e, j]
            for k in range(n):
                if k == j or not masks[e, k] or not down[j, k]:
                    continue
                if rev[j]:
                    v = C[e, k] if rev[k] else 1.0
                    H[e, j, k] = v
                    H[e, k, j] = v
    return H


@njit(cache=True)
def reach(u0, u_lim, rate, Hin, Hout, s_lo, s_hi, w, beta):
    """How far from u0 towards u_lim (either direction) each motion bound stays within budget.

    Entry e's bound on the path length of any of its points from u0 to u is
    ``L_e(u) = sum_s l_s rate[e, s] + 1/2 dW^T H dW``, with l_s the part of segment s covered,
    dW (n,) the joint travel (rates w (T-1, n) per unit of u), H = Hin[e] while every segment
    covered lies in [s_lo, s_hi] and Hout[e] beyond. Returns u_e (E,): the furthest u with
    L_e <= beta[e] (u0 when beta[e] < 0), and L_e(u_lim) (E,).
    """
    E, n = rate.shape[0], w.shape[1]
    T1 = w.shape[0]
    out = np.empty(E)
    Lend = np.empty(E)
    fwd = u_lim >= u0
    dW = np.empty(n)
    for e in range(E):
        F = 0.0
        for j in range(n):
            dW[j] = 0.0
        u = u0
        found = beta[e] < 0.0
        out[e] = u0
        outside = False
        while True:
            if fwd:
                if u >= u_lim:
                    break
                s = min(math.floor(u), T1 - 1)
                end = min(float(s + 1), u_lim)
            else:
                if u <= u_lim:
                    break
                s = min(math.ceil(u) - 1, T1 - 1)
                s = max(s, 0)
                end = max(float(s), u_lim)
            tmax = abs(end - u)
            if s < s_lo or s > s_hi:
                outside = True
            H = Hout[e] if outside else Hin[e]
            # L(t) = A t^2 + B t + C0 on this piece (t = |u - piece start|)
            A = 0.0
            Bq = 0.0
            C0 = 0.0
            for j in range(n):
                hw = 0.0
                hd = 0.0
                for k in range(n):
                    hw += H[j, k] * w[s, k]
                    hd += H[j, k] * dW[k]
                A += 0.5 * w[s, j] * hw
                Bq += dW[j] * hw
                C0 += 0.5 * dW[j] * hd
            B = rate[e, s] + Bq
            C = F + C0
            if not found:
                if C > beta[e]:  # the bound jumped past the budget at this boundary
                    out[e] = u
                    found = True
                else:
                    Lt = (A * tmax + B) * tmax + C
                    if Lt > beta[e]:
                        c = C - beta[e]
                        if A > 1e-300:
                            disc = B * B - 4.0 * A * c
                            t = (-B + math.sqrt(max(disc, 0.0))) / (2.0 * A)
                        else:
                            t = -c / B if B > 0 else tmax
                        t = min(max(t * (1.0 - 1e-12), 0.0), tmax)
                        out[e] = u + t if fwd else u - t
                        found = True
            F += tmax * rate[e, s]
            for j in range(n):
                dW[j] += tmax * w[s, j]
            u = end
        if not found:
            out[e] = u_lim
        Lend[e] = F + 0.5 * _quad(Hout[e] if outside else Hin[e], dW)
    return out, Lend


@njit(cache=True)
def _quad(H, x):
    s = 0.0
    n = x.shape[0]
    for j in range(n):
        for k in range(n):
            s += x[j] * H[j, k] * x[k]
    return s


@njit(cache=True)
def build_state(u, X, ok, ga, gb, ob_idx, normals, dist,
                frame_body, X_BF, axis, rev, order, down, anc, Rglob, H_glob,
                pts, pt_body, rpts, rpt_body, rpt_group, geo_start, geo_end, geo_group,
                rg_start, rg_end,
                pairs, mask_a, mask_b, combo_group, combo_mask, pair_combo, Hcombo_glob,
                ob_kind, ob_X, ob_par, ob_vs, ob_ve, ob_verts,
                D, w, Wc, arcs, rates_arc, far, keep, window):
    """Everything the sweep needs of one checked state (see `certified.CertifiedSweep.check`).

    Entries: G groups (their pairs not reported: at least ``far``), Np self-collision group
    pairs (relative motion: the sum of both sides' motion by the coordinates that move one and
    not the other, ``pair_combo`` (Np, 2): index into the (group, mask) combinations, -1 for no
    motion), then one per reported obstacle pair (directional; not for arcs, where such pairs
    lower their group's budget). Returns budgets beta (E,), rates (E, T-1),
    second-order matrices Hin, Hout (E, n, n), the keys (robot geometry, obstacle geometry) of
    the directional entries, their normals and slopes (separation derivatives along the window's
    segments, see `pair_certificates`), the reported self pairs (geometries, separations,
    slopes), cumulative group rates (G, T), the window
    [s_lo, s_hi] and the coordinates' world axes and axis points (n, 3) at the state.
    """
    G, n = anc.shape
    Np = pairs.shape[0]
    T1 = D.shape[0]
    s_a = min(math.floor(u), T1 - 1)
    s_lo = max(0, s_a - window)
    s_hi = min(T1 - 1, s_a + window)
    Dw = D[s_lo:s_hi + 1].copy()
    a, o, Rw, r = state_kinematics(X, frame_body, X_BF, axis, rev, pts, pt_body, rpts,
                                   rpt_body, rpt_group, anc, G)
    K = ga.shape[0]
    sep, drate, dslope = pair_certificates(X, pts, pt_body, a, o, rev, anc, geo_start, geo_end,
                                   geo_group, ga, gb, normals, ob_idx, ob_kind, ob_X, ob_par,
                                   ob_vs, ob_ve, ob_verts, Dw)
    for k in range(K):
        if dist[k] <= 0.0 or normals[k, 0] != normals[k, 0]:
            sep[k] = -np.inf
    # Self pairs: the least verified separation (else far).
    cself = np.full(Np, far)
    beta_g = np.full(G, far)
    nkey = 0
    for k in range(K):
        if gb[k] >= 0:
            ia, ib = geo_group[ga[k]], geo_group[gb[k]]
            if ia > ib:
                ia, ib = ib, ia
            for i in range(Np):
                if pairs[i, 0] == ia and pairs[i, 1] == ib:
                    cself[i] = min(cself[i], sep[k])
        elif arcs:
            g = geo_group[ga[k]]
            beta_g[g] = min(beta_g[g], sep[k])
        else:
            nkey += 1
    E = G + Np + nkey
    beta = np.empty(E)
    rate = np.zeros((E, T1))
    Hin = np.zeros((E, n, n))
    Hout = np.zeros((E, n, n))
    key_geo = np.empty(nkey, np.int64)
    key_ob = np.empty(nkey, np.int64)
    key_n = np.empty((nkey, 3))
    key_slope = np.zeros((nkey, s_hi - s_lo + 1))
    nself = 0
    for k in range(K):
        if gb[k] >= 0:
            nself += 1
    self_geo = np.empty((nself, 2), np.int64)
    self_sep = np.empty(nself)
    self_slope = np.empty((nself, s_hi - s_lo + 1))
    i = 0
    for k in range(K):
        if gb[k] >= 0:
            self_geo[i, 0], self_geo[i, 1] = ga[k], gb[k]
            self_sep[i] = sep[k]
            self_slope[i] = dslope[k]
            i += 1
    for g in range(G):
        beta[g] = beta_g[g] - keep
    for i in range(Np):
        beta[G + i] = cself[i] - keep
    if arcs:
        for g in range(G):
            for s in range(T1):
                rate[g, s] = rates_arc[g, s]
    else:
        # Joint levers at the state (1 for a prismatic coordinate) and the exact rates nearby.
        r_eff = np.zeros((G, n))
        for g in range(G):
            for j in range(n):
                if anc[g, j]:
                    r_eff[g, j] = r[g, j] if rev[j] else 1.0
        lever = np.zeros((G, T1))
        for g in range(G):
            for t in range(T1):
                v = 0.0
                for j in range(n):
                    v += r_eff[g, j] * w[t, j]
                lever[g, t] = v
        gid = np.arange(G)
        exact = group_rates(Rw, a, o, rev, Dw, rg_start, rg_end, gid, anc)
        for g in range(G):
            for s in range(T1):
                rate[g, s] = lever[g, s]
            for s in range(s_lo, s_hi + 1):
                rate[g, s] = exact[g, s - s_lo]
        Ec = combo_group.shape[0]
        cexact = group_rates(Rw, a, o, rev, Dw, rg_start, rg_end, combo_group, combo_mask)
        crate = np.zeros((Ec, T1))
        for c in range(Ec):
            g = combo_group[c]
            for s in range(T1):
                v = 0.0
                for j in range(n):
                    if combo_mask[c, j]:
                        v += w[s, j] * r_eff[g, j]
                crate[c, s] = v
            for s in range(s_lo, s_hi + 1):
                crate[c, s] = cexact[c, s - s_lo]
        for i in range(Np):
            for side in range(2):
                c = pair_combo[i, side]
                if c >= 0:
                    for s in range(T1):
                        rate[G + i, s] += crate[c, s]
        # Second order: radii grown by the travel to the window's ends, and global bounds.
        i0 = min(math.floor(u), T1 - 1)
        Wwin = np.empty(n)
        for j in range(n):
            t0 = Wc[i0, j] + (u - i0) * w[i0, j]
            Wwin[j] = max(abs(Wc[s_hi + 1, j] - t0), abs(t0 - Wc[s_lo, j]))
        Cl = sup_radii(r, Wwin, rev, order, down, anc, Rglob)
        Hg = second_order(Cl, rev, down, anc, anc, True)
        Cc = np.empty((Ec, n))
        for c in range(Ec):
            Cc[c] = Cl[combo_group[c]]
        Hc = second_order(Cc, rev, down, anc, combo_mask, True)
        for g in range(G):
            _copy_add(Hin[g], Hg[g])
            _copy_add(Hout[g], H_glob[g])
        for i in range(Np):
            for side in range(2):
                c = pair_combo[i, side]
                if c >= 0:
                    _copy_add(Hin[G + i], Hc[c])
                    _copy_add(Hout[G + i], Hcombo_glob[c])
        e = G + Np
        for k in range(K):
            if gb[k] >= 0:
                continue
            g = geo_group[ga[k]]
            key_geo[e - G - Np] = ga[k]
            key_ob[e - G - Np] = ob_idx[k]
            key_n[e - G - Np] = normals[k]
            key_slope[e - G - Np] = dslope[k]
            beta[e] = sep[k] - keep
            for s in range(T1):
                rate[e, s] = lever[g, s]
            for s in range(s_lo, s_hi + 1):
                rate[e, s] = drate[k, s - s_lo]
            _copy_add(Hin[e], Hg[g])
            _copy_add(Hout[e], H_glob[g])
            e += 1
    if not ok:
        for e in range(E):
            beta[e] = -1.0
    cum = np.zeros((G, T1 + 1))
    for g in range(G):
        for s in range(T1):
            cum[g, s + 1] = cum[g, s] + rate[g, s]
    return (beta, rate, Hin, Hout, key_geo, key_ob, key_n, key_slope, self_geo, self_sep,
            self_slope, cum, s_lo, s_hi, a, o)


@njit(cache=True)
def _copy_add(dst, src):
    """dst += src for (n, n) arrays (dst starts at zero where it is a copy)."""
    for j in range(dst.shape[0]):
        for k in range(dst.shape[1]):
            dst[j, k] += src[j, k]


@njit(cache=True)
def cover(G, Np, ra, rb, ka_geo, ka_ob, kb_geo, kb_ob, geo_group):
    """Whether the reaches from both ends of a span cover it for every constraint: per entry
    the end a reaches ra (forward) and b reaches rb (backward); a pair key reported at one end
    only is covered at the other by its group's entry. Returns (covered, lo, hi) with the
    widest gap [lo, hi] when not."""
    best = 0.0
    lo = hi = 0.0
    for e in range(G + Np):
        if rb[e] - ra[e] > best:
            best, lo, hi = rb[e] - ra[e], ra[e], rb[e]
    Ka, Kb = ka_geo.shape[0], kb_geo.shape[0]
    for i in range(Ka):
        x = ra[G + Np + i]
        y = rb[geo_group[ka_geo[i]]]
        for k in range(Kb):
            if kb_geo[k] == ka_geo[i] and kb_ob[k] == ka_ob[i]:
                y = rb[G + Np + k]
                break
        if y - x > best:
            best, lo, hi = y - x, x, y
    for k in range(Kb):
        found = False
        for i in range(Ka):
            if kb_geo[k] == ka_geo[i] and kb_ob[k] == ka_ob[i]:
                found = True
                break
        if found:
            continue
        x = ra[geo_group[kb_geo[k]]]
        y = rb[G + Np + k]
        if y - x > best:
            best, lo, hi = y - x, x, y
    return best <= 0.0, lo, hi


@njit(cache=True)
def arc_config(P, u):
    """The car's configuration at path parameter u along the arcs between waypoints P (T, 3),
    as `ccdrake.validation.arc_motion` computes it (one u; for the certified checks)."""
    T = P.shape[0]
    i = min(math.floor(u), T - 2)
    lam = min(max(u - i, 0.0), 1.0)
    x0, y0, th0 = P[i, 0], P[i, 1], P[i, 2]
    dth = (P[i + 1, 2] - th0 + math.pi) % (2 * math.pi) - math.pi
    phi = th0 + 0.5 * dth
    ux, uy = math.cos(phi), math.sin(phi)
    nx, ny = -math.sin(phi), math.cos(phi)
    dx, dy = P[i + 1, 0] - x0, P[i + 1, 1] - y0
    lon = dx * ux + dy * uy
    lat = dx * nx + dy * ny
    ex, ey = x0 + lon * ux, y0 + lon * uy
    out = np.empty(3)
    out[2] = th0 + lam * dth
    if abs(dth) < 1e-9:
        out[0] = x0 + lam * (ex - x0)
        out[1] = y0 + lam * (ey - y0)
    else:
        c, s = math.cos(dth), math.sin(dth)
        rx, ry = ex - (c * x0 - s * y0), ey - (s * x0 + c * y0)
        a11, a12, a21, a22 = 1 - c, s, -s, 1 - c
        det = a11 * a22 - a12 * a21
        cx = (a22 * rx - a12 * ry) / det
        cy = (-a21 * rx + a11 * ry) / det
        px, py = x0 - cx, y0 - cy
        ca, sa = math.cos(lam * dth), math.sin(lam * dth)
        out[0] = cx + ca * px - sa * py
        out[1] = cy + sa * px + ca * py
    out[0] += lam * lat * nx
    out[1] += lam * lat * ny
    return out


@njit(cache=True)
def predict_dip(L, ka, sep_a, slope_a, kb, sep_b, slope_b):
    """The least value and where (fraction of the span) of the cubics through the separations
    and slopes of the pairs reported at both ends of a span of length L: ka (Ka, 2) keys and
    sep_a (Ka,) / slope_a (Ka,) (slope along the span, per unit u) at its start, kb, sep_b,
    slope_b at its end. Only dips below both ends count: (inf, 0) without one."""
    best, where = np.inf, 0.0
    for i in range(ka.shape[0]):
        for j in range(kb.shape[0]):
            if ka[i, 0] != kb[j, 0] or ka[i, 1] != kb[j, 1]:
                continue
            ca, ma, cb, mb = sep_a[i], slope_a[i], sep_b[j], slope_b[j]
            lo = min(ca, cb)
            for k in range(1, 32):
                t = k / 32.0
                c = ((2 * t**3 - 3 * t**2 + 1) * ca + (t**3 - 2 * t**2 + t) * L * ma
                     + (-2 * t**3 + 3 * t**2) * cb + (t**3 - t**2) * L * mb)
                if c < lo and c < best:
                    best, where = c, t
            break
    return best, where
