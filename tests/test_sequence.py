"""Condition 1, Algorithm 1 and the homotopy invariants (ccdrake.sequence)."""

from __future__ import annotations

import itertools
import json

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy import sparse
from scipy.optimize import linprog
from scipy.spatial.transform import Rotation

from ccdrake.errors import ProblemError, SettingsError
from ccdrake.geometry.intersect import intersection_graph
from ccdrake.sequence import (
    LeafSequence,
    homotopy_invariants,
    leaf_nerve,
    leaf_sequence,
    nerve_betti,
    normalize_edges,
    satisfies_condition1,
)
from problems import box, voxel_mesh

HYP = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])




def cube_at(center, half=0.5, name=""):
    c = np.asarray(center, float)
    return box(c - half, c + half, name=name)


def chain(n, start=(0.0, 0.0, 0.0), step=(0.9, 0.0, 0.0), name="c"):
    """n unit cubes along a line, neighbours overlapping by 0.1 m, non-neighbours apart."""
    s, d = np.asarray(start, float), np.asarray(step, float)
    return [cube_at(s + k * d, name=f"{name}{k}") for k in range(n)]


def brute_nerve(objects, leaf, env, edges, tol=1e-9):
    """Reference nerve of {L n E_i}: every subset of L's neighbours in env whose members pairwise
    intersect, tested by its own LP (no batching, no Helly shortcut; a subset is tried only when
    its faces are simplices, since a common point of a set is one of its subsets). Returns all
    simplices."""
    nb = {i for e in edges for i in e if leaf in e} - {leaf}
    S = sorted(nb & set(env))
    es = {tuple(sorted(e)) for e in edges}
    out = set()
    for r in range(1, len(S) + 1):
        for tau in itertools.combinations(S, r):
            if r > 1 and not all(frozenset(f) in out for f in itertools.combinations(tau, r - 1)):
                continue
            if all(p in es for p in itertools.combinations(tau, 2)) and common_depth(
                [objects[i] for i in (leaf, *tau)]
            ) >= -tol:
                out.add(frozenset(tau))
    return out


def common_depth(objs):
    """max s s.t. n.x + s <= b on every plane of every object (one LP, HiGHS)."""
    N = np.vstack([o.normals for o in objs])
    b = np.concatenate([o.offsets for o in objs])
    res = linprog([0, 0, 0, -1], A_ub=np.hstack([N, np.ones((len(N), 1))]), b_ub=b,
                  bounds=[(None, None)] * 4, method="highs")
    assert res.status == 0
    return -res.fun


