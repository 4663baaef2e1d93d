"""Benchmark suites: which problems a sweep runs, each carried by value.

A SUITE on the command line is one of

- ``NAME:SEEDS``: a registered scene generator (`ccdrake.scenes.registry.generator_names`) with
  seeds ``0-29``, ``0,3,5-7`` ...: problems ``NAME/0000`` ..., family ``NAME``;
- a MotionBenchMaker folder (scene/request pairs, families as ``<family>_panda/`` subfolders, or
  one family folder), optionally ``DIR:NUMBERS`` to keep some problem numbers: problems
  ``box_panda/0001`` ..., family ``box_panda``;
- a scene YAML file or a shipped example name (``car_gap``): one problem, family its name.

A `Problem` holds its scene as a plain mapping (`pack_scene`) with the bytes of any mesh file,
so a worker on another machine rebuilds it without a shared disk (`unpack_scene` writes the
meshes into its own cache, named by content).
"""

from __future__ import annotations

import base64
import hashlib
import re
from dataclasses import dataclass
from pathlib import Path

from ccdrake.errors import ProblemError

_SEEDS = re.compile(r"^\d+(-\d+)?(,\d+(-\d+)?)*$")


@dataclass(frozen=True)
class Problem:
    """One planning problem of a sweep: ``id`` (unique), ``family`` (table group), ``suite``
    (the spec it came from), ``seed`` (generator seed or problem number) and the packed scene."""

    id: str
    family: str
    suite: str
    seed: int | None
    scene: dict


def parse_seeds(text: str, what: str = "seeds") -> list[int]:
    """``"0-4,7"`` -> [0, 1, 2, 3, 4, 7]; ProblemError on anything else."""
    text = str(text).strip()
    if not _SEEDS.match(text):
        raise ProblemError(f"{what}: expected numbers and ranges like 0-29 or 0,3,5-7; got {text!r}")
    out: list[int] = []
    for part in text.split(","):
        a, _, b = part.partition("-")
        lo, hi = int(a), int(b or a)
        if hi < lo:
            raise ProblemError(f"{what}: range {part!r} runs backwards")
        out += list(range(lo, hi + 1))
    return list(dict.fromkeys(out))


def pack_scene(scene) -> dict:
    """The scene as a JSON-ready mapping plus the content of its mesh files (base64)."""
    from ccdrake.scenes import scene_to_dict

    d = scene_to_dict(scene)
    meshes = {}
    shapes = [o["shape"] for o in d.get("obstacles", [])]
    if d.get("attached"):
        shapes.append(d["attached"]["shape"])
    for sh in shapes:
        if sh.get("type") == "mesh" and sh["file"] not in meshes:
            p = Path(sh["file"])
            try:
                meshes[sh["file"]] = base64.b64encode(p.read_bytes()).decode("ascii")
            except OSError as exc:
                raise ProblemError(f"scene {scene.name}: mesh file {p} unreadable ({exc})") from exc
    extra = {k: getattr(scene, k) for k in ("turning_radius", "reverse") if hasattr(scene, k)}
    return {"scene": d, "meshes": meshes, "extra": extra}


def unpack_scene(packed: dict, source: str = "<bench>"):
    """The Scene of `pack_scene` output; mesh files are written to the cache when missing."""
    import copy

    from ccdrake.cache import cache_dir
    from ccdrake.scenes import scene_from_dict

    d = copy.deepcopy(packed["scene"])
    paths = {}
    for name, blob in packed.get("meshes", {}).items():
        data = base64.b64decode(blob)
        digest = hashlib.sha256(data).hexdigest()[:24]
        p = Path(name)
        if not (p.is_file() and hashlib.sha256(p.read_bytes()).hexdigest()[:24] == digest):
            folder = cache_dir("bench_meshes")
            p = folder / f"{digest}{Path(name).suffix or '.obj'}"
            if not p.is_file():
                tmp = p.with_suffix(p.suffix + ".tmp")
                tmp.write_bytes(data)
                tmp.replace(p)  # atomic: a crash leaves no truncated mesh behind
        paths[name] = str(p)
    shapes = [o["shape"] for o in d.get("obstacles", [])]
    if d.get("attached"):
        shapes.append(d["attached"]["shape"])
    for sh in shapes:
        if sh.get("type") == "mesh":
            sh["file"] = paths.get(sh["file"], sh["file"])
    scene = scene_from_dict(d, source=source)
    for k, v in packed.get("extra", {}).items():
        if not hasattr(scene, k):
            object.__setattr__(scene, k, v)  # attributes newer scene models may carry
    return scene


