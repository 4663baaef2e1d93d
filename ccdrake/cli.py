"""Command line: ``ccdrake <command> ...`` (also ``python -m ccdrake``).

The CLI only wires: it parses arguments, calls library functions and prints their results. Each
subcommand is one ``_add_<name>`` function (its arguments) and one ``_run_<name>`` function (its
action) registered in ``COMMANDS``. Exit codes: 0 success, 1 the plan failed or the path is
invalid, 2 bad input (a CcdrakeError, printed as one line on stderr, or an argparse usage error;
``plan`` checks its output files before planning), 3 the result could not be written after
planning (the message says where and why; a previous file is left intact), 130 interrupted
(Ctrl-C: ``plan`` saves the path so far with status INTERRUPTED).
"""

from __future__ import annotations

import argparse
import logging
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass

from ccdrake.errors import CcdrakeError

__all__ = ["COMMANDS", "Command", "build_parser", "main"]

EXIT_OK = 0
EXIT_INPUT = 2
EXIT_WRITE = 3
EXIT_INTERRUPTED = 130  # 128 + SIGINT, as shells report a Ctrl-C
EXIT_PIPE = 141  # 128 + SIGPIPE: the reader of stdout closed it (``| head``)


@dataclass(frozen=True)
class Command:
    """One subcommand: its help line, how it adds its arguments, and what it runs."""

    name: str
    help: str
    add_arguments: Callable[[argparse.ArgumentParser], None]
    run: Callable[[argparse.Namespace], int]


COMMANDS: dict[str, Command] = {}


def _register(name: str, help: str, add_arguments: Callable[[argparse.ArgumentParser], None]):
    def wrap(run: Callable[[argparse.Namespace], int]) -> Callable[[argparse.Namespace], int]:
        COMMANDS[name] = Command(name, help, add_arguments, run)
        return run

    return wrap


# ---------------------------------------------------------------------------- decompose
def _add_decompose(p: argparse.ArgumentParser) -> None:
    from ccdrake.geometry.decompose import DecompositionSettings

    d = DecompositionSettings()
    p.add_argument("mesh", metavar="MESH", help="triangle mesh file (OBJ, STL, PLY, ...)")
    p.add_argument("--out", metavar="DIR", help="write each convex piece as an OBJ file in DIR")
    p.add_argument("--threshold", type=float, default=d.threshold, metavar="T",
                   help=f"CoACD concavity threshold in (0, 1] (default {d.threshold})")
    p.add_argument("--max-convex-hull", type=int, default=d.max_convex_hull, metavar="N",
                   help="most pieces CoACD may return, -1 for no limit (default -1)")
    p.add_argument("--seed", type=int, default=d.seed, help=f"CoACD seed (default {d.seed})")
    p.add_argument("--scale", type=float, default=1.0,
                   help="uniform scale applied to the mesh, e.g. 0.001 for mm (default 1)")
    p.add_argument("--margin", type=float, default=d.piece_margin, metavar="M",
                   help="push every CoACD piece's faces outward by M metres (default 0)")
    p.add_argument("--tol", type=float, default=1e-9, metavar="M",
                   help="pieces within M metres intersect, for the graph (default 1e-9)")
    p.add_argument("--leaf-condition", choices=("nerve", "contractible", "paper"),
                   default="nerve", help="Condition 1 of Algorithm 1 (default nerve)")
    p.add_argument("--no-cache", action="store_true",
                   help="always run CoACD; do not read or write the decomposition cache")
    p.add_argument("--cache-dir", metavar="DIR",
                   help="decomposition cache folder (default $CCDRAKE_CACHE_DIR or "
                        "~/.cache/ccdrake/decompositions)")


@_register("decompose", "convex decomposition of a mesh and its leaf-set sequence",
           _add_decompose)
def _run_decompose(args: argparse.Namespace) -> int:
    from ccdrake.geometry.decompose import DecompositionSettings, decompose_mesh, write_obj
    from ccdrake.sequence import leaf_sequence

    settings = DecompositionSettings(threshold=args.threshold,
                                     max_convex_hull=args.max_convex_hull, seed=args.seed,
                                     piece_margin=args.margin, verbose=args.verbose)
    if args.cache_dir is not None:  # asked for by name: refuse it rather than ignore it
        _check_cache_dir(args.cache_dir)
    t0 = time.perf_counter()
    objects = decompose_mesh(args.mesh, settings, args.cache_dir, use_cache=not args.no_cache,
                             scale=args.scale)
    elapsed = time.perf_counter() - t0
    seq = leaf_sequence(objects, tol=args.tol, leaf_condition=args.leaf_condition)
    print(format_decomposition(args.mesh, objects, seq, elapsed))
    if args.out:
        paths = write_obj(objects, args.out)
        print(f"wrote {len(paths)} OBJ file(s) to {args.out}")
    return EXIT_OK


