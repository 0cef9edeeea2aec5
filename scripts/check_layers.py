#!/usr/bin/env python3
"""The library's rooms depend one way: fails (exit 1) on an include from a lower room to a higher.

    python3 scripts/check_layers.py

Rooms, lowest first: the folders of libtorsion/src/. A public header (include/torsion/X.hpp)
belongs to the room of its X.cpp, or to the room HEADERS_WITHOUT_SOURCE names.
"""
import os
import re
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "libtorsion")
ROOMS = ["core", "laws", "objectives", "model", "solvers", "solvers/linear", "solvers/nonlinear", "analyses",
         "calibration"]
HEADERS_WITHOUT_SOURCE = {"distributed": "core", "enum_names": "core", "parallel": "core",
                          "model_spec": "model", "signal_stats": "core"}
INCLUDE = re.compile(r'#include "(?:torsion/)?((?:[a-z_]+/)*)([a-z_]+)\.hpp"')


def main():
    room_of = dict(HEADERS_WITHOUT_SOURCE)  # a file's stem → its room
    files = []
    for room in ROOMS:
        folder = os.path.join(ROOT, "src", room)
        for name in sorted(os.listdir(folder)):
            path = os.path.join(folder, name)
            if os.path.isfile(path):
                room_of[os.path.splitext(name)[0]] = room
                files.append((path, room))
    for name in sorted(os.listdir(os.path.join(ROOT, "include", "torsion"))):
        stem = os.path.splitext(name)[0]
        if stem not in room_of:
            sys.exit(f"check_layers: include/torsion/{name} has no room: add it to "
                     "HEADERS_WITHOUT_SOURCE")
        files.append((os.path.join(ROOT, "include", "torsion", name), room_of[stem]))
    upward = []
    for path, room in files:
        for number, line in enumerate(open(path, encoding="utf-8"), 1):
            match = INCLUDE.match(line)
            if not match or match.group(2) not in room_of:
                continue
            target = room_of[match.group(2)]
            if ROOMS.index(target) > ROOMS.index(room):
                upward.append(f"{os.path.relpath(path, ROOT)}:{number}: {room} includes "
                              f"{match.group(2)}.hpp of {target}")
    for problem in upward:
        print(problem)
    print(f"check_layers: {len(files)} files, {len(upward)} upward includes")
    return 1 if upward else 0


if __name__ == "__main__":
    sys.exit(main())
