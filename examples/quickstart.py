"""Quick start: plan one tool-extraction problem, check it, save it, write a playback page.

    python examples/quickstart.py [--seed 3] [--out out/]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import ccdrake
from ccdrake.viz import export_html


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("--out", default="out")
    ap.add_argument("--no-html", action="store_true")
    args = ap.parse_args(argv)

    scene = ccdrake.load_scene("tool-extraction", seed=args.seed)
    result = ccdrake.plan(scene)  # Algorithm 2, then the independent validator
    print(result.summary())
    for stage in result.stages:
        print(f"  {stage.label:<12}  alpha {stage.alpha:.3f}  "
              f"{stage.status:<24} {stage.iterations:3d} it  {stage.time:.2f} s")

    out = Path(args.out)
    result.save(out / "result.json")  # the scene is embedded: `ccdrake validate` needs nothing else
    check = ccdrake.validate(scene, result.path)  # the same check plan() made, run again
    print("independent check:", check.summary())
    if not args.no_html:
        export_html(scene, result.path, out / "playback.html", stages=result.stages)
        print("open", out / "playback.html")
    return 0 if result.success else 1


if __name__ == "__main__":
    raise SystemExit(main())