def _check_cache_dir(folder: str) -> None:
    """``--cache-dir`` must be a folder that exists or can be created."""
    from pathlib import Path

    from ccdrake.errors import ProblemError
    from ccdrake.io import check_writable

    p = Path(folder).expanduser()
    if p.exists() and not p.is_dir():
        raise ProblemError(f"--cache-dir {folder}: is a file, not a folder")
    try:
        check_writable(p / "probe", what="decomposition cache (--cache-dir)")
    except ProblemError as exc:
        raise ProblemError(f"--cache-dir {folder}: {exc}") from exc


def format_decomposition(mesh: str, objects, seq, seconds: float) -> str:
    """Readable report: pieces table, graph edges, V_init, leaf sets with their parents."""
    width = max([4, *(len(o.name) for o in objects)])
    lines = [f"{mesh}: {len(objects)} convex piece(s) in {seconds:.2f} s",
             "", "pieces:", f"  {'#':>4}  {'name':<{width}}  {'vertices':>8}  {'volume m^3':>11}"]
    lines += [f"  {i:>4}  {o.name:<{width}}  {len(o.vertices):>8}  {o.volume:>11.4e}"
              for i, o in enumerate(objects)]
    total = sum(o.volume for o in objects)
    lines.append(f"  {'':>4}  {'total':<{width}}  {'':>8}  {total:>11.4e}")
    edges = "  ".join(f"{i}-{j}" for i, j in seq.edges) or "(none)"
    lines += ["", f"intersection graph ({len(seq.edges)} edge(s)):", f"  {edges}"]
    lines += ["", f"initial set V_init ({len(seq.initial)}): "
              + (", ".join(str(i) for i in seq.initial) or "(empty)")]
    lines.append(f"leaf sets ({len(seq.leaf_sets)}, {seq.leaf_condition} condition), glued in "
                 "this order, piece <- parent:")
    if not seq.leaf_sets:
        lines.append("  (none)")
    for k, leaf in enumerate(seq.leaf_sets):
        lines.append(f"  {k + 1}: " + ", ".join(f"{j} <- {seq.parent[j]}" for j in leaf))
    return "\n".join(lines)


# ---------------------------------------------------------------------------- plan
EXIT_FAIL = 1


def _add_plan(p: argparse.ArgumentParser) -> None:
    p.add_argument("scene", metavar="SCENE",
                   help="scene YAML file, shipped example, generator name (e.g. tool-extraction), "
                        "a MoveIt PlanningScene YAML (with --request) or a MotionBenchMaker "
                        "folder (with --problem)")
    p.add_argument("--seed", type=int, default=None, help="generator seed (default: the generator's)")
    p.add_argument("--param", action="append", default=[], metavar="KEY=VALUE", dest="params",
                   help="generator parameter, e.g. --param cells=10 --param car=[0.3,0.15] "
                        "(values read as YAML; repeatable; generators only)")
    p.add_argument("--request", metavar="REQUEST",
                   help="MoveIt MotionPlanRequest YAML: SCENE is then a moveit_msgs/PlanningScene")
    p.add_argument("--problem", metavar="[FAMILY/]N",
                   help="problem number in a MotionBenchMaker folder SCENE, e.g. 3 or box_panda/3")
    p.add_argument("--safe-distance", type=float, default=None, metavar="M",
                   help="d_hat for a MoveIt problem, m (MoveIt files carry none; default 0.005)")
    p.add_argument("--out", metavar="RESULT", default="result.json",
                   help="result JSON to write, scene embedded (default result.json)")
    p.add_argument("--html", metavar="HTML", help="also write a static HTML playback of the path")
    p.add_argument("--no-interpolation", action="store_true",
                   help="all objects from the start (the paper's ablation)")
    p.add_argument("--waypoints", type=int, default=None, help="number of waypoints T (default 32)")
    p.add_argument("--time-limit", type=float, default=None, help="planner budget in s (default 120)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="overrides",
                   help="override a planner setting, e.g. --set waypoints=48 --set sqp.max_iter=50 "
                        "(values read as YAML; repeatable; see PlanSettings)")
    p.add_argument("--quiet", action="store_true", help="no per-stage progress lines")