def _generator_problems(spec: str, name: str, seeds: list[int]) -> list[Problem]:
    from ccdrake.scenes import load

    out = []
    for s in seeds:
        scene = load(name, seed=s)
        out.append(Problem(f"{name}/{s:04d}", name, spec, s, pack_scene(scene)))
    return out


def _moveit_problems(spec: str, root: Path, numbers: list[int] | None) -> list[Problem]:
    from ccdrake.scenes.moveit import load_motionbenchmaker

    out = []
    for pid, scene in load_motionbenchmaker(root):
        fam, _, num = pid.rpartition("/")
        n = int(num)
        if numbers is not None and n not in numbers:
            continue
        out.append(Problem(pid, fam, spec, n, pack_scene(scene)))
    if not out:
        raise ProblemError(f"suite {spec!r}: no MotionBenchMaker problem with numbers {numbers}")
    return out


def load_suite(spec: str) -> list[Problem]:
    """The problems of one SUITE spec (see the module doc); ProblemError for an unknown one."""
    from ccdrake.scenes import example_names, generator_names, load

    spec = str(spec).strip()
    if not spec:
        raise ProblemError("empty SUITE ''; give NAME:SEEDS (tool-extraction:0-29), a "
                           "MotionBenchMaker folder, a scene YAML or a shipped example")
    head, sep, tail = spec.rpartition(":")
    if sep and _SEEDS.match(tail) and head:
        base, sel = head, tail
    else:
        base, sel = spec, None
    path = Path(base).expanduser()
    if path.is_dir():
        return _moveit_problems(spec, path, None if sel is None else parse_seeds(sel, spec))
    if path.is_file() and path.suffix in (".yaml", ".yml"):
        if sel is not None:
            raise ProblemError(f"suite {spec!r}: a scene file takes no seeds")
        scene = load(path)
        return [Problem(scene.name or path.stem, scene.name or path.stem, spec, scene.seed,
                        pack_scene(scene))]
    gens = generator_names()
    if base in gens:
        if sel is None:
            raise ProblemError(f"suite {spec!r}: a generator needs seeds, e.g. {base}:0-29")
        return _generator_problems(spec, base, parse_seeds(sel, spec))
    if base in example_names():
        if sel is not None:
            raise ProblemError(f"suite {spec!r}: a shipped example takes no seeds")
        scene = load(base)
        return [Problem(base, base, spec, scene.seed, pack_scene(scene))]
    looks_like_path = ("/" in base or "\\" in base or base.startswith(".")
                       or path.suffix in (".yaml", ".yml"))
    if looks_like_path and not path.exists():
        raise ProblemError(
            f"unknown suite {spec!r}: {path} does not exist (no such file or folder). For "
            "MotionBenchMaker problems give the folder holding <family>_panda/ folders of "
            "sceneNNNN.yaml + requestNNNN.yaml pairs (README, 'MotionBenchMaker data')"
        )
    if path.is_file():
        raise ProblemError(f"unknown suite {spec!r}: {path} is a file but not a scene YAML "
                           "(.yaml / .yml)")
    raise ProblemError(
        f"unknown suite {spec!r}: family {base!r} is neither a registered generator "
        f"({', '.join(gens)}), a shipped example ({', '.join(example_names())}), a scene YAML "
        f"file nor a MotionBenchMaker folder"
    )


def load_suites(specs: list[str]) -> list[Problem]:
    """All problems of several suites, in order; duplicate problem ids are an error."""
    out: list[Problem] = []
    seen: dict[str, str] = {}
    for spec in specs:
        for p in load_suite(spec):
            if p.id in seen:
                raise ProblemError(f"problem {p.id} appears in suites {seen[p.id]!r} and {spec!r}")
            seen[p.id] = spec
            out.append(p)
    return out
