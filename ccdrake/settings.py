"""One type checker for every settings dataclass, and one reader of settings mappings.

Every settings dataclass (`PlanSettings`, `CollisionSettings`, `SQPSettings`, `ADMMSettings`,
`DecompositionSettings`, `ValidationSettings`, `PlaybackSettings`, `ToolExtractionParams`, ...)
calls `check_fields(self)` first in its ``__post_init__``: each field is checked against its
declared annotation before the class checks ranges, so a wrong type is a `SettingsError` saying
what was expected, never a raw TypeError from a comparison further down.

The rules (``bool`` means a bool, ``1`` is not ``True``):

==========================  =============================================================
annotation                  accepted values (normalised to)
==========================  =============================================================
``bool``                    True / False, numpy bools (bool)
``int``                     integers, numpy integers; not bools (int)
``float``                   ints and floats, numpy numbers; not bools; never NaN; +-inf
                            only for fields listed in ``allow_inf`` (float)
``str``                     strings; with ``choices`` or a ``Literal``, one of those
``X | None``                None, or what X accepts
``tuple[float, float]``     a list or tuple of that length, each item checked (tuple)
``tuple[X, ...]``           a list or tuple of any length (tuple)
a dataclass                 an instance of it (mappings go through `settings_from_dict`)
any other class             an instance of it (``os.PathLike``, ``dict``, ...)
``Any``                     anything
==========================  =============================================================

`settings_from_dict` builds a settings object from a (nested) mapping, such as a scene's
``planner:`` block or ``--set`` overrides, and names the source (file), the dotted key and the
value in every error, including the range checks of ``__post_init__``.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import numbers
import os
import types
import typing
from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

from ccdrake.errors import CcdrakeError, SettingsError

__all__ = ["check_fields", "check_value", "settings_from_dict"]

_HINTS: dict[type, dict[str, Any]] = {}


class _Mismatch(Exception):
    """Internal: a value does not match an annotation (carries the normalised value otherwise)."""


def _hints(cls: type) -> dict[str, Any]:
    hints = _HINTS.get(cls)
    if hints is None:
        hints = typing.get_type_hints(cls)
        _HINTS[cls] = hints
    return hints


def _show(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 120 else text[:117] + "..."


def describe(tp: Any, allow_inf: bool = False) -> str:
    """Readable description of what an annotation accepts ("an integer", "None or a number")."""
    origin = typing.get_origin(tp)
    if tp is Any:
        return "anything"
    if tp is type(None):
        return "None"
    if origin in (typing.Union, types.UnionType):
        args = typing.get_args(tp)
        parts = [describe(a, allow_inf) for a in args if a is not type(None)]
        if type(None) in args:
            parts.insert(0, "None")
        return " or ".join(parts)
    if origin is typing.Literal:
        return f"one of {list(typing.get_args(tp))}"
    if tp is bool:
        return "True or False"
    if tp is int:
        return "an integer"
    if tp is float:
        return "a number" if allow_inf else "a finite number"
    if tp is str:
        return "a string"
    if origin is tuple:
        args = typing.get_args(tp)
        if len(args) == 2 and args[1] is Ellipsis:
            return f"a list of {describe(args[0], allow_inf)} items"
        if args and all(a is float for a in args):
            return f"a list of {len(args)} numbers"
        return f"a list of {len(args)} items ({', '.join(describe(a) for a in args)})"
    if tp is os.PathLike:
        return "a path"
    if origin is not None:
        return _article(origin.__name__)
    if isinstance(tp, type):
        return _article(tp.__name__)
    return str(tp)


def _article(name: str) -> str:
    return f"{'an' if name[:1].upper() in 'AEIOU' else 'a'} {name}"


def _match(value: Any, tp: Any, allow_inf: bool) -> Any:
    """The value normalised for annotation ``tp``, or _Mismatch."""
    origin = typing.get_origin(tp)
    if tp is Any or tp is object:
        return value
    if tp is type(None):
        if value is None:
            return None
        raise _Mismatch
    if origin in (typing.Union, types.UnionType):
        for arm in typing.get_args(tp):
            try:
                return _match(value, arm, allow_inf)
            except _Mismatch:
                continue
        raise _Mismatch
    if origin is typing.Literal:
        for choice in typing.get_args(tp):
            if type(value) is type(choice) and value == choice:
                return value
        raise _Mismatch
    if tp is bool:
        if isinstance(value, (bool, np.bool_)):
            return bool(value)
        raise _Mismatch
    if tp is int:
        if isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_)):
            return int(value)
        raise _Mismatch
    if tp is float:
        if isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_)):
            x = float(value)
            if math.isnan(x) or (math.isinf(x) and not allow_inf):
                raise _Mismatch
            return x
        raise _Mismatch
    if tp is str:
        if isinstance(value, str):
            return value
        raise _Mismatch
    if origin is tuple:
        if not isinstance(value, (list, tuple)):
            raise _Mismatch
        args = typing.get_args(tp)
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_match(v, args[0], allow_inf) for v in value)
        if len(value) != len(args):
            raise _Mismatch
        return tuple(_match(v, a, allow_inf) for v, a in zip(value, args))
    if origin is not None:  # list[int], dict[str, Any], ...: the container type only
        if isinstance(value, origin):
            return value
        raise _Mismatch
    if isinstance(tp, type):
        if isinstance(value, tp):
            return value
        raise _Mismatch
    return value  # an annotation we cannot interpret: no check


def check_value(value: Any, tp: Any, where: str, *, allow_inf: bool = False,
                choices: Iterable | None = None) -> Any:
    """``value`` checked against annotation ``tp`` (and ``choices``), normalised; else a
    SettingsError ``"<where> must be <what>; got <value>"``."""
    try:
        out = _match(value, tp, allow_inf)
    except _Mismatch:
        what = describe(tp, allow_inf)
        if choices is not None:
            what = f"one of {list(choices)}"
        raise SettingsError(f"{where} must be {what}; got {_show(value)}") from None
    if choices is not None and out is not None and out not in tuple(choices):
        raise SettingsError(f"{where} must be one of {list(choices)}; got {_show(value)}")
    return out


def check_fields(obj: Any, *, allow_inf: Iterable[str] | None = None,
                 choices: Mapping[str, Iterable] | None = None) -> None:
    """Check (and normalise in place) every init field of the dataclass ``obj`` against its
    declared annotation; call it first in ``__post_init__``.

    ``allow_inf`` names float fields that may be +-inf (a time budget); ``choices`` maps str
    fields to their allowed values (a ``Literal`` annotation does the same). Both default to
    the class attributes ``_ALLOW_INF`` and ``_CHOICES`` when it declares them. Raises
    SettingsError naming ``Class.field`` and the value. Lists given for tuple fields become
    tuples and numpy scalars plain Python numbers, so settings stay hashable and JSON-able.
    """
    cls = type(obj)
    hints = _hints(cls)
    inf = frozenset(getattr(cls, "_ALLOW_INF", ()) if allow_inf is None else allow_inf)
    choices = getattr(cls, "_CHOICES", {}) if choices is None else choices
    for f in dataclasses.fields(obj):
        if not f.init or f.name not in hints:
            continue
        value = getattr(obj, f.name)
        out = check_value(value, hints[f.name], f"{cls.__name__}.{f.name}",
                          allow_inf=f.name in inf, choices=choices.get(f.name))
        if out is not value:
            object.__setattr__(obj, f.name, out)


def _suggest(key: str, known: Iterable[str]) -> str:
    close = difflib.get_close_matches(str(key), list(known), n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""


def settings_from_dict(cls: type, values: Any, *, base: Any = None, source: str = "settings",
                       prefix: str = "") -> Any:
    """A ``cls`` settings object from a (nested) mapping, on top of ``base`` (default ``cls()``).

    Nested settings (a dataclass field, e.g. ``sqp`` and ``sqp.admm``) take a nested mapping.
    Every error is a SettingsError ``"<source>: key '<prefix><key>': ..."`` naming the value;
    the class's own range checks are reported with the source prefixed.
    """
    where = prefix.removesuffix(".")
    if values is None:
        values = {}
    if not isinstance(values, Mapping):
        label = f"key '{where}'" if where else "settings"
        raise SettingsError(
            f"{source}: {label} must be a mapping of setting names to values; got "
            f"{_show(values)}"
        )
    if base is None:
        base = cls()
    fields = {f.name: f for f in dataclasses.fields(cls) if f.init}
    hints = _hints(cls)
    kw: dict[str, Any] = {}
    for key, value in values.items():
        if not isinstance(key, str) or key not in fields:
            label = getattr(cls, "_LABEL", cls.__name__)
            raise SettingsError(
                f"{source}: key '{prefix}{key}': unknown {label} setting {key!r}"
                f"{_suggest(key, fields)}; known: {sorted(fields)}"
            )
        current = getattr(base, key)
        if dataclasses.is_dataclass(current) and isinstance(value, Mapping):
            kw[key] = settings_from_dict(type(current), value, base=current, source=source,
                                         prefix=f"{prefix}{key}.")
            continue
        # Types first, with the file and key; ranges below, in __post_init__.
        kw[key] = check_value(value, hints.get(key, Any), f"{source}: key '{prefix}{key}'",
                              allow_inf=key in getattr(cls, "_ALLOW_INF", ()),
                              choices=getattr(cls, "_CHOICES", {}).get(key))
    label = f"key '{where}': " if where else ""
    try:
        return dataclasses.replace(base, **kw)
    except CcdrakeError as exc:  # a range check of __post_init__: prefix the file and key
        text = str(exc)
        if text.startswith(source):
            raise
        raise type(exc)(f"{source}: {label}{text}") from exc
    except (TypeError, ValueError, ArithmeticError) as exc:  # a class without check_fields
        raise SettingsError(f"{source}: {label}{cls.__name__}: {exc}") from exc


#: Most waypoints a plan may have (PlanSettings.waypoints, max_waypoints and the path after
#: densification): a 40 x 40 maze needs 3760.
MAX_WAYPOINTS = 4096
#: Fraction of the machine's memory the program's arrays may take.
MEMORY_FRACTION = 0.5


def physical_memory() -> int | None:
    """Bytes of physical memory, None when the platform does not say."""
    try:
        return int(os.sysconf("SC_PAGE_SIZE")) * int(os.sysconf("SC_PHYS_PAGES"))
    except (AttributeError, ValueError, OSError):
        return None


def check_problem_size(T: int, n_dof: int, source: str = "planner") -> None:
    """Refuse, before allocating, a program of T waypoints of n_dof joints whose arrays would
    not fit: the smoothness Hessian of eq. (7) is handed to Drake as a dense (T n)^2 matrix of
    float64 (with a few working copies), so the estimate is 3 x 8 (T n)^2 bytes. SettingsError
    naming ``waypoints``, T, the estimate and the memory."""
    need = 3 * 8 * (int(T) * int(n_dof)) ** 2
    mem = physical_memory()
    if T > MAX_WAYPOINTS:
        raise SettingsError(f"{source}: waypoints: T = {T} exceeds the bound of {MAX_WAYPOINTS} "
                            "waypoints (ccdrake.settings.MAX_WAYPOINTS)")
    if mem is not None and need > MEMORY_FRACTION * mem:
        raise SettingsError(
            f"{source}: waypoints: T = {T} waypoints of {n_dof} joints need about "
            f"{need / 2**30:.1f} GiB for the program, more than {MEMORY_FRACTION:.0%} of this "
            f"machine's {mem / 2**30:.1f} GiB; use fewer waypoints")
