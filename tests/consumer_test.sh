#!/usr/bin/env bash
# The installed package works for an out-of-tree project: install this build into a temporary
# prefix, build examples/consumer against it, and compare its objectives with torsion-sim's.
# Arguments: the build folder, the source folder.
set -euo pipefail
build=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -x "$work/prefix/bin/torsion-opt"
test -f "$work/prefix/share/torsion/models/psptsTMF.yaml"
test -f "$work/prefix/include/torsion/evaluator.hpp"
cmake -S "$source/examples/consumer" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/consumer" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
model="$work/prefix/share/torsion/models/DMF.yaml"
"$work/consumer/evaluate_design" "$model" > "$work/consumer.txt"
"$work/prefix/bin/torsion-sim" "$model" --json 2> /dev/null | python3 -c '
import json, sys
for name, value in json.load(sys.stdin)["objectives"].items():
    print(name, repr(value))' > "$work/sim.txt"
# Same numbers: the consumer prints 17 significant digits, torsion-sim the shortest round trip.
python3 - "$work/consumer.txt" "$work/sim.txt" <<'PY'
import sys
a = [line.split() for line in open(sys.argv[1])]
b = [line.split() for line in open(sys.argv[2])]
assert [n for n, _ in a] == [n for n, _ in b], (a, b)
for (n, x), (_, y) in zip(a, b):
    assert float(x) == float(y), (n, x, y)
print("consumer and torsion-sim agree on", len(a), "objectives")
PY
# The Python module, when it was built: installed into the prefix's site-packages, it imports
# from there and gives the same numbers.
if [ -d "$build/python/torsion" ]; then
  site=$(find "$work/prefix" -path '*site-packages/torsion/__init__.py' -printf '%h\n' | head -1)
  test -n "$site" || { echo "the Python module was not installed"; exit 1; }
  PYTHONPATH=$(dirname "$site") /usr/bin/python3 - "$model" "$work/sim.txt" "$site" <<'PY'
import sys
import torsion
assert torsion.__file__.startswith(sys.argv[3]), torsion.__file__
ev = torsion.load(sys.argv[1]).evaluator()
expected = [line.split() for line in open(sys.argv[2])]
values = ev.evaluate(ev.nominal)
for (name, value), got in zip(expected, values):
    assert float(value) == got, (name, value, got)
print("the installed Python module agrees on", len(values), "objectives")
PY
fi
