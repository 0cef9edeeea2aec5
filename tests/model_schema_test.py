#!/usr/bin/python3
"""The JSON Schema of the model format (torsion-sim --schema, docs/model.schema.json): the copy
in docs/ is current, every shipped model validates, and malformed models fail at the key the
strict loader names.  Usage: model_schema_test.py TORSION_SIM MODELS_DIR SCHEMA_COPY"""
import json
import re
import subprocess
import sys

import jsonschema
import yaml

sim, models_dir, copy = sys.argv[1:4]

# YAML 1.2, as the loader (yaml-cpp) and editors read it: PyYAML reads YAML 1.1, where `on` is
# true and "1e5" a string.
class loader(yaml.SafeLoader):
    pass


loader.yaml_implicit_resolvers = {
    first: [r for r in resolvers if r[0] != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()}
loader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(true|True|TRUE|false|False|FALSE)$"), list("tTfF"))
loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$"), list("-+0123456789."))

schema_text = subprocess.run([sim, "--schema"], check=True, capture_output=True, text=True).stdout
assert open(copy).read() == schema_text, "docs/model.schema.json is stale: regenerate it with torsion-sim --schema"
schema = json.loads(schema_text)
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)

shipped = ["psptsTMF", "psptTMF", "pstsTMF", "ptsTMF", "DMF"]
for name in shipped:
    model = yaml.load(open(f"{models_dir}/{name}.yaml"), Loader=loader)
    errors = list(validator.iter_errors(model))
    assert not errors, (name, [e.message for e in errors])

# Malformed variants of psptsTMF (as in model_io_test): each fails, at the key the loader names.
base = open(f"{models_dir}/psptsTMF.yaml").read()
cases = [
    ("misspelled key", "stiffness: k_ps", "stifness: k_ps", "couplings.ps"),
    ("missing key", "{between: [p, s], ", "{", "couplings.ps"),
    ("unknown top-level key", "format: 1", "format: 1\ncolour: red", ""),
    ("wrong type", "points: 141", "points: many", "speeds.points"),
    ("fractional count", "points: 141", "points: 1.5", "speeds.points"),
    ("bad protocol", "kind: transient", "kind: periodic", "protocol.kind"),
    ("bad name", "p: {inertia: J_p}", "p: [J_p]", "nodes.p"),
    ("bounds of three", "bounds: [0.2, 2.4]", "bounds: [0.2, 1, 2.4]", "design.J_p.bounds"),
    ("unknown study key", "refine: {method: slsqp}", "refine: {method: slsqp, steps: 3}", "study.refine"),
    ("bad colour", "colour: '#d62728'", "colour: '#d6272'", "study.report.colour"),
]
for what, old, new, where in cases:
    assert old in base, what
    model = yaml.load(base.replace(old, new, 1), Loader=loader)
    errors = list(validator.iter_errors(model))
    assert errors, f"{what}: the schema accepts it"
    paths = {".".join(str(p) for p in e.absolute_path) for e in errors}
    assert where in paths, (what, paths)
print(f"schema: {len(shipped)} shipped models valid, {len(cases)} malformed variants refused at their key")