def parse_overrides(items: list[str]) -> dict:
    """``["a=1", "sqp.max_iter=50"]`` -> ``{"a": 1, "sqp": {"max_iter": 50}}`` (values as YAML)."""
    import yaml

    from ccdrake.errors import SettingsError
    from ccdrake.scenes.yaml_io import parse_yaml_text

    out: dict = {}
    for item in items:
        key, sep, text = item.partition("=")
        if not sep or not key.strip():
            raise SettingsError(f"--set expects KEY=VALUE; got {item!r}")
        try:
            value = parse_yaml_text(text)
        except yaml.YAMLError as exc:
            raise SettingsError(f"--set {key}: value {text!r} is not valid YAML ({exc})") from exc
        node = out
        parts = key.strip().split(".")
        for part in parts[:-1]:
            node = node.setdefault(part, {})
            if not isinstance(node, dict):
                raise SettingsError(f"--set {key}: {part!r} is set both as a value and as a group")
        node[parts[-1]] = value
    return out


def parse_params(items: list[str]) -> dict:
    """``["cells=10", "car=[0.3, 0.15]"]`` -> ``{"cells": 10, "car": [0.3, 0.15]}`` (YAML values)."""
    import yaml

    from ccdrake.errors import ProblemError
    from ccdrake.scenes.yaml_io import parse_yaml_text

    out: dict = {}
    for item in items:
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep or not key.isidentifier():
            raise ProblemError(f"--param expects KEY=VALUE with KEY a parameter name; got {item!r}")
        try:
            out[key] = parse_yaml_text(text)
        except yaml.YAMLError as exc:
            raise ProblemError(f"--param {key}: value {text!r} is not valid YAML ({exc})") from exc
    return out


def _progress_printer(enabled: bool):
    if not enabled:
        return None

    def show(info: dict) -> None:
        if info["kind"] == "setup":  # the first line: within a second or two of the start
            print(f"  [{info['elapsed']:6.2f} s] set-up         {info['waypoints']} waypoints, "
                  f"{info['objects']} convex objects: {info['initial']} in V_init, "
                  f"{info['leaf_sets']} leaf set(s) to glue", file=sys.stderr, flush=True)
            return
        where = info["kind"] if info["leaf_set"] is None else f"leaf set {info['leaf_set'] + 1}"
        print(f"  [{info['elapsed']:6.2f} s] {where:<14} alpha {info['alpha']:.3f}  "
              f"{info['status']:<16} {info['iterations']:3d} it  violation {info['violation']:.1e}",
              file=sys.stderr, flush=True)

    return show


def _plan_scene(args: argparse.Namespace):
    """The MoveIt problem named by ``SCENE --request R`` or ``FOLDER --problem [FAMILY/]N``."""
    from pathlib import Path

    from ccdrake.errors import ProblemError
    from ccdrake.scenes.moveit import find_motionbenchmaker_problem, from_moveit

    kw = {} if args.safe_distance is None else {"safe_distance": args.safe_distance}
    if args.request and args.problem:
        raise ProblemError("--request and --problem exclude each other")
    if args.request:
        for f in (args.scene, args.request):
            if not Path(f).is_file():
                raise ProblemError(f"{f}: no such file")
        return from_moveit(args.scene, args.request, **kw)
    scene_file, request_file, name = find_motionbenchmaker_problem(args.scene, args.problem)
    return from_moveit(scene_file, request_file, name=name, **kw)


def _announce_compilation() -> None:
    """Say once on stderr when numba compiles ccdrake's kernels (the first run on a machine)."""
    from ccdrake._jit import on_compile

    on_compile(lambda msg: print(f"ccdrake: {msg}", file=sys.stderr, flush=True))


