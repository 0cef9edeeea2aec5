#!/usr/bin/env python3
"""Every relative link of the documentation (README.md, docs/**/*.md) leads somewhere: to a file
of the checkout and, with `#anchor`, to a heading of that page (GitHub's anchors: lower case,
punctuation dropped, spaces as '-').

    tests/docs_links_test.py SOURCE_DIR
"""
import pathlib
import re
import sys

LINK = re.compile(r"\]\(([^)\s]+)\)")
FENCE = re.compile(r"^```.*?^```", re.S | re.M)


def anchors(page):
    text = FENCE.sub("", page.read_text())
    found = set()
    for heading in re.findall(r"^#{1,6} (.+)$", text, re.M):
        slug = re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")
        found.add(slug)
    return found


def main():
    source = pathlib.Path(sys.argv[1]).resolve()
    pages = [source / "README.md", *sorted((source / "docs").rglob("*.md"))]
    broken = []
    for page in pages:
        text = FENCE.sub("", page.read_text())
        for target in LINK.findall(text):
            if re.match(r"[a-z]+:", target):
                continue  # http:, https:, mailto:
            path, _, anchor = target.partition("#")
            goal = (page.parent / path).resolve() if path else page
            if not goal.exists():
                broken.append(f"{page.relative_to(source)}: {target}: no such file")
            elif anchor and goal.suffix == ".md" and anchor not in anchors(goal):
                broken.append(f"{page.relative_to(source)}: {target}: no such heading")
    if broken:
        sys.exit("\n".join(broken))
    print(f"{len(pages)} pages, every relative link resolves")


if __name__ == "__main__":
    main()