def check_sequence(seq: LeafSequence, objects=None, tol=1e-9) -> None:
    """Every property a valid leaf-set sequence has (used on all scenes below).

    Under the paper's condition: pendant vertices, graph invariants kept. Under the nerve
    condition (objects given): each leaf's nerve (by `brute_nerve`) is a cone on its parent
    (or collapsible, "contractible"), and the union's Betti numbers (`nerve_betti`) are kept.
    """
    n = seq.n_objects
    order = seq.initial + [j for s in seq.leaf_sets for j in s]
    assert sorted(order) == list(range(n))  # a partition of V_tot
    assert all(s for s in seq.leaf_sets)  # no empty leaf set is recorded
    assert set(seq.parent) == {j for s in seq.leaf_sets for j in s}
    nbrs = {i: set() for i in range(n)}
    for i, j in seq.edges:
        nbrs[i].add(j)
        nbrs[j].add(i)
    paper = seq.leaf_condition == "paper"
    inv0 = homotopy_invariants(seq.initial, seq.edges)
    betti0 = None if objects is None else nerve_betti(objects, seq.initial, tol=tol,
                                                      edges=seq.edges)
    for k, s in enumerate(seq.leaf_sets):
        env = set(seq.environment(k))
        for j in s:
            assert seq.parent[j] in env and seq.parent[j] in nbrs[j]
            assert not (nbrs[j] & set(s))  # Condition 1.2
            if paper:
                assert nbrs[j] & env == {seq.parent[j]}
            else:
                cx = brute_nerve(objects, j, env, seq.edges, tol)
                maximal = [m for m in cx if not any(m < o for o in cx)]
                if seq.leaf_condition == "nerve" or len(nbrs[j] & env) == 1:
                    assert all(seq.parent[j] in m for m in maximal)  # a cone on the parent
        if paper:
            assert satisfies_condition1(s, env, list(seq.edges))
            # gluing preserves components and independent cycles
            assert homotopy_invariants(env | set(s), seq.edges) == inv0
        # the union keeps its components under either condition
        assert homotopy_invariants(env | set(s), seq.edges)[0] == inv0[0]
        if betti0 is not None:
            assert nerve_betti(objects, env | set(s), tol=tol, edges=seq.edges) == betti0
    if paper:
        assert seq.invariants() == [inv0] * (seq.n_leaf_sets + 1)
        assert homotopy_invariants(range(n), seq.edges) == inv0
    # Algorithm 1 stopped because no leaf was left: no object of V_init meets the rest of
    # V_init as Condition 1 asks (of a two-object component, one is always peeled)
    init = set(seq.initial)
    if paper:
        assert all(len(nbrs[i] & init) != 1 for i in init)
    else:
        for i in init:
            cx = brute_nerve(objects, i, init - {i}, seq.edges, tol)
            maximal = [m for m in cx if not any(m < o for o in cx)]
            assert not maximal or not frozenset.intersection(*maximal)


# ----------------------------------------------------------------------------- Fig. 2 cases
def fig2_scene():
    """Gray environment: a long bar (0) and a post (1) on it; green candidates above."""
    bar = box([0, 0, 0], [6, 1, 1], name="bar")
    post = box([4.5, 0, 1], [5.5, 1, 3], name="post")
    g_a = box([0.5, 0, 1], [1.5, 1, 2], name="green_a")  # sits on the bar only
    g_b = box([2.5, 0, 1], [3.5, 1, 2], name="green_b")  # sits on the bar only
    g_two = box([3.8, 0, 1], [4.6, 1, 2], name="green_two")  # bar and post (Fig. 2b)
    g_c = box([1.4, 0, 1], [2.6, 1, 2], name="green_c")  # touches green_a and green_b (Fig. 2c)
    return [bar, post, g_a, g_b, g_two, g_c]


def test_fig2_cases_with_real_boxes():
    objs = fig2_scene()
    edges = intersection_graph(objs)
    assert {tuple(e) for e in edges.tolist()} == {
        (0, 1),
        (0, 2),
        (0, 3),
        (0, 4),
        (1, 4),
        (0, 5),
        (2, 5),
        (3, 5),
    }
    env = [0, 1]
    assert satisfies_condition1([2, 3], env, edges)  # (a) a leaf set
    assert not satisfies_condition1([2, 4], env, edges)  # (b) green_two meets bar and post
    assert not satisfies_condition1([2, 3, 5], env, edges)  # (c) greens intersect each other
    assert satisfies_condition1([], env, edges)
    assert not satisfies_condition1([3], [1], edges)  # green_b meets no environment object
    with pytest.raises(ProblemError, match="must be disjoint"):
        satisfies_condition1([0, 2], env, edges)
    # bool adjacency and sparse adjacency give the same answers
    dense = np.zeros((6, 6), dtype=bool)
    dense[edges[:, 0], edges[:, 1]] = dense[edges[:, 1], edges[:, 0]] = True
    assert satisfies_condition1([2, 3], env, dense)
    assert not satisfies_condition1([2, 3, 5], env, sparse.csr_matrix(dense))