def _check_distinct_outputs(args: argparse.Namespace) -> None:
    """``--out`` and ``--html`` must not be an input file (the scene, the request) nor each
    other: writing one would destroy the other. Compared as resolved paths (links followed)."""
    import os

    from ccdrake.errors import ProblemError

    def real(p: str) -> str:
        return os.path.realpath(os.path.expanduser(p))

    inputs = {"SCENE": args.scene, "--request": args.request}
    outputs = {"--out": args.out, "--html": args.html}
    for oname, out in outputs.items():
        if not out:
            continue
        for iname, inp in inputs.items():
            if inp and os.path.isfile(inp) and real(inp) == real(out):
                raise ProblemError(f"{oname} {out}: is the input {iname} file; writing it would "
                                   f"destroy the input; choose another {oname}")
    if args.html and real(args.html) == real(args.out):
        raise ProblemError(f"--out and --html are the same file ({args.out}): the page would "
                           "replace the result; give them different names")


@_register("plan", "plan a path (Algorithm 2) and validate it; exit 0 only when valid", _add_plan)
def _run_plan(args: argparse.Namespace) -> int:
    from ccdrake.interrupt import stop_on_sigint
    from ccdrake.io import check_writable
    from ccdrake.planner import PlanSettings, plan
    from ccdrake.result import PlanStatus
    from ccdrake.scenes import load

    # Refuse unusable outputs now, not after minutes of planning.
    _check_distinct_outputs(args)
    check_writable(args.out, what="result file (--out)")
    if args.html:
        check_writable(args.html, what="HTML file (--html)")
    _announce_compilation()
    with stop_on_sigint():  # Ctrl-C: stop after the current QP, save the path so far
        scene = (_plan_scene(args) if (args.request or args.problem)
                 else load(args.scene, seed=args.seed, **parse_params(args.params)))
        kw = {"interpolation": not args.no_interpolation}
        if args.waypoints is not None:
            kw["waypoints"] = args.waypoints
        if args.time_limit is not None:
            kw["time_limit"] = args.time_limit
        settings = PlanSettings.from_dict(kw, source="command line")
        if args.overrides:
            settings = PlanSettings.from_dict(parse_overrides(args.overrides), base=settings,
                                              source="--set")
        result = plan(scene, settings, progress=_progress_printer(not args.quiet))
        try:
            out = result.save(args.out)
        except CcdrakeError as exc:
            print(f"ccdrake plan: error: {_one_line(exc)}", file=sys.stderr)
            print(f"{scene.name or args.scene}: {result.summary()} (NOT SAVED)")
            return EXIT_WRITE
        print(f"{scene.name or args.scene}: {result.summary()} -> {out}")
        if args.html and result.status == PlanStatus.INTERRUPTED:
            print(f"interrupted: no playback page written ({args.html})")
        elif args.html and result.path is not None:
            from ccdrake.viz import view_result

            try:
                view_result(result, html=args.html, wait=False)
            except CcdrakeError as exc:
                print(f"ccdrake plan: error: {_one_line(exc)}", file=sys.stderr)
                return EXIT_WRITE
            print(f"playback: {args.html}")
    if result.status == PlanStatus.INTERRUPTED:
        return EXIT_INTERRUPTED
    return EXIT_OK if result.success else EXIT_FAIL


# ---------------------------------------------------------------------------- validate
def _add_validate(p: argparse.ArgumentParser) -> None:
    p.add_argument("result", metavar="RESULT", help="result JSON written by `ccdrake plan`")
    p.add_argument("--step", type=float, default=0.002,
                   help="max motion of any robot point between checks, m (default 0.002)")
    p.add_argument("--no-end-check", action="store_true",
                   help="check only collisions and limits, not that the path starts at the "
                        "start and reaches the goal (for a partial path)")


@_register("validate", "independent dense check of a saved path; exit 0 when valid", _add_validate)
def _run_validate(args: argparse.Namespace) -> int:
    from ccdrake.errors import ProblemError
    from ccdrake.result import Result
    from ccdrake.validation import ValidationSettings, validate

    result = Result.load(args.result)
    if result.path is None:
        print(f"{args.result}: no path ({result.status.value}: {result.message})")
        return EXIT_FAIL
    settings = ValidationSettings(step=args.step)
    try:
        val = validate(result.scene_object(), result, settings=settings,
                       check_ends=not args.no_end_check)
    except ProblemError as exc:  # name the file in every message
        if args.result in str(exc):
            raise
        raise ProblemError(f"{args.result}: {exc}") from exc
    print(f"{args.result}: {val.summary()}")
    return EXIT_OK if val.valid else EXIT_FAIL


