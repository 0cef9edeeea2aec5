#!/usr/bin/env python3
"""Runs the shell blocks of the documentation marked runnable (an HTML comment
`<!-- runnable -->` on the line before a ```sh block) in README.md and docs/guide/*.md, so no
page drifts from the code. Each page's blocks run in order, in a fresh folder of their own, with
`build`, `models`, `scripts` and `examples` linked to this build and checkout: a page's commands
read as a user types them from the repository's top. A block fails on its first failing
command (bash -e); the test names the page, the block's line and its output.

    tests/docs_blocks_test.py BUILD_DIR SOURCE_DIR
"""
import os
import pathlib
import re
import subprocess
import sys
import tempfile

BLOCK = re.compile(r"^<!-- runnable -->\n```sh\n(.*?)^```", re.S | re.M)
TIMEOUT_S = 300


def blocks(page):
    text = page.read_text()
    for match in BLOCK.finditer(text):
        yield text.count("\n", 0, match.start()) + 2, match.group(1)


def main():
    build, source = (pathlib.Path(p).resolve() for p in sys.argv[1:3])
    pages = [source / "README.md", *sorted((source / "docs" / "guide").glob("*.md"))]
    env = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/tmp"), "LANG": "C.UTF-8"}
    failures, count = [], 0
    for page in pages:
        found = list(blocks(page))
        if not found:
            continue
        with tempfile.TemporaryDirectory(prefix="docs_blocks_") as folder:
            for name in ("models", "scripts", "examples"):
                os.symlink(source / name, pathlib.Path(folder) / name)
            os.symlink(build, pathlib.Path(folder) / "build")
            for line, script in found:
                count += 1
                where = f"{page.relative_to(source)}:{line}"
                try:
                    run = subprocess.run(["bash", "-e", "-c", script], cwd=folder, env=env,
                                         capture_output=True, text=True, timeout=TIMEOUT_S)
                    status, output = run.returncode, run.stdout + run.stderr
                except subprocess.TimeoutExpired:
                    status, output = "timeout", f"more than {TIMEOUT_S} s"
                print(f"{where}: {'ok' if status == 0 else 'FAILED'}")
                if status != 0:
                    failures.append(f"{where} (status {status}):\n{script}\n--- output:\n"
                                    f"{output[-3000:]}")
    if count == 0:
        sys.exit("no runnable blocks found")
    if failures:
        sys.exit("\n\n".join(failures))
    print(f"{count} runnable blocks ran")


if __name__ == "__main__":
    main()