def test_fig2_scene_sequence():
    objs = fig2_scene()
    seq = leaf_sequence(objs, leaf_condition="paper")
    check_sequence(seq)
    # bar-post-green_two is a cycle of the graph; bar-green_a-green_c-green_b-bar another:
    # under the paper's condition both stay
    assert seq.initial == [0, 1, 2, 3, 4, 5]
    assert seq.leaf_sets == [] and seq.parent == {}
    # ... but neither is a hole: green_two, the bar and the post share the bar's top face at
    # x in [4.5, 4.6], and green_a, green_c and the bar share x in [1.4, 1.5] there. The union is
    # contractible, and under the nerve condition only the bar stays.
    assert nerve_betti(objs) == (1, 0, 0)
    nerve = leaf_sequence(objs)
    check_sequence(nerve, objs)
    assert nerve.leaf_condition == "nerve"
    assert nerve.initial == [0]
    assert nerve.leaf_sets == [[4, 5], [1, 2, 3]]
    # The post (peeled first) meets the bar (touching only, depth 0) and green_two (a 0.1 m
    # overlap, depth 0.05): both are apexes of its nerve (a full edge), and it grows from the
    # deeper overlap. green_c likewise grows from green_b (overlap 0.1 m) rather than the bar.
    assert nerve.parent == {4: 0, 5: 0, 1: 4, 2: 5, 3: 5}


# ---------------------------------------------------------------------- chains, stars, trees
@pytest.mark.parametrize("n", [2, 3, 6, 9])
def test_chain_is_sequenced_to_one_object(n):
    objs = chain(n)
    seq = leaf_sequence(objs)
    check_sequence(seq, objs)
    assert len(seq.initial) == 1
    middle = seq.initial[0]
    assert middle == n // 2  # both ends peeled per round; of a final pair the lower goes
    for j, p in seq.parent.items():
        assert abs(j - p) == 1 and abs(p - middle) < abs(j - middle)
    assert seq.n_leaf_sets == n // 2


def test_star_is_one_leaf_set_and_cap_splits_it():
    hub = cube_at([0, 0, 0], half=1.0, name="hub")
    arms = [
        cube_at(c, half=0.5, name=f"arm{k}")
        for k, c in enumerate(
            [(1.4, 0, 0), (-1.4, 0, 0), (0, 1.4, 0), (0, -1.4, 0), (0, 0, 1.4), (0, 0, -1.4)]
        )
    ]
    seq = leaf_sequence([hub, *arms])
    check_sequence(seq, [hub, *arms])
    assert seq.initial == [0]
    assert seq.leaf_sets == [[1, 2, 3, 4, 5, 6]]
    assert seq.parent == {j: 0 for j in range(1, 7)}
    capped = leaf_sequence([hub, *arms], max_leaf_set_size=4)
    check_sequence(capped, [hub, *arms])
    # first four (index order) peeled first, hence glued last
    assert capped.leaf_sets == [[5, 6], [1, 2, 3, 4]]
    assert capped.initial == [0]


def test_tree_of_boxes_parents():
    # trunk of 2 m bars along x (0-1-2-3), a branch of cubes along +y from 1 (4-5), one along -y
    # from 3 (6); bars are long so that the branch cubes miss the neighbouring bars by 0.4 m
    trunk = [box([1.9 * k - 1, -0.5, -0.5], [1.9 * k + 1, 0.5, 0.5]) for k in range(4)]
    objs = trunk + [cube_at((1.9, 0.9, 0)), cube_at((1.9, 1.8, 0)), cube_at((5.7, -0.9, 0))]
    edges = {tuple(e) for e in intersection_graph(objs).tolist()}
    assert edges == {(0, 1), (1, 2), (2, 3), (1, 4), (4, 5), (3, 6)}
    seq = leaf_sequence(objs)
    check_sequence(seq, objs)
    assert seq.initial == [2]
    assert seq.leaf_sets == [[1], [3, 4], [0, 5, 6]]
    assert seq.parent == {1: 2, 3: 2, 4: 1, 0: 1, 5: 4, 6: 3}