# ---------------------------------------------------------------------------- export-moveit
def _add_export_moveit(p: argparse.ArgumentParser) -> None:
    p.add_argument("result", metavar="RESULT", help="result JSON written by `ccdrake plan`")
    p.add_argument("out_dir", metavar="DIR", help="folder for sceneNNNN.yaml + requestNNNN.yaml")
    p.add_argument("--index", type=int, default=1, help="the NNNN of the file names (default 1)")
    p.add_argument("--allow-invalid", action="store_true",
                   help="export even when the saved path does not validate")
    p.add_argument("--pose-goal", action="store_true", help="write the goal as a MoveIt pose goal "
                   "(panda_hand at the final configuration: 1 cm box, 0.05 rad) instead of joints")


@_register("export-moveit", "write a result's scene and found final configuration as a MoveIt "
           "scene + request (MotionBenchMaker layout)", _add_export_moveit)
def _run_export_moveit(args: argparse.Namespace) -> int:
    from ccdrake.errors import ProblemError
    from ccdrake.result import Result
    from ccdrake.scenes.moveit_export import export_moveit
    from ccdrake.validation import validate

    result = Result.load(args.result)
    if result.path is None:
        raise ProblemError(f"{args.result}: key 'path': the result has no path "
                           f"({result.status.value}); nothing to export")
    scene = result.scene_object()
    if not args.allow_invalid:
        val = validate(scene, result.path)
        if not val.valid:
            raise ProblemError(f"{args.result}: the saved path does not validate, so its final "
                               f"configuration is no goal to hand on ({val.summary()}); pass "
                               "--allow-invalid to export it anyway")
    sp, rp = export_moveit(scene, result.path[-1], args.out_dir, args.index,
                           goal="pose" if args.pose_goal else "joint")
    print(f"wrote {sp} and {rp} (goal: the final configuration of {args.result}; safe distance "
          f"{scene.safe_distance} m is not part of MoveIt files)")
    return EXIT_OK


# ---------------------------------------------------------------------------- view
def _add_view(p: argparse.ArgumentParser) -> None:
    p.add_argument("result", metavar="RESULT", help="result JSON written by `ccdrake plan`")
    p.add_argument("--html", metavar="HTML", help="write a static HTML file instead of serving")
    p.add_argument("--no-interpolation", action="store_true",
                   help="play only the final path, not the continuation")


@_register("view", "play a saved path in Drake's meshcat (or write static HTML)", _add_view)
def _run_view(args: argparse.Namespace) -> int:
    from ccdrake.viz import view_result

    def announce(url: str) -> None:
        print(f"playback of {args.result}: open {url} in a browser (Open Controls -> "
              "Animations: play, pause, speed); press Ctrl-C here to stop", file=sys.stderr,
              flush=True)

    view_result(args.result, html=args.html, wait=args.html is None,
                show_interpolation=not args.no_interpolation, on_url=announce)
    if args.html:
        print(f"playback: {args.html}")
    return EXIT_OK


