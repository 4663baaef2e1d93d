"""Leaf-set sequencing: Condition 1 and Algorithm 1 of the paper (Section II.C), two ways.

**The paper's condition** (``leaf_condition="paper"``). Gluing a *leaf set* to an environment adds
objects that each intersect exactly one object already present (Condition 1.1) and none of each
other (Condition 1.2). In the intersection graph each glued object is then a pendant vertex, so
gluing never changes the number of connected components nor the number of independent cycles
``E - V + C``: the occupied space keeps its homotopy type.

**The nerve condition** (``leaf_condition="nerve"``, the default). "Exactly one" is the simplest
case of what gluing needs. For closed convex sets the union of a family is homotopy equivalent
to its nerve (the Cech complex: a simplex for every subfamily with a common point). An object L
joins the union U of an environment E without changing its homotopy type when ``L n U`` is
non-empty and contractible; ``L n U`` is covered by the convex sets ``L n E_i`` (the E_i that meet
L: its neighbours S), so that holds when the nerve ``N_L`` of ``{L n E_i : i in S}`` is
contractible. The paper's Condition 1.1 is ``|S| = 1`` (``N_L`` is a point). Boxes that overlap
at a joint (three walls at a maze corner) or CoACD pieces that share faces form triangles of the
intersection graph, on which no object meets exactly one other, although nothing there is a hole:
the three share a point, so ``N_L`` is a simplex.

Which contractible ``N_L`` is accepted, and the parent, follow from the interpolation, not only
from its ends. A leaf grows from ONE parent P in S by eq. (2); the occupied space at alpha is
``U u (I_alpha n L)`` with ``I_alpha`` the interpolated object (the paper's derivation in
"Homotopy Preserving Collision Constraint Interpolation"), and
``P n L  c  I_alpha n L  c  L`` (Proposition 1). So the nerve of ``{I_alpha n L n E_i}`` lies between
the closed star of P in ``N_L`` (every simplex tau with ``tau u {P}`` in ``N_L``, whose common
point lies in ``P n L``) and ``N_L`` itself. When ``N_L`` is a *cone with apex P* (every maximal
simplex contains P) the two coincide, the nerve is the same cone for every alpha, and the
homotopy type is kept throughout the interpolation, exactly the paper's argument. Hence:

- ``"nerve"``: L is a leaf iff ``N_L`` is a cone; its parent is the apex with the deepest overlap
  ``s*(L, P)`` (the Chebyshev radius of ``L n P``, the LP of ``common_point_depths``), so that
  the interpolation starts from the thickest common part and a merely touching neighbour
  (``s* ~ 0``, where eq. (2)'s front starts from a face or an edge) is not chosen while an
  overlapping one exists; ties go to the lower index. With ``|S| = 1`` this is the paper's
  parent.
- ``"contractible"``: L is a leaf iff ``N_L`` collapses to a point (greedy elementary collapses:
  collapsible implies contractible; a contractible complex that does not collapse, such as the
  dunce hat, or a collapsible one the greedy order misses, is refused). The homotopy type is then kept at alpha = 0 and 1 of each leaf set
  but not necessarily in between (a path a-b-c-d grown from b may show d before c-d). The parent
  is an apex if there is one, else the deepest overlap.
- Condition 1.2 is kept as the paper states it: members of one leaf set do not intersect each
  other. Each then meets the environment alone, and their interpolated parts ``I_alpha n L_j``
  are disjoint, so gluing them together is gluing them one by one.

``N_L`` is computed exactly up to the touching tolerance ``tol``: vertices are the graph
neighbours; a set tau of neighbours is a simplex when its members pairwise intersect (graph edges)
and ``L`` and ``tau`` have a common point within ``tol`` by an LP on their H-representations
(``ccdrake.geometry.intersect.common_point_depths``, batched over every candidate of a round).
LPs are needed for ``|tau| <= 4`` only: by Helly's theorem in R^3 a family of convex sets has a
common point iff every four of them do, so larger simplices are those whose 4-faces all are.
Shortcut: when all of S and L share one point, ``N_L`` is a full simplex (one LP). ``N_L`` with
more than `MAX_NERVE_VERTICES` vertices and no such common point is refused (not a leaf): when
unsure, an object stays in the environment, which only costs the planner a harder first stage.
Without geometry (``leaf_sequence(n, graph=...)``) no common point of three objects is known, and
the nerve rule reduces to the paper's (a neighbourhood with no nerve edge is contractible iff it
is one object).

The invariant kept is the union's homotopy type, i.e. the nerve's (`nerve_betti`: Betti numbers
of the nerve of an environment). Under the nerve rule the graph's ``E - V + C`` changes (a leaf
on a triangle adds two edges and one vertex); under the paper's rule both are kept.

Algorithm 1 peels leaf sets off ``V_tot`` until none is left and returns them reversed, so the
planner glues them (in that order) onto the objects that stayed, ``V_init``.

Semantics chosen here, made precise:

- "``V^l_k u {v}`` satisfies Condition 1" is checked against the environment the set would be
  glued to, ``V \\ (V^l_k u {v})``. Because members of a leaf set are pairwise disjoint, this is
  the same as: ``v`` meets the current ``V`` as the condition asks (exactly one neighbour, or a
  cone nerve), and no neighbour of ``v`` is already in ``V^l_k``. Objects are scanned in
  increasing index order (Line 7).
- Condition 1 speaks of a connected ``V``; on a disconnected scene the algorithm works per
  connected component without change. An isolated object (intersecting nothing) can never be a
  leaf (Condition 1.1 needs an intersection), so it stays in ``V_init``; likewise the
  last object of each component stays. Every hole of the union (a cycle of the graph under the
  paper's rule, a cycle of the nerve under the nerve rule) stays in ``V_init`` too.
- ``max_leaf_set_size`` keeps only the first objects (index order) of each leaf set, the paper's
  remark on Lines 7-11; the rest are peeled in later rounds, so more, smaller sets result.
"""