# ------------------------------------------------------------------------- rings and tails
def ring_scene(with_tail=True):
    """A square window frame (corner cubes and side bars, an 8-cycle) and a 3-cube tail off the
    corner at (4, 0); side bars are thin so that they miss each other by 0.15 m at the corners."""
    corners = [(0, 0), (4, 0), (4, 4), (0, 4)]
    objs = []
    for k, (x, y) in enumerate(corners):
        objs.append(cube_at((x, y, 0), name=f"ring{2 * k}"))
        (x1, y1) = corners[(k + 1) % 4]
        lo = np.minimum([x, y], [x1, y1]) + np.where(np.array([x, y]) != [x1, y1], 0.45, -0.3)
        hi = np.maximum([x, y], [x1, y1]) - np.where(np.array([x, y]) != [x1, y1], 0.45, -0.3)
        objs.append(box([*lo, -0.3], [*hi, 0.3], name=f"ring{2 * k + 1}"))
    if with_tail:
        objs += chain(3, start=(4.9, 0, 0), step=(0.9, 0, 0), name="tail")
    return objs


def test_ring_stays_in_initial_and_tail_is_sequenced():
    objs = ring_scene()
    seq = leaf_sequence(objs)
    check_sequence(seq, objs)
    assert seq.initial == list(range(8))  # the whole cycle is kept
    assert seq.leaf_sets == [[8], [9], [10]]  # the tail, glued outwards from the ring
    assert seq.parent == {8: 2, 9: 8, 10: 9}
    assert homotopy_invariants(seq.initial, seq.edges) == (1, 1)
    text = seq.summary()
    assert "initial environment keeps 8 of 11 objects" in text
    assert "1 independent cycle" in text
    assert "8 'tail0' <- 2 'ring2'" in text


# ------------------------------------------------------------------------ disconnected scenes
def test_disconnected_scene():
    lone = cube_at((20, 20, 20), name="lone")
    a = chain(4, start=(0, 0, 0))
    b = chain(3, start=(0, 10, 0), name="d")
    pair = chain(2, start=(0, -10, 0), name="p")
    objs = [lone, *a, *b, *pair]
    seq = leaf_sequence(objs)
    check_sequence(seq, objs)
    # one object per component; the isolated object can never be a leaf
    assert seq.initial == [0, 3, 6, 9]
    assert homotopy_invariants(seq.initial, seq.edges) == (4, 0)


def test_empty_and_single():
    for objs in ([], [UNIT_CUBE]):
        seq = leaf_sequence(objs)
        assert seq.initial == list(range(len(objs))) and seq.leaf_sets == []
        assert seq.environment(0) == seq.initial
    assert leaf_sequence(0, graph=[]).n_objects == 0


UNIT_CUBE = cube_at((0, 0, 0))


# ------------------------------------------------------------- literal Algorithm 1 reference
def literal_algorithm1(n, edges, cap=None):
    """Lines 3-16 transcribed with satisfies_condition1 (slow; the reference)."""
    V = list(range(n))
    removed = []
    while True:
        leaf = []
        for v in V:
            if cap is not None and len(leaf) >= cap:
                break
            cand = leaf + [v]
            env = [u for u in V if u not in cand]
            if satisfies_condition1(cand, env, edges):
                leaf.append(v)
        V = [u for u in V if u not in leaf]
        if not leaf:
            break
        removed.append(leaf)
        if not V:
            break
    return V, removed[::-1]


graphs = st.integers(1, 18).flatmap(
    lambda n: st.tuples(
        st.just(n),
        st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)), max_size=2 * n).map(
            lambda es: [e for e in es if e[0] != e[1]]
        ),
    )
)


