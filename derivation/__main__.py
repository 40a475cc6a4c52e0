"""``python -m derivation`` (or ``casadock regenerate``): write or check generated/."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from . import generate


def main(argv: list[str] | None = None, prog: str = "casadock regenerate") -> int:
    ap = argparse.ArgumentParser(
        prog=prog, description="Write (or --check) the generated CasADi modules. Without --links: "
        "every module committed in generated/.")
    ap.add_argument("--links", type=int, action="append", metavar="N",
                    help="chain modules for N probe links (repeatable)")
    ap.add_argument("--configuration", choices=generate.CONFIGURATIONS, action="append",
                    help="with --links: which chain configurations (default: "
                    + ", ".join(generate.COMMITTED_CONFIGURATIONS) + ")")
    ap.add_argument("--into", type=Path, default=generate.DEFAULT_TARGET,
                    help="target folder (default: %(default)s)")
    ap.add_argument("--check", action="store_true",
                    help="only compare; exit 1 with a summary when a module is stale")
    args = ap.parse_args(argv)
    if args.links:
        bad = [n for n in args.links if n < 1]
        if bad:
            print(f"{prog}: error: --links (number of probe links) must be >= 1, not {bad[0]}", file=sys.stderr)
            return 2
        configs = args.configuration or list(generate.COMMITTED_CONFIGURATIONS)
        targets = [generate.chain_target(c, n) for c in configs for n in args.links]
    else:
        if args.configuration:
            print(f"{prog}: error: --configuration needs --links", file=sys.stderr)
            return 2
        targets = generate.committed()
    stale = []
    for target in targets:
        t0 = time.perf_counter()
        if args.check:
            problem = generate.check(target, args.into)
            if problem:
                stale.append(problem)
            continue
        path = generate.write(target, args.into)
        print(f"wrote {path} ({time.perf_counter() - t0:.1f} s)")
    if stale:
        print("\n".join(stale), file=sys.stderr)
        print("fix with: casadock regenerate   (or, in the repository: python -m derivation)", file=sys.stderr)
        return 1
    if args.check:
        print(f"{len(targets)} generated modules are up to date in {args.into}")
    return 0


if __name__ == "__main__":
    sys.exit(main(prog="python -m derivation"))