# ---------------------------------------------------------------------------- bench
def _add_bench(p: argparse.ArgumentParser) -> None:
    p.add_argument("suites", metavar="SUITE", nargs="+",
                   help="NAME:SEEDS of a scene generator (tool-extraction:0-29), a MotionBenchMaker "
                        "folder (optionally DIR:NUMBERS), a scene YAML or a shipped example; "
                        "`ccdrake bench report DIR` writes the report of a sweep folder")
    p.add_argument("--methods", default="ccdrake",
                   help="comma-separated: ccdrake, no-interpolation, ompl:<Planner>, kto, chomp "
                        "(default ccdrake)")
    p.add_argument("--timeout", type=float, default=10.0, metavar="S",
                   help="time limit per method and problem, s (default 10)")
    p.add_argument("--jobs", type=int, default=None, metavar="N",
                   help="local worker processes (default: the number of cores; 0: this process)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="run on a Dask distributed cluster, e.g. tcp://HOST:8786")
    p.add_argument("--out", metavar="DIR", default="bench-out",
                   help="folder of rows.jsonl, the report and the plots (default bench-out)")
    p.add_argument("--resume", action="store_true",
                   help="continue the sweep in DIR, skipping the runs already there")
    p.add_argument("--repeats", type=int, default=1, help="runs per problem and method (default 1)")
    p.add_argument("--seed", type=int, default=0, help="base seed of the runs (default 0)")
    p.add_argument("--set", action="append", default=[], metavar="FAMILY.KEY=VALUE",
                   dest="overrides",
                   help="a method setting, e.g. --set ompl.edge_step=0.005 --set chomp.waypoints=64 "
                        "--set ccdrake.waypoints=48 (repeatable)")
    p.add_argument("--no-plots", action="store_true", help="report tables only, no PNG plots")


@_register("bench", "benchmark sweeps against the paper's baselines; `bench report DIR`", _add_bench)
def _run_bench(args: argparse.Namespace) -> int:
    from ccdrake.bench.report import write_report

    if args.suites[0] == "report":
        if len(args.suites) != 2:
            from ccdrake.errors import SettingsError

            raise SettingsError("usage: ccdrake bench report DIR")
        paths = write_report(args.suites[1], plots=not args.no_plots)
        print(f"report: {paths['report']}; table: {paths['csv']}; {len(paths['plots'])} plot(s)")
        return EXIT_OK
    from ccdrake.bench.runner import BenchSettings, run_bench

    _announce_compilation()

    settings = BenchSettings(timeout=args.timeout, repeats=args.repeats, jobs=args.jobs,
                             scheduler=args.scheduler, seed=args.seed,
                             method_settings=parse_overrides(args.overrides), resume=args.resume)
    rows = run_bench(args.suites, args.methods.split(","), args.out, settings)
    paths = write_report(args.out, plots=not args.no_plots)
    ok = sum(1 for r in rows if r.get("success"))
    print(f"{len(rows)} row(s) in {args.out}, {ok} validated; report: {paths['report']}")
    return EXIT_OK


# ---------------------------------------------------------------------------- plumbing
class _StderrHandler(logging.StreamHandler):
    """Writes to whatever ``sys.stderr`` is at emit time (pytest swaps it per test)."""

    @property
    def stream(self):  # type: ignore[override]
        return sys.stderr

    @stream.setter
    def stream(self, value) -> None:
        """Ignored: the handler always writes to the current ``sys.stderr``."""


def _configure_logging(verbose: bool) -> Callable[[], None]:
    """Route ccdrake's log to stderr (DEBUG when verbose, else WARNING); returns the undo."""
    log = logging.getLogger("ccdrake")
    handler = _StderrHandler()
    handler.setFormatter(logging.Formatter("%(levelname)s %(name)s: %(message)s"))
    handler.setLevel(logging.DEBUG if verbose else logging.WARNING)
    old_level = log.level
    log.addHandler(handler)
    if verbose:
        log.setLevel(logging.DEBUG)

    def undo() -> None:  # main() may run many times in one process (tests, notebooks)
        log.removeHandler(handler)
        log.setLevel(old_level)

    return undo


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with one subparser per entry of ``COMMANDS``."""
    from ccdrake import __version__

    parser = argparse.ArgumentParser(
        prog="ccdrake",
        description="Narrow-passage path planning by collision constraint interpolation.",
    )
    parser.add_argument("--version", action="version", version=f"ccdrake {__version__}")
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("-v", "--verbose", action="store_true",
                        help="log progress (ccdrake and CoACD) to stderr")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for cmd in COMMANDS.values():
        p = sub.add_parser(cmd.name, help=cmd.help, description=cmd.help, parents=[common])
        cmd.add_arguments(p)
        p.set_defaults(_run=cmd.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the CLI on ``argv`` (default ``sys.argv[1:]``); returns the exit code."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help, --version, usage errors: keep main() returning
        return exc.code if isinstance(exc.code, int) else (EXIT_OK if exc.code is None else 2)
    undo_logging = _configure_logging(args.verbose)
    try:
        return int(args._run(args))
    except CcdrakeError as exc:
        print(f"ccdrake {args.command}: error: {_one_line(exc)}", file=sys.stderr)
        return EXIT_INPUT
    except KeyboardInterrupt:  # a second Ctrl-C during a plan, or one elsewhere
        print(f"ccdrake {args.command}: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except BrokenPipeError:  # `ccdrake validate R | head -c 10`: the reader left; stop quietly
        _silence_stdout()
        return EXIT_PIPE
    finally:
        undo_logging()


def _silence_stdout() -> None:
    """Point stdout at /dev/null so that the interpreter's final flush does not raise again."""
    import os

    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):  # no real stdout (pytest's capture)
        pass


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split())