@HYP
@given(g=graphs, cap=st.one_of(st.none(), st.integers(1, 4)))
def test_random_graphs_match_literal_algorithm_and_keep_homotopy(g, cap):
    n, edges = g
    seq = leaf_sequence(n, graph=edges, max_leaf_set_size=cap)
    check_sequence(seq)
    init, sets = literal_algorithm1(n, list(normalize_edges(edges, n).tolist()), cap)
    assert seq.initial == init
    assert seq.leaf_sets == sets
    if cap is not None:
        assert all(len(s) <= cap for s in seq.leaf_sets)
    # the cap changes the sets and which object of a tree stays, not the cycles' 2-core
    free = leaf_sequence(n, graph=edges)
    assert len(seq.initial) == len(free.initial)

    def core(s):
        init = set(s.initial)
        return {i for i in init if any((i in e) and set(e) <= init for e in s.edges)}

    assert core(seq) == core(free)


def random_boxes(seed, n, spread=3.5):
    rng = np.random.default_rng(seed)
    objs = []
    for _ in range(n):
        R = Rotation.random(random_state=int(rng.integers(2**31))).as_matrix()
        half = rng.uniform(0.2, 0.7, 3)
        objs.append(box(-half, half, R).transformed(np.eye(3), rng.uniform(0, spread, 3)))
    return objs


@HYP
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(2, 16))
def test_random_box_scenes_keep_homotopy(seed, n):
    """Both conditions keep the union's homotopy (Betti numbers of its nerve) at every gluing;
    the paper's also keeps the graph's cycles. The nerve condition never keeps more."""
    objs = random_boxes(seed, n)
    edges = intersection_graph(objs)
    paper = leaf_sequence(objs, leaf_condition="paper", graph=edges)
    check_sequence(paper, objs)
    seq = leaf_sequence(objs)
    check_sequence(seq, objs)
    assert [list(e) for e in seq.edges] == edges.tolist()
    assert len(seq.initial) <= len(paper.initial)
    # each component is a tree (-> exactly one object left) or keeps its cycles
    comps, cycles = homotopy_invariants(range(n), seq.edges)
    if cycles == 0:
        assert len(seq.initial) == len(paper.initial) == comps
        assert (seq.leaf_sets, seq.parent) == (paper.leaf_sets, paper.parent)


def literal_nerve_algorithm1(objects, edges, tol=1e-9):
    """Lines 3-16 transcribed with the nerve condition on `brute_nerve` (slow; the reference):
    a set is a leaf set when its members are pairwise disjoint and each one's nerve against the
    rest is a cone."""
    es = {tuple(e) for e in edges}
    V = list(range(len(objects)))
    removed = []
    memo = {}  # the nerve of u depends on its neighbours in env only

    def nerve(u, env):
        key = (u, frozenset(env) & {i for e in es for i in e if u in e})
        if key not in memo:
            memo[key] = brute_nerve(objects, u, env, edges, tol)
        return memo[key]

    while V:
        leaf = []
        for v in V:
            cand = leaf + [v]
            env = [u for u in V if u not in cand]
            if any(p in es for p in itertools.combinations(sorted(cand), 2)):
                continue
            ok = True
            for u in cand:
                cx = nerve(u, env)
                maximal = [m for m in cx if not any(m < o for o in cx)]
                ok = ok and bool(maximal) and bool(frozenset.intersection(*maximal))
            if ok:
                leaf.append(v)
        if not leaf:
            break
        V = [u for u in V if u not in leaf]
        removed.append(leaf)
    return V, removed[::-1]


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(3, 9))
def test_random_dense_box_scenes_match_literal_nerve_algorithm(seed, n):
    objs = random_boxes(seed, n, spread=1.5)  # dense: many triangles, common points
    edges = [tuple(e) for e in intersection_graph(objs).tolist()]
    seq = leaf_sequence(objs)
    check_sequence(seq, objs)
    init, sets = literal_nerve_algorithm1(objs, edges)
    assert seq.initial == init
    assert seq.leaf_sets == sets
    # the parent is an apex of greatest depth (equal depths within 1e-9 may go either way)
    for k, leaf_set in enumerate(seq.leaf_sets):
        env = seq.environment(k)
        for j in leaf_set:
            cx = brute_nerve(objs, j, env, edges)
            apex = frozenset.intersection(*[m for m in cx if not any(m < o for o in cx)])
            depth = {p: common_depth([objs[j], objs[p]]) for p in apex}
            assert depth[seq.parent[j]] >= max(depth.values()) - 1e-9


