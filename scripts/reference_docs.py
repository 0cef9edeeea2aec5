#!/usr/bin/env python3
"""Writes docs/reference/model.md and docs/reference/cli.md from a build's own declarations:
the model format's JSON Schema (torsion-sim --schema, made from the loader's key tables) and
each program's option table (PROGRAM --options-markdown). With --check, writes nothing and
fails when a file differs from what the build makes (the staleness test).

    scripts/reference_docs.py build            # after adding a key or a flag
    scripts/reference_docs.py build --check
"""
import argparse
import difflib
import json
import pathlib
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from model_reference import Undocumented, model_reference  # noqa: E402

PROGRAMS = ["torsion-sim", "torsion-opt", "torsion-gsa", "torsion-fit"]

CLI_HEADER = """\
# Command-line reference

Every option of every program, in the order each program declares them. Generated from the
programs' own option tables by `scripts/reference_docs.py build` (a test fails when this file is
stale): do not edit it by hand. What the programs are for, and how they go together, is in the
[guide](../guide/programs.md). Every program exits with status 0 on success, 2 on a bad model
or option (a message names the file, line, column and key, or the flag), 1 on any other error.
"""


def run(program, *args):
    return subprocess.run([str(program), *args], check=True, capture_output=True,
                          text=True).stdout


def generate(build):
    apps = build / "apps"
    model = model_reference(json.loads(run(apps / "torsion-sim", "--schema")))
    cli = CLI_HEADER + "".join("\n" + run(apps / p, "--options-markdown") for p in PROGRAMS)
    return {"model.md": model, "cli.md": cli}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build", type=pathlib.Path, help="the build folder (holds apps/)")
    parser.add_argument("--check", action="store_true", help="compare, write nothing")
    parser.add_argument("--docs", type=pathlib.Path,
                        default=pathlib.Path(__file__).resolve().parent.parent / "docs",
                        help="the docs folder (default: the repository's)")
    args = parser.parse_args()
    try:
        files = generate(args.build)
    except Undocumented as e:
        sys.exit(str(e))
    stale = []
    for name, text in files.items():
        path = args.docs / "reference" / name
        old = path.read_text() if path.exists() else ""
        if old == text:
            continue
        if args.check:
            stale.append(name)
            sys.stdout.writelines(difflib.unified_diff(old.splitlines(True), text.splitlines(True),
                                                       str(path), "generated", n=1))
        else:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
            print(f"wrote {path}")
    if stale:
        sys.exit(f"stale: docs/reference/{', docs/reference/'.join(stale)} — a key or flag changed "
                 f"without the reference: run scripts/reference_docs.py {args.build}")


if __name__ == "__main__":
    main()