from __future__ import annotations

import itertools
import logging
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import sparse
from scipy.sparse.csgraph import connected_components

from ccdrake.errors import ProblemError, SettingsError
from ccdrake.geometry.convex import ConvexObject
from ccdrake.geometry.intersect import PlaneStack, intersection_graph

log = logging.getLogger(__name__)

#: Accepted values of ``leaf_condition`` (module docstring).
LEAF_CONDITIONS = ("nerve", "contractible", "paper")
#: Most neighbours a leaf's nerve is built over when they do not all share one point (above:
#: not a leaf). Measured: at most 8 on the scene families of benchmarks/bench_vinit.py.
MAX_NERVE_VERTICES = 12
_HELLY = 4  # Helly number of R^3: convex sets share a point iff every 4 of them do
_MAX_SIMPLICES = 20_000  # a nerve larger than this is refused (not a leaf)

__all__ = [
    "LEAF_CONDITIONS",
    "MAX_NERVE_VERTICES",
    "LeafSequence",
    "adjacency",
    "homotopy_invariants",
    "leaf_nerve",
    "leaf_sequence",
    "nerve_betti",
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
        For every leaf object ``j``, the object ``sigma(j)`` of the environment it is glued to
        (``environment(k)`` for its set ``k``) from which it grows by eq. (2): under the paper's
        condition its only neighbour there, under the nerve condition the chosen apex (module
        docstring).
    edges : tuple[tuple[int, int], ...]
        The intersection graph, pairs ``(i, j)`` with ``i < j``, sorted.
    names : tuple[str, ...]
        Object names (empty strings when the objects have none or are abstract), for messages.
    leaf_condition : str
        The Condition 1 applied, one of `LEAF_CONDITIONS` ("paper" when no geometry was given).
    """

    n_objects: int
    initial: list[int]
    leaf_sets: list[list[int]]
    parent: dict[int, int]
    edges: tuple[tuple[int, int], ...]
    names: tuple[str, ...] = ()
    leaf_condition: str = "paper"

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

        All entries are equal for a sequence under the paper's condition (pendant vertices keep
        ``E - V + C``). Under the nerve condition the components are kept but the graph's
        cycles are not the union's holes: use `nerve_betti` on the objects.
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
            f"{comps} connected component(s), {cycles} independent cycle(s) of the graph; "
            f"{self.leaf_condition} condition):",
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
            "leaf_condition": self.leaf_condition,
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
    """The paper's Condition 1 (leaf set): is ``leaf`` a leaf set with respect to ``environment``?
    (The nerve condition needs the geometry: `leaf_nerve`.)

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


# ------------------------------------------------------------------------------- the nerve
class _CommonPoints:
    """Whether subsets of ``objects`` share a point within ``tol``: cached LP depths, filled in
    batches (`common_point_depths`) so that one round of Algorithm 1 costs a few stacked LPs."""

    def __init__(self, objects: Sequence[ConvexObject], tol: float):
        self.objects = objects
        self.planes: PlaneStack | None = None  # packed at the first LP
        self.tol = tol
        self.depth: dict[frozenset, float] = {}
        self.n_lp = 0

    def fill(self, keys: Iterable[frozenset]) -> None:
        todo = sorted({k for k in keys if k not in self.depth}, key=sorted)
        if todo:
            if self.planes is None:
                self.planes = PlaneStack(self.objects)
            d = self.planes.depths([sorted(k) for k in todo])
            self.depth.update(zip(todo, d.tolist(), strict=True))
            self.n_lp += len(todo)

    def meets(self, key: frozenset) -> bool:
        return self.depth[key] >= -self.tol


def _extend(level: set[frozenset], verts: Sequence[int]) -> set[frozenset]:
    """Candidates one vertex larger whose every face of the current size is in ``level``."""
    out = set()
    for s in level:
        top = max(s)
        for a in verts:
            if a > top:
                c = s | {a}
                if all(c - {b} in level for b in c):
                    out.add(c)
    return out


def _leaf_nerves(
    cp: _CommonPoints, jobs: Sequence[tuple[int, tuple[int, ...]]], nbrs: Sequence[set]
) -> list[list[frozenset] | None]:
    """The nerve ``N_L`` of ``{L n E_i : i in S}`` for each job ``(L, S)``, as its maximal simplices
    (frozensets of members of S); None when it is too large to build (refused as a leaf).

    Batched over the jobs level by level (module docstring): the whole of S at once first, then
    pairs of S that are graph edges, triples, quadruples by LP, larger sets by Helly's theorem.
    """
    out: list[list[frozenset] | None] = [None] * len(jobs)
    full = {}
    for k, (v, S) in enumerate(jobs):
        if all(b in nbrs[a] for a, b in itertools.combinations(S, 2)):
            full[k] = frozenset(S) | {v}
    cp.fill(full.values())
    rest = []
    for k, (_, S) in enumerate(jobs):
        if k in full and cp.meets(full[k]):
            out[k] = [frozenset(S)]
        elif len(S) <= MAX_NERVE_VERTICES:
            rest.append(k)
    levels = {k: [{frozenset([a]) for a in jobs[k][1]}] for k in rest}
    for size in itertools.count(2):
        cands = {}
        for k in rest:
            S = jobs[k][1]
            if size == 2:
                c = {frozenset(e) for e in itertools.combinations(S, 2) if e[1] in nbrs[e[0]]}
            else:
                c = _extend(levels[k][-1], S)
            cands[k] = c
        if size <= _HELLY:
            cp.fill(c | {jobs[k][0]} for k in rest for c in cands[k])
            for k in rest:
                v = jobs[k][0]
                cands[k] = {c for c in cands[k] if cp.meets(c | {v})}
        for k in rest:
            levels[k].append(cands[k])
        rest = [k for k in rest if cands[k]]
        too_big = [k for k in rest if sum(len(x) for x in levels[k]) > _MAX_SIMPLICES]
        for k in too_big:
            levels.pop(k)
        rest = [k for k in rest if k in levels]
        if not rest:
            break
    for k, lev in levels.items():
        maximal = []
        for i, simplices in enumerate(lev):
            bigger = lev[i + 1] if i + 1 < len(lev) else set()
            covered = {f for b in bigger for f in (b - {a} for a in b)}
            maximal += [s for s in simplices if s not in covered]
        out[k] = maximal
    return out


def _faces(maximal: Iterable[frozenset]) -> set[frozenset]:
    """Every non-empty face of the given simplices (the complex they generate)."""
    out: set[frozenset] = set()
    for m in maximal:
        items = sorted(m)
        for r in range(1, len(items) + 1):
            out.update(frozenset(c) for c in itertools.combinations(items, r))
    return out


def _apexes(maximal: Sequence[frozenset]) -> frozenset:
    """Vertices contained in every maximal simplex: the complex is a cone on each of them."""
    return frozenset.intersection(*maximal) if maximal else frozenset()


def _collapsible(maximal: Sequence[frozenset]) -> bool:
    """Greedy elementary collapses (remove a free face with its only coface) reach one vertex.

    True proves the complex contractible; False means contractibility is not proven (either a
    non-contractible complex or a rare collapsible one the greedy order misses).
    """
    cx = _faces(maximal)
    if not cx:
        return False
    cofaces: dict[frozenset, set[frozenset]] = {s: set() for s in cx}
    for t in cx:
        if len(t) > 1:
            for a in t:
                cofaces[t - {a}].add(t)
    stack = [s for s, c in cofaces.items() if len(c) == 1]
    while stack:
        s = stack.pop()
        if s not in cx or len(cofaces[s]) != 1:
            continue
        (t,) = cofaces[s]
        if cofaces[t]:  # t must be maximal (it is, when s is free, unless t was glued on)
            continue
        for r in (s, t):
            cx.discard(r)
            for a in (r if len(r) > 1 else ()):
                f = r - {a}
                if f in cofaces:
                    cofaces[f].discard(r)
                    if f in cx and len(cofaces[f]) == 1:
                        stack.append(f)
        cofaces.pop(s, None)
        cofaces.pop(t, None)
    return len(cx) == 1


def leaf_nerve(
    objects: Sequence[ConvexObject],
    leaf: int,
    environment: Iterable[int],
    *,
    tol: float = 1e-9,
    edges=None,
) -> list[frozenset]:
    """The nerve of ``{L n E_i}`` (``L = objects[leaf]``, ``E_i`` the objects of ``environment``
    that meet it) as its maximal simplices, frozensets of object indices; [] when L meets none.

    ``edges``: the intersection graph (computed with ``tol`` when None). Raises when L has more
    than `MAX_NERVE_VERTICES` neighbours that do not all share one point with it.
    """
    objects = list(objects)
    n = len(objects)
    e = intersection_graph(objects, tol=tol) if edges is None else normalize_edges(edges, n)
    nbrs = _neighbour_sets(e, n)
    env = {int(i) for i in environment} - {int(leaf)}
    S = tuple(sorted(nbrs[leaf] & env))
    if not S:
        return []
    (nerve,) = _leaf_nerves(_CommonPoints(objects, tol), [(int(leaf), S)], nbrs)
    if nerve is None:
        raise ProblemError(
            f"object {leaf} meets {len(S)} objects without a common point; the nerve is only "
            f"built over up to MAX_NERVE_VERTICES = {MAX_NERVE_VERTICES}"
        )
    return sorted(nerve, key=sorted)


def _neighbour_sets(edges: np.ndarray, n: int) -> list[set]:
    nbrs: list[set] = [set() for _ in range(n)]
    for i, j in np.asarray(edges, dtype=np.int64).reshape(-1, 2).tolist():
        nbrs[i].add(j)
        nbrs[j].add(i)
    return nbrs


def nerve_betti(
    objects: Sequence[ConvexObject],
    nodes: Iterable[int] | None = None,
    *,
    tol: float = 1e-9,
    edges=None,
) -> tuple[int, int, int]:
    """Betti numbers (b0, b1, b2) of the nerve of ``objects[nodes]`` (all objects when None).

    By the nerve theorem these are the union's: components, independent loops (tunnels) and
    enclosed voids; gluing a leaf set must keep all three. Simplices up to four vertices are
    built (pairs from the graph ``edges``, computed with ``tol`` when None; triples and
    quadruples by `common_point_depths`), which fixes b0..b2; ranks of the boundary matrices
    are taken over the rationals (dense, for the small complexes of tests and benchmarks).
    """
    objects = list(objects)
    n = len(objects)
    nodes = sorted({int(v) for v in (range(n) if nodes is None else nodes)})
    if not nodes:
        return 0, 0, 0
    e = intersection_graph(objects, tol=tol) if edges is None else normalize_edges(edges, n)
    keep = set(nodes)
    nbrs = _neighbour_sets(e, n)
    nbrs = [nb & keep for nb in nbrs]
    cp = _CommonPoints(objects, tol)
    levels = [{frozenset([v]) for v in nodes}]
    levels.append({frozenset(p) for p in e.tolist() if p[0] in keep and p[1] in keep})
    for _ in range(2):  # triangles and tetrahedra
        cand = _extend(levels[-1], nodes)
        cp.fill(cand)
        levels.append({c for c in cand if cp.meets(c)})
    index = [{s: k for k, s in enumerate(sorted(lev, key=sorted))} for lev in levels]

    def rank(d: int) -> int:  # boundary map from d-simplices (d + 1 vertices) to (d - 1)
        if not index[d] or not index[d - 1]:
            return 0
        B = np.zeros((len(index[d - 1]), len(index[d])))
        for s, col in index[d].items():
            for pos, a in enumerate(sorted(s)):
                B[index[d - 1][s - {a}], col] = (-1) ** pos
        return int(np.linalg.matrix_rank(B))

    r1, r2, r3 = rank(1), rank(2), rank(3)
    c0, c1, c2 = (len(index[d]) for d in range(3))
    return c0 - r1, c1 - r1 - r2, c2 - r2 - r3


# ---------------------------------------------------------------------------------- Alg. 1
def leaf_sequence(
    objects: Sequence[ConvexObject] | int,
    *,
    max_leaf_set_size: int | None = None,
    tol: float = 1e-9,
    graph=None,
    leaf_condition: str = "nerve",
) -> LeafSequence:
    """Algorithm 1: split ``V_tot`` into ``V_init`` and a sequence of leaf sets.

    Parameters
    ----------
    objects : sequence of ConvexObject, or int
        ``V_tot``. An int (with ``graph``) sequences an abstract graph: no geometry, so the
        paper's condition applies whatever ``leaf_condition`` says (module docstring).
    max_leaf_set_size : int >= 1 or None
        Cap on the number of objects per leaf set (first ones in index order); None: no cap.
    tol : float, metres
        Touching tolerance: objects within Euclidean distance ``tol`` intersect
        (``ccdrake.geometry.intersect``), when the graph is computed here; objects share a
        point of the nerve when their plane dilations by ``tol`` meet (`common_point_depths`).
    graph : edge list (E, 2) or adjacency, optional
        Precomputed intersection graph (see ``normalize_edges``).
    leaf_condition : "nerve" (default), "contractible" or "paper"
        Which Condition 1 (module docstring).

    Returns
    -------
    LeafSequence
        See the module docstring for the exact semantics (index order, disconnected scenes).
    """
    if leaf_condition not in LEAF_CONDITIONS:
        raise SettingsError(
            f"leaf_condition must be one of {', '.join(LEAF_CONDITIONS)}; got {leaf_condition!r}"
        )
    geometry = not (isinstance(objects, (int, np.integer)) and not isinstance(objects, bool))
    if not geometry:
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
        for k, o in enumerate(objects):
            if not isinstance(o, ConvexObject):
                raise ProblemError(f"objects[{k}] must be a ConvexObject; got {type(o).__name__}")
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
    if geometry and leaf_condition != "paper":
        from ccdrake.geometry.intersect import _check_tol

        cp = _CommonPoints(objects, _check_tol(tol))
        initial, removed, parent = _peel_nerve(cp, n, edges, max_leaf_set_size, leaf_condition)
    else:
        leaf_condition = "paper"
        initial, removed, parent = _peel_paper(n, edges, max_leaf_set_size)
    seq = LeafSequence(
        n_objects=n,
        initial=initial,
        leaf_sets=[s.tolist() for s in reversed(removed)],  # Line 15
        parent=parent,
        edges=tuple((int(i), int(j)) for i, j in edges),
        names=names,
        leaf_condition=leaf_condition,
    )
    log.info(
        "Algorithm 1 (%s condition): %d objects -> V_init %d, %d leaf sets",
        leaf_condition,
        n,
        len(seq.initial),
        seq.n_leaf_sets,
    )
    return seq


def _peel_paper(n: int, edges: np.ndarray, cap: int | None):
    """Lines 5-14 with the paper's Condition 1, vectorized per round: (V_init, sets, parents)."""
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
        if cap is not None:
            take = take[:cap]
        if take.size == 0:  # Line 14: |V^l_k| = 0
            break
        parent.update(zip(take.tolist(), nb_sum[take].tolist(), strict=True))
        alive[take] = False  # Line 12
        removed.append(take)
    return idx[alive].tolist(), removed, parent


def _peel_nerve(cp: _CommonPoints, n: int, edges: np.ndarray, cap: int | None, condition: str):
    """Lines 5-14 with the nerve condition: (V_init, sets, parents).

    Per round, vectorized over the alive objects: degrees and triangles of the alive graph. An
    object with one alive neighbour is a leaf at once (its parent the neighbour); one with
    several needs its nerve only when an alive triangle passes through it (otherwise ``N_L`` is
    |S| points: no leaf). Those nerves are built for the whole round in one batch and
    remembered per (object, S) across rounds (S only shrinks). Then the objects that qualify
    join in index order unless a neighbour already joined (Condition 1.2).
    """
    e = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
    nbrs = _neighbour_sets(e, n)
    tris = np.array(  # every triangle (a < b < c) of the graph, found once
        [(a, b, c) for a, b in e.tolist() for c in nbrs[a] & nbrs[b] if c > b], dtype=np.int64
    ).reshape(-1, 3)
    alive = np.ones(n, dtype=bool)
    removed: list[np.ndarray] = []
    parent: dict[int, int] = {}
    decided: dict[tuple[int, tuple[int, ...]], int | None] = {}  # (v, S) -> parent or None
    n_multi = 0
    while alive.any():
        live = e[alive[e[:, 0]] & alive[e[:, 1]]]
        deg = np.bincount(live.ravel(), minlength=n)
        # the unique alive neighbour of a degree-1 object: the sum over its alive edges
        nb_sum = np.bincount(live[:, 0], weights=live[:, 1], minlength=n) + np.bincount(
            live[:, 1], weights=live[:, 0], minlength=n)
        tri = np.bincount(tris[np.all(alive[tris], axis=1)].ravel(), minlength=n)
        multi = np.flatnonzero(alive & (deg >= 2) & (tri > 0)).tolist()
        hood = {v: tuple(sorted(j for j in nbrs[v] if alive[j])) for v in multi}
        jobs = [(v, S) for v, S in hood.items() if (v, S) not in decided]
        pools = [_parent_pool(nerve, condition) for nerve in _leaf_nerves(cp, jobs, nbrs)]
        cp.fill(frozenset((v, p)) for (v, _), pool in zip(jobs, pools, strict=True)
                for p in pool if len(pool) > 1)
        for (v, S), pool in zip(jobs, pools, strict=True):
            # the deepest overlap; of equal depths the first, i.e. the lowest index
            depth = [cp.depth[frozenset((v, p))] for p in pool] if len(pool) > 1 else [0.0]
            decided[(v, S)] = pool[int(np.argmax(depth))] if pool else None
        choice = {int(v): int(nb_sum[v]) for v in np.flatnonzero(alive & (deg == 1))}
        choice.update((v, decided[(v, hood[v])]) for v in multi
                      if decided[(v, hood[v])] is not None)
        take: list[int] = []
        taken: set[int] = set()
        for v in sorted(choice):  # Lines 7-11, index order
            if nbrs[v] & taken:
                continue
            take.append(v)
            taken.add(v)
            parent[v] = choice[v]
            n_multi += deg[v] > 1
            if cap is not None and len(take) >= cap:
                break
        if not take:  # Line 14: |V^l_k| = 0
            break
        t = np.array(take, dtype=np.int64)
        alive[t] = False  # Line 12
        removed.append(t)
    log.debug(
        "nerve condition: %d leaves meet several objects, %d common-point LPs",
        n_multi,
        cp.n_lp,
    )
    return np.flatnonzero(alive).tolist(), removed, parent


def _parent_pool(nerve, condition: str) -> list[int]:
    """Objects the leaf may grow from (sorted), given its nerve (maximal simplices): the cone's
    apexes; under "contractible", every vertex of a collapsible nerve that is no cone; [] when
    the object is no leaf (or its nerve was too large to build)."""
    if not nerve:
        return []
    apex = _apexes(nerve)
    if apex:
        return sorted(apex)
    if condition == "contractible" and _collapsible(nerve):
        return sorted(frozenset.union(*nerve))
    return []