# ------------------------------------------------------------- nerve cases with known answers
def bar(lo, hi, name=""):
    return box(lo, hi, name=name)


def test_three_bars_sharing_a_corner_are_no_hole():
    """A frame corner: three bars along x, y, z share the cube at the origin. The graph is a
    triangle (the paper keeps all three); the union is contractible (one stays)."""
    objs = [
        bar([0, 0, 0], [3, 0.4, 0.4], "x"),  # thick
        bar([0, 0, 0], [0.2, 3, 0.2], "y"),  # thin
        bar([0, 0, 0], [0.4, 0.4, 3], "z"),  # thick
    ]
    paper = leaf_sequence(objs, leaf_condition="paper")
    assert paper.initial == [0, 1, 2] and paper.leaf_sets == []
    seq = leaf_sequence(objs)
    check_sequence(seq, objs)
    assert nerve_betti(objs) == (1, 0, 0)
    assert seq.initial == [2]
    assert seq.leaf_sets == [[1], [0]]
    # x meets y (overlap 0.2 x 0.4 x 0.2: depth 0.1) and z (0.4^3: depth 0.2): it grows from z
    assert seq.parent == {0: 2, 1: 2}
    assert leaf_nerve(objs, 0, [1, 2]) == [frozenset({1, 2})]


def test_triangle_frame_is_a_hole():
    """Three bars along the sides of a triangle overlap pairwise at its corners and share no
    point: the union has a loop and all three stay, under either condition."""
    corners = np.array([[0, 0], [4, 0], [2, 2 * np.sqrt(3)]])
    objs = []
    for k in range(3):
        a, b = corners[k], corners[(k + 1) % 3]
        d = (b - a) / np.linalg.norm(b - a)
        length = np.linalg.norm(b - a) + 0.6
        R = np.array([[d[0], -d[1], 0], [d[1], d[0], 0], [0, 0, 1]])
        piece = box([-length / 2, -0.15, -0.15], [length / 2, 0.15, 0.15])
        objs.append(piece.transformed(R, [*(a + b) / 2, 0.0]))
    assert intersection_graph(objs).tolist() == [[0, 1], [0, 2], [1, 2]]
    assert nerve_betti(objs) == (1, 1, 0)
    for cond in ("nerve", "contractible", "paper"):
        seq = leaf_sequence(objs, leaf_condition=cond)
        check_sequence(seq, objs)
        assert seq.initial == [0, 1, 2] and seq.leaf_sets == []
    assert leaf_nerve(objs, 0, [1, 2]) == [frozenset({1}), frozenset({2})]


def panel_wall(rows, cols, skip=(), overlap=0.1):
    """A wall of 1 x 1 panels (0.1 m thick), each reaching ``overlap / 2`` into its neighbours:
    at an interior joint four panels share an ``overlap``-square column."""
    h = overlap / 2
    return [
        bar([c - h, 0, r - h], [c + 1 + h, 0.1, r + 1 + h], f"p{r}{c}")
        for r in range(rows)
        for c in range(cols)
        if (r, c) not in skip
    ]


def test_wall_of_panels_overlapping_at_joints():
    """A 3 x 3 wall whose panels overlap at the joints: a plate, so one panel stays; with the
    middle panel missing, a window: a loop the nerve keeps in V_init."""
    wall = panel_wall(3, 3)
    assert nerve_betti(wall) == (1, 0, 0)
    paper = leaf_sequence(wall, leaf_condition="paper")
    check_sequence(paper, wall)
    assert len(paper.initial) == 9  # every panel lies on a triangle of the graph
    seq = leaf_sequence(wall)
    check_sequence(seq, wall)
    assert len(seq.initial) == 1
    window = panel_wall(3, 3, skip={(1, 1)})
    assert nerve_betti(window) == (1, 1, 0)
    seq = leaf_sequence(window)
    check_sequence(seq, window)
    assert nerve_betti(window, seq.initial) == (1, 1, 0)
    assert 4 <= len(seq.initial) < 8


