"""Condition 1, Algorithm 1 and the homotopy invariants (ccdrake.sequence)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy import sparse
from scipy.spatial.transform import Rotation

from ccdrake.errors import ProblemError, SettingsError
from ccdrake.geometry.intersect import intersection_graph
from ccdrake.sequence import (
    LeafSequence,
    homotopy_invariants,
    leaf_sequence,
    normalize_edges,
    satisfies_condition1,
)
from problems import box

HYP = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])




def cube_at(center, half=0.5, name=""):
    c = np.asarray(center, float)
    return box(c - half, c + half, name=name)


def chain(n, start=(0.0, 0.0, 0.0), step=(0.9, 0.0, 0.0), name="c"):
    """n unit cubes along a line, neighbours overlapping by 0.1 m, non-neighbours apart."""
    s, d = np.asarray(start, float), np.asarray(step, float)
    return [cube_at(s + k * d, name=f"{name}{k}") for k in range(n)]


def check_sequence(seq: LeafSequence) -> None:
    """Every property a valid leaf-set sequence has (used on all scenes below)."""
    n = seq.n_objects
    order = seq.initial + [j for s in seq.leaf_sets for j in s]
    assert sorted(order) == list(range(n))  # a partition of V_tot
    assert all(s for s in seq.leaf_sets)  # no empty leaf set is recorded
    assert set(seq.parent) == {j for s in seq.leaf_sets for j in s}
    nbrs = {i: set() for i in range(n)}
    for i, j in seq.edges:
        nbrs[i].add(j)
        nbrs[j].add(i)
    inv0 = homotopy_invariants(seq.initial, seq.edges)
    for k, s in enumerate(seq.leaf_sets):
        env = set(seq.environment(k))
        assert satisfies_condition1(s, env, list(seq.edges))
        for j in s:
            assert seq.parent[j] in env and seq.parent[j] in nbrs[j]
            assert nbrs[j] & env == {seq.parent[j]}
            assert not (nbrs[j] & set(s))
        # gluing preserves components and independent cycles
        assert homotopy_invariants(env | set(s), seq.edges) == inv0
    assert seq.invariants() == [inv0] * (seq.n_leaf_sets + 1)
    assert homotopy_invariants(range(n), seq.edges) == inv0
    # Algorithm 1 stopped because no leaf was left: no object of V_init has exactly one
    # neighbour in V_init (of a two-object component, one is always peeled)
    init = set(seq.initial)
    assert all(len(nbrs[i] & init) != 1 for i in init)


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
    seq = leaf_sequence(fig2_scene())
    check_sequence(seq)
    # bar-post-green_two is a cycle; bar-green_a-green_c-green_b-bar another: both stay
    assert seq.initial == [0, 1, 2, 3, 4, 5]
    assert seq.leaf_sets == [] and seq.parent == {}


# ---------------------------------------------------------------------- chains, stars, trees
@pytest.mark.parametrize("n", [2, 3, 6, 9])
def test_chain_is_sequenced_to_one_object(n):
    objs = chain(n)
    seq = leaf_sequence(objs)
    check_sequence(seq)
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
    check_sequence(seq)
    assert seq.initial == [0]
    assert seq.leaf_sets == [[1, 2, 3, 4, 5, 6]]
    assert seq.parent == {j: 0 for j in range(1, 7)}
    capped = leaf_sequence([hub, *arms], max_leaf_set_size=4)
    check_sequence(capped)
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
    check_sequence(seq)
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
    check_sequence(seq)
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
    check_sequence(seq)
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


@HYP
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(2, 16))
def test_random_box_scenes_keep_homotopy(seed, n):
    rng = np.random.default_rng(seed)
    objs = []
    for _ in range(n):
        R = Rotation.random(random_state=int(rng.integers(2**31))).as_matrix()
        half = rng.uniform(0.2, 0.7, 3)
        objs.append(box(-half, half, R).transformed(np.eye(3), rng.uniform(0, 3.5, 3)))
    seq = leaf_sequence(objs)
    check_sequence(seq)
    edges = intersection_graph(objs)
    assert [list(e) for e in seq.edges] == edges.tolist()
    # each component is a tree (-> exactly one object left) or keeps its cycles
    comps, cycles = homotopy_invariants(range(n), seq.edges)
    if cycles == 0:
        assert len(seq.initial) == comps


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
