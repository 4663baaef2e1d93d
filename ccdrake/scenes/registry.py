"""Named scene generators: ``load("maze", seed=3)`` builds a scene instead of reading a file.

A generator is a callable ``fn(seed, **params) -> Scene`` registered under a name with
:func:`register_generator`; ``params`` are the generator's own keyword parameters
(``load("maze", seed=3, cells=10)``), and a generator that takes none is called ``fn(seed)``.
The built-in generators live in their own modules and register themselves when imported;
:data:`BUILTIN_MODULES` says which module provides which name, so that ``load("dish-rack")``
imports only what it needs (and so that a missing module simply means the name is not offered).
"""

from __future__ import annotations

import importlib
import importlib.util
import inspect
import logging
from collections.abc import Callable

from ccdrake.errors import ProblemError
from ccdrake.scenes.model import Scene

logger = logging.getLogger(__name__)

Generator = Callable[..., Scene]

#: name -> module that registers it on import (imported lazily, only when the name is asked for).
BUILTIN_MODULES: dict[str, str] = {
    "tool-extraction": "ccdrake.scenes.tool_extraction",
    "tool-extraction-hard": "ccdrake.scenes.tool_extraction_hard",
    "dish-rack": "ccdrake.scenes.dish_rack",
    "maze": "ccdrake.scenes.maze",
}

_GENERATORS: dict[str, Generator] = {}


def register_generator(name: str, fn: Generator, *, replace: bool = False) -> None:
    """Register ``fn(seed) -> Scene`` under ``name``.

    Registering a second, different callable under a taken name raises ProblemError unless
    ``replace`` is true (re-registering the same callable, as a module reload does, is fine).
    """
    if not isinstance(name, str) or not name.strip():
        raise ProblemError(f"a generator name must be a non-empty string; got {name!r}")
    if not callable(fn):
        raise ProblemError(f"generator {name!r} must be callable fn(seed) -> Scene; got {fn!r}")
    old = _GENERATORS.get(name)
    if old is not None and old is not fn and not replace:
        raise ProblemError(
            f"a generator named {name!r} is already registered ({old!r}); pass replace=True"
        )
    _GENERATORS[name] = fn


def unregister_generator(name: str) -> None:
    """Remove a registered generator (no error if absent)."""
    _GENERATORS.pop(name, None)


def _module_exists(module: str) -> bool:
    try:
        return importlib.util.find_spec(module) is not None
    except ModuleNotFoundError:
        return False


def generator_names() -> list[str]:
    """Sorted names :func:`get_generator` can serve: registered ones plus installed built-ins."""
    names = set(_GENERATORS)
    names.update(n for n, m in BUILTIN_MODULES.items() if _module_exists(m))
    return sorted(names)


def get_generator(name: str) -> Generator | None:
    """The generator for ``name``, importing its built-in module first if needed; else None."""
    if (
        name not in _GENERATORS
        and name in BUILTIN_MODULES
        and _module_exists(BUILTIN_MODULES[name])
    ):
        importlib.import_module(BUILTIN_MODULES[name])
        if name not in _GENERATORS:
            logger.warning("module %s did not register generator %r", BUILTIN_MODULES[name], name)
    return _GENERATORS.get(name)


def _check_param_types(name: str, fn: Generator, params: dict) -> None:
    """Each parameter has the kind of its default: a bool default takes only True/False (not
    ``"sideways"``, which is truthy), an int default an integer, a float default a finite
    number. Parameters whose default is None or a sequence are left to the generator."""
    import math

    sig = inspect.signature(fn).parameters
    for key, value in params.items():
        p = sig.get(key)
        if p is None or p.default is inspect.Parameter.empty:
            continue
        d = p.default
        if isinstance(d, bool):
            ok, want = isinstance(value, bool), "true or false"
        elif isinstance(d, int):
            ok, want = isinstance(value, int) and not isinstance(value, bool), "an integer"
        elif isinstance(d, float):
            ok = (isinstance(value, (int, float)) and not isinstance(value, bool)
                  and math.isfinite(value))
            want = "a finite number"
        else:
            continue
        if not ok:
            raise ProblemError(f"generator {name!r}: parameter {key!r} must be {want} "
                               f"(default {d!r}); got {value!r}")


def generate(name: str, seed: int | None = None, **params) -> Scene:
    """Run generator ``name`` with ``seed`` and keyword ``params``; checks that it returned a
    Scene. A parameter the generator does not take raises ProblemError naming it."""
    fn = get_generator(name)
    if fn is None:
        raise ProblemError(
            f"no scene generator named {name!r}; known generators: {generator_names()}"
        )
    if params:
        try:
            inspect.signature(fn).bind(seed, **params)
        except TypeError as exc:
            known = [p for p in inspect.signature(fn).parameters if p != "seed"]
            raise ProblemError(
                f"generator {name!r}: bad parameters {sorted(params)} ({exc}); "
                f"it takes {known}"
            ) from exc
        _check_param_types(name, fn, params)
    scene = fn(seed, **params) if params else fn(seed)
    if not isinstance(scene, Scene):
        raise ProblemError(f"generator {name!r} must return a Scene; got {type(scene).__name__}")
    return scene
