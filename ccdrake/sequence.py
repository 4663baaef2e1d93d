"""Leaf-set sequencing: Condition 1 and Algorithm 1 of the paper (Section II.C).

Gluing a *leaf set* to an environment adds objects that each intersect exactly one object already
present (Condition 1.1) and none of each other (Condition 1.2). In the intersection graph each
glued object is then a pendant vertex, so gluing never changes the number of connected components
nor the number of independent cycles ``E - V + C``: the occupied space keeps its homotopy type.

Algorithm 1 peels leaf sets off ``V_tot`` until none is left and returns them reversed, so the
planner glues them (in that order) onto the objects that stayed, ``V_init``.

Semantics chosen here, made precise:

- "``V^l_k u {v}`` satisfies Condition 1" is checked against the environment the set would be
  glued to, ``V \\ (V^l_k u {v})``. Because members of a leaf set are pairwise disjoint, this is
  the same as: ``v`` has exactly one neighbour in the current ``V``, and that neighbour is not
  already in ``V^l_k``. Objects are scanned in increasing index order (Line 7).
- Condition 1 speaks of a connected ``V``; on a disconnected scene the algorithm works per
  connected component without change. An isolated object (intersecting nothing) can never be a
  leaf (Condition 1.1 needs exactly one intersection), so it stays in ``V_init``; likewise the
  last object of each component stays. Every cycle of the graph, and everything between cycles,
  stays in ``V_init`` too (a vertex on a cycle never becomes pendant).
- ``max_leaf_set_size`` keeps only the first objects (index order) of each leaf set, the paper's
  remark on Lines 7-11; the rest are peeled in later rounds, so more, smaller sets result.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import sparse
from scipy.sparse.csgraph import connected_components

from ccdrake.errors import ProblemError, SettingsError
from ccdrake.geometry.convex import ConvexObject
from ccdrake.geometry.intersect import intersection_graph

log = logging.getLogger(__name__)

__all__ = [
    "LeafSequence",
    "adjacency",
    "homotopy_invariants",
    "leaf_sequence",
    "normalize_edges",
    "satisfies_condition1",
]


@dataclass(frozen=True)
class LeafSequence:
    """Output of Algorithm 1, as indices into the list of objects it was given.

    Attributes
    ----------
    n_objects : int
        Number of objects in ``V_tot``.
    initial : list[int]
        ``V_init`` (Line 16), sorted.
    leaf_sets : list[list[int]]
        ``V^l_1 .. V^l_K`` already reversed (Line 15): ``leaf_sets[0]`` is glued first. Each set
        is sorted.
    parent : dict[int, int]
        For every leaf object ``j``, its unique intersecting object ``sigma(j)`` in the
        environment it is glued to (``environment(k)`` for its set ``k``).
    edges : tuple[tuple[int, int], ...]
        The intersection graph, pairs ``(i, j)`` with ``i < j``, sorted.
    names : tuple[str, ...]
        Object names (empty strings when the objects have none or are abstract), for messages.
    """

    n_objects: int
    initial: list[int]
    leaf_sets: list[list[int]]
    parent: dict[int, int]
    edges: tuple[tuple[int, int], ...]
    names: tuple[str, ...] = ()

    @property
    def n_leaf_sets(self) -> int:
        """K, the number of leaf sets (subproblems after the first in Algorithm 2)."""
        return len(self.leaf_sets)

    def environment(self, k: int) -> list[int]:
        """Objects present before gluing ``leaf_sets[k]``: ``V_init`` plus ``leaf_sets[:k]``.

        ``k`` is 0-based, ``0 <= k <= K``: ``environment(0)`` is ``V_init`` (the paper's
        ``V_1``), ``environment(k)`` the paper's ``V_{k+1}``, and ``environment(K)`` is every
        object. Sorted.
        """
        if not isinstance(k, (int, np.integer)) or not 0 <= k <= self.n_leaf_sets:
            raise ProblemError(
                f"environment(k) needs an integer 0 <= k <= {self.n_leaf_sets}; got {k!r}"
            )
        out = list(self.initial)
        for s in self.leaf_sets[:k]:
            out.extend(s)
        return sorted(out)

    def invariants(self) -> list[tuple[int, int]]:
        """(components, independent cycles) of the induced graph of ``environment(k)``, k = 0..K.

        All entries are equal for a valid sequence (gluing leaf sets preserves homotopy).
        """
        return [
            homotopy_invariants(self.environment(k), self.edges)
            for k in range(self.n_leaf_sets + 1)
        ]

    def _label(self, i: int) -> str:
        name = self.names[i] if i < len(self.names) else ""
        return f"{i} {name!r}" if name else str(i)

    def summary(self) -> str:
        """Readable multi-line description: sizes, V_init, each leaf set with parents."""
        n_leaves = sum(len(s) for s in self.leaf_sets)
        comps, cycles = homotopy_invariants(range(self.n_objects), self.edges)
        lines = [
            f"leaf-set sequence over {self.n_objects} objects ({len(self.edges)} intersections, "
            f"{comps} connected component(s), {cycles} independent cycle(s)):",
            f"  initial environment keeps {len(self.initial)} of {self.n_objects} objects: "
            + ", ".join(self._label(i) for i in self.initial),
            f"  {self.n_leaf_sets} leaf set(s), {n_leaves} objects glued in order:",
        ]
        for k, s in enumerate(self.leaf_sets):
            glued = ", ".join(f"{self._label(j)} <- {self._label(self.parent[j])}" for j in s)
            lines.append(f"    {k + 1}: {glued}")
        return "\n".join(lines)

    def as_dict(self) -> dict:
        """Plain JSON/YAML-friendly dict of the sequence (for benchmark logs)."""
        return {
            "n_objects": self.n_objects,
            "initial": list(self.initial),
            "leaf_sets": [list(s) for s in self.leaf_sets],
            "parent": {int(k): int(v) for k, v in self.parent.items()},
            "edges": [list(e) for e in self.edges],
            "names": list(self.names),
        }


# ----------------------------------------------------------------------------- graph helpers
def normalize_edges(graph, n_objects: int) -> np.ndarray:
    """Validate a graph and return its edges as a sorted, duplicate-free (E, 2) int64 array, i < j.

    ``graph`` is either an adjacency matrix (a scipy sparse matrix, or a square bool numpy array,
    symmetric, of shape (n_objects, n_objects)) or an edge list: any (E, 2) array-like of
    integer pairs (order within a pair and duplicates do not matter). Self-loops raise.
    """
    if sparse.issparse(graph) or (isinstance(graph, np.ndarray) and graph.dtype == bool):
        mat = sparse.coo_matrix(graph)
        if mat.shape != (n_objects, n_objects):
            raise ProblemError(
                f"adjacency matrix must have shape ({n_objects}, {n_objects}); got {mat.shape}"
            )
        mat = sparse.csr_matrix(mat, dtype=bool)
        mat.eliminate_zeros()
        if (mat != mat.T).nnz:
            raise ProblemError("adjacency matrix must be symmetric (an undirected graph)")
        coo = mat.tocoo()
        pairs = np.stack([coo.row, coo.col], axis=1)
    else:
        try:
            pairs = np.asarray(graph)
        except Exception as exc:
            raise ProblemError(f"graph must be an (E, 2) edge list or adjacency; {exc}") from exc
        if pairs.size == 0:
            pairs = np.zeros((0, 2), dtype=np.int64)
        if pairs.ndim != 2 or pairs.shape[1] != 2:
            raise ProblemError(
                f"graph as an edge list must have shape (E, 2); got shape {pairs.shape}"
            )
        if pairs.size and not np.issubdtype(pairs.dtype, np.integer):
            raise ProblemError(f"edge list must hold integers; got dtype {pairs.dtype}")
    pairs = pairs.astype(np.int64)
    if pairs.size and (pairs.min() < 0 or pairs.max() >= n_objects):
        raise ProblemError(
            f"edge indices must lie in [0, {n_objects}); got range "
            f"[{int(pairs.min())}, {int(pairs.max())}]"
        )
    if np.any(pairs[:, 0] == pairs[:, 1]):
        bad = int(pairs[pairs[:, 0] == pairs[:, 1]][0, 0])
        raise ProblemError(f"graph has a self-loop at object {bad}")
    pairs = np.unique(np.sort(pairs, axis=1), axis=0)
    return pairs.reshape(-1, 2)


def adjacency(edges, n_objects: int) -> sparse.csr_matrix:
    """Symmetric (n, n) CSR int8 adjacency of an edge list or adjacency (see normalize_edges)."""
    e = normalize_edges(edges, n_objects)
    data = np.ones(2 * len(e), dtype=np.int8)
    rows = np.concatenate([e[:, 0], e[:, 1]])
    cols = np.concatenate([e[:, 1], e[:, 0]])
    return sparse.csr_matrix((data, (rows, cols)), shape=(n_objects, n_objects))


def homotopy_invariants(nodes: Iterable[int], edges) -> tuple[int, int]:
    """(connected components C, independent cycles E - V + C) of the subgraph induced by ``nodes``.

    ``edges`` is an (E, 2) edge list over any indices; only edges with both ends in ``nodes``
    count. The empty graph gives (0, 0).
    """
    nodes = np.unique(np.fromiter((int(v) for v in nodes), dtype=np.int64))
    if nodes.size == 0:
        return 0, 0
    e = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
    e = np.unique(np.sort(e, axis=1), axis=0)
    pos = np.searchsorted(nodes, e)
    pos = np.minimum(pos, nodes.size - 1)
    inside = np.all(nodes[pos] == e, axis=1)
    e = pos[inside]
    mat = sparse.csr_matrix(
        (np.ones(len(e), dtype=np.int8), (e[:, 0], e[:, 1])), shape=(nodes.size, nodes.size)
    )
    n_comp, _ = connected_components(mat, directed=False)
    return int(n_comp), int(len(e) - nodes.size + n_comp)


def satisfies_condition1(leaf: Iterable[int], environment: Iterable[int], graph) -> bool:
    """Condition 1 (leaf set): is ``leaf`` a leaf set with respect to ``environment``?

    1. every element of ``leaf`` intersects exactly one object of ``environment``, and
    2. no two elements of ``leaf`` intersect.

    ``graph`` is the intersection graph over object indices (edge list or adjacency, see
    ``normalize_edges``). ``leaf`` and ``environment`` must be disjoint. An empty ``leaf`` is a
    leaf set. The paper states the condition for a connected environment; this function does
    not require it (per component it is the same test).
    """
    leaf = sorted({int(v) for v in leaf})
    env = sorted({int(v) for v in environment})
    common = set(leaf) & set(env)
    if common:
        raise ProblemError(
            f"leaf and environment must be disjoint; both contain {sorted(common)[:5]}"
        )
    if not leaf:
        return True
    if sparse.issparse(graph) or (isinstance(graph, np.ndarray) and graph.dtype == bool):
        n = graph.shape[0]
    else:
        g = np.asarray(graph)
        n = max([*leaf, *env, int(g.max()) if g.size else -1]) + 1
    if max([*leaf, *env]) >= n or min([*leaf, *env]) < 0:
        raise ProblemError(f"object indices must lie in [0, {n}); got leaf {leaf}, env {env}")
    A = adjacency(graph, n)
    in_env = np.zeros(n, dtype=np.int8)
    in_env[env] = 1
    in_leaf = np.zeros(n, dtype=np.int8)
    in_leaf[leaf] = 1
    rows = A[leaf]
    return bool(np.all(rows @ in_env == 1) and np.all(rows @ in_leaf == 0))


# ---------------------------------------------------------------------------------- Alg. 1
def leaf_sequence(
    objects: Sequence[ConvexObject] | int,
    *,
    max_leaf_set_size: int | None = None,
    tol: float = 1e-9,
    graph=None,
) -> LeafSequence:
    """Algorithm 1: split ``V_tot`` into ``V_init`` and a sequence of leaf sets.

    Parameters
    ----------
    objects : sequence of ConvexObject, or int
        ``V_tot``. When ``graph`` is given, only ``len(objects)`` (or the int itself) is used,
        so abstract graphs can be sequenced.
    max_leaf_set_size : int >= 1 or None
        Cap on the number of objects per leaf set (first ones in index order); None: no cap.
    tol : float, metres
        Intersection tolerance when the graph is computed: objects within Euclidean distance
        ``tol`` intersect (``ccdrake.geometry.intersect``). Ignored when ``graph`` is given.
    graph : edge list (E, 2) or adjacency, optional
        Precomputed intersection graph (see ``normalize_edges``).

    Returns
    -------
    LeafSequence
        See the module docstring for the exact semantics (index order, disconnected scenes).
    """
    if isinstance(objects, (int, np.integer)) and not isinstance(objects, bool):
        if graph is None:
            raise ProblemError("leaf_sequence(n) with an integer needs graph=...; got graph=None")
        n = int(objects)
        if n < 0:
            raise ProblemError(f"number of objects must be >= 0; got {n}")
        names: tuple[str, ...] = ("",) * n
    else:
        try:
            objects = list(objects)
        except TypeError:
            raise ProblemError(
                f"objects must be a sequence of ConvexObject (or an int with graph=); "
                f"got {type(objects).__name__}"
            ) from None
        n = len(objects)
        names = tuple(getattr(o, "name", "") or "" for o in objects)
    if max_leaf_set_size is not None and (
        isinstance(max_leaf_set_size, bool)
        or not isinstance(max_leaf_set_size, (int, np.integer))
        or max_leaf_set_size < 1
    ):
        raise SettingsError(
            f"max_leaf_set_size must be None or an int >= 1; got {max_leaf_set_size!r}"
        )
    if graph is None:
        edges = intersection_graph(objects, tol=tol)
    else:
        edges = normalize_edges(graph, n)

    A = adjacency(edges, n)
    idx = np.arange(n, dtype=np.int64)
    alive = np.ones(n, dtype=bool)
    removed: list[np.ndarray] = []
    parent: dict[int, int] = {}
    while alive.any():  # Lines 5-14
        w = alive.astype(np.int64)
        deg = A @ w
        nb_sum = A @ (w * idx)  # the unique alive neighbour of a degree-1 vertex
        cand = alive & (deg == 1)
        # Lines 7-11 in index order: v joins unless its only neighbour is an earlier member,
        # which happens exactly when both are degree-1 candidates (a two-object component).
        reject = cand & cand[np.where(cand, nb_sum, 0)] & (nb_sum < idx)
        take = np.flatnonzero(cand & ~reject)
        if max_leaf_set_size is not None:
            take = take[:max_leaf_set_size]
        if take.size == 0:  # Line 14: |V^l_k| = 0
            break
        parent.update(zip(take.tolist(), nb_sum[take].tolist(), strict=True))
        alive[take] = False  # Line 12
        removed.append(take)

    seq = LeafSequence(
        n_objects=n,
        initial=idx[alive].tolist(),
        leaf_sets=[s.tolist() for s in reversed(removed)],  # Line 15
        parent=parent,
        edges=tuple((int(i), int(j)) for i, j in edges),
        names=names,
    )
    log.info(
        "Algorithm 1: %d objects -> V_init %d, %d leaf sets",
        n,
        len(seq.initial),
        seq.n_leaf_sets,
    )
    return seq