def slab_box(open_top=False, t=0.1):
    """The six walls (0.1 m slabs, overlapping along the edges) of a closed 1 m box."""
    walls = [bar([0, 0, 0], [1, 1, t], "floor"), bar([0, 0, 0], [t, 1, 1], "west"),
             bar([1 - t, 0, 0], [1, 1, 1], "east"), bar([0, 0, 0], [1, t, 1], "south"),
             bar([0, 1 - t, 0], [1, 1, 1], "north")]
    return walls if open_top else [*walls, bar([0, 0, 1 - t], [1, 1, 1], "lid")]


def test_closed_box_is_a_void_and_the_open_box_a_cup():
    """A closed box of slabs encloses a void (b2 = 1): the lid's nerve is the 4-cycle of the
    walls, every slab's likewise, so all six stay. Without the lid: one stays."""
    closed = slab_box()
    assert nerve_betti(closed) == (1, 0, 1)
    seq = leaf_sequence(closed)
    check_sequence(seq, closed)
    assert seq.initial == list(range(6))
    assert sorted(map(sorted, leaf_nerve(closed, 5, range(5)))) == [
        [1, 3], [1, 4], [2, 3], [2, 4]]
    cup = slab_box(open_top=True)
    assert nerve_betti(cup) == (1, 0, 0)
    assert len(leaf_sequence(cup, leaf_condition="paper").initial) == 5
    seq = leaf_sequence(cup)
    check_sequence(seq, cup)
    assert len(seq.initial) == 1


def test_contractible_condition_accepts_a_path_nerve_the_cone_rule_refuses():
    """A plate L lying across four bars a-b-c-d, consecutive bars overlapping on L, so that the
    nerve of L is the path a-b-c-d: contractible, but a cone on no vertex."""
    L = bar([0, 0, 0], [4.4, 1, 0.2], "plate")
    bars = [bar([k - 0.05, 0, 0.2], [k + 1.25, 1, 0.5], f"b{k}") for k in range(4)]
    # consecutive bars overlap in x by 0.3 m, standing on the plate's top face (touching it);
    # bar k + 2 starts 0.7 m after bar k ends, so no three bars share a point
    objs = [L, *bars]
    nerve = leaf_nerve(objs, 0, [1, 2, 3, 4])
    assert sorted(map(sorted, nerve)) == [[1, 2], [2, 3], [3, 4]]
    # Cone rule: L is no leaf while the four bars are there; b0 is (its nerve: the edge
    # {L, b1}) and grows from b1 (depth 0.15; the plate only touches), b2 too (nerve b1-L-b3,
    # a cone on L); then b1 and b3 meet only L. L stays.
    cone = leaf_sequence(objs)
    check_sequence(cone, objs)
    assert cone.initial == [0]
    assert cone.leaf_sets == [[2, 4], [1, 3]]
    assert cone.parent == {1: 2, 3: 0, 2: 0, 4: 0}
    # Contractible rule: L goes first (all depths 0, touching: the lowest index is its parent),
    # then the bars are a chain.
    loose = leaf_sequence(objs, leaf_condition="contractible")
    check_sequence(loose, objs)
    assert loose.leaf_sets[-1] == [0] and loose.parent[0] == 1
    assert loose.initial == [3] and loose.leaf_sets == [[2], [1, 4], [0]]


def test_coacd_pieces_sharing_faces(tmp_path):
    """A cup (a floor and four walls, voxels of 5 cm) split by CoACD: the pieces share faces
    (within CoACD's micrometre gaps, hence tol 1e-4 as the planner's docs advise), each wall
    meets the floor and two walls at the corners. The paper's condition keeps every piece;
    the union is contractible and the nerve keeps one."""
    from ccdrake.geometry.decompose import DecompositionSettings, decompose_mesh

    grid = np.zeros((4, 4, 4), bool)
    grid[:, :, 0] = grid[0] = grid[-1] = grid[:, 0] = grid[:, -1] = True
    fast = DecompositionSettings(mcts_nodes=4, mcts_iterations=20, mcts_max_depth=2,
                                 resolution=500)
    pieces = decompose_mesh(voxel_mesh(grid, 0.05), fast, tmp_path, name="cup")
    assert len(pieces) >= 3
    tol = 1e-4
    edges = intersection_graph(pieces, tol=tol)
    assert nerve_betti(pieces, tol=tol, edges=edges) == (1, 0, 0)
    paper = leaf_sequence(pieces, tol=tol, graph=edges, leaf_condition="paper")
    check_sequence(paper, pieces, tol)
    assert len(paper.initial) == len(pieces)
    seq = leaf_sequence(pieces, tol=tol, graph=edges)
    check_sequence(seq, pieces, tol)
    assert len(seq.initial) == 1


# ------------------------------------------------------------------------ helpers and misuse
def test_graph_forms_agree_and_as_dict():
    objs = ring_scene()
    seq = leaf_sequence(objs)
    e = np.array(seq.edges)
    dense = np.zeros((11, 11), dtype=bool)
    dense[e[:, 0], e[:, 1]] = dense[e[:, 1], e[:, 0]] = True
    reversed_pairs = [(j, i) for i, j in seq.edges] * 2
    for g in (e, dense, sparse.csr_matrix(dense), reversed_pairs):
        other = leaf_sequence(objs, graph=g)
        assert (other.initial, other.leaf_sets, other.parent) == (
            seq.initial,
            seq.leaf_sets,
            seq.parent,
        )
    d = json.loads(json.dumps(seq.as_dict()))
    assert d["initial"] == seq.initial and d["leaf_sets"] == seq.leaf_sets
    assert {int(k): v for k, v in d["parent"].items()} == seq.parent
    assert d["names"][8] == "tail0"
    assert seq.environment(1) == list(range(9))
    assert seq.environment(seq.n_leaf_sets) == list(range(11))


def test_misuse_raises():
    with pytest.raises(ProblemError, match=r"shape \(E, 2\); got shape \(3,\)"):
        leaf_sequence(3, graph=[0, 1, 2])
    with pytest.raises(ProblemError, match=r"must lie in \[0, 3\); got range \[0, 5\]"):
        leaf_sequence(3, graph=[(0, 5)])
    with pytest.raises(ProblemError, match="self-loop at object 1"):
        leaf_sequence(3, graph=[(1, 1)])
    asym = np.zeros((3, 3), dtype=bool)
    asym[0, 1] = True
    with pytest.raises(ProblemError, match="symmetric"):
        leaf_sequence(3, graph=asym)
    with pytest.raises(ProblemError, match=r"shape \(3, 3\); got \(2, 2\)"):
        leaf_sequence(3, graph=np.zeros((2, 2), dtype=bool))
    with pytest.raises(ProblemError, match="must hold integers; got dtype float64"):
        leaf_sequence(3, graph=[(0.0, 1.5)])
    with pytest.raises(ProblemError, match="needs graph="):
        leaf_sequence(3)
    with pytest.raises(ProblemError, match="objects must be a sequence of ConvexObject"):
        leaf_sequence(None)
    with pytest.raises(ProblemError, match=r"objects\[0\] must be a ConvexObject"):
        leaf_sequence(["box"])
    with pytest.raises(SettingsError, match="max_leaf_set_size must be None or an int >= 1; got 0"):
        leaf_sequence(3, graph=[], max_leaf_set_size=0)
    with pytest.raises(SettingsError, match="tol must be a finite float"):
        leaf_sequence(chain(2), tol=-1.0)
    seq = leaf_sequence(3, graph=[(0, 1), (1, 2)])
    with pytest.raises(ProblemError, match=r"0 <= k <= 1; got 2"):
        seq.environment(2)
