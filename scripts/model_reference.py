#!/usr/bin/env python3
"""The reference of every key of the model format (docs/reference/model.md), from the JSON
Schema that the loader's key tables make (`torsion-sim --schema`): the same declarations the
loader reads by, so the reference cannot say other than the loader does. reference_docs.py
writes and checks the file; alone:

    build/apps/torsion-sim --schema | scripts/model_reference.py

A key without a description in its declaration is an error (the keys named).
"""
import json
import sys

NAME_PATTERN = "^[A-Za-z_][A-Za-z0-9_]*$"

HEADER = """\
# Model file reference

Every key of the model format (`format: 1`): its type, whether it must be given, its default,
its limits and its meaning with its unit. Generated from the loader's own key tables by
`scripts/reference_docs.py build` (a test fails when this file is stale): do not edit it by
hand. How to write a model is in the [guide](../guide/model-file.md).

In a path, `NAME` is a name you choose (letters, digits, `_`) and `[]` an element of a list. A
*value* is a number or the name of a parameter (`parameters`, `design`). The loader checks more
than a table can say (names that must exist, one key of two, limits that depend on other keys)
and stops at the first problem with `file:line:col: key.path: what is wrong`.
"""


def is_name(node):
    return node.get("type") == "string" and node.get("pattern") == NAME_PATTERN


def is_value(node):
    options = node.get("anyOf", [])
    return (len(options) == 2 and options[0].get("type") == "number" and is_name(options[1]))


def limits(node):
    parts = []
    if "minimum" in node:
        parts.append(f">= {node['minimum']}")
    if "exclusiveMinimum" in node:
        parts.append(f"> {node['exclusiveMinimum']}")
    if "maximum" in node:
        parts.append(f"<= {node['maximum']}")
    if "exclusiveMaximum" in node:
        parts.append(f"< {node['exclusiveMaximum']}")
    if node.get("multipleOf") == 2:
        parts.append("even")
    if "minItems" in node and "maxItems" in node and node["minItems"] == node["maxItems"]:
        parts.append(f"{node['minItems']} items")
    else:
        if node.get("minItems", 0) == 1 and "maxItems" not in node:
            parts.append("not empty")
        elif node.get("minItems", 0) > 1:
            parts.append(f"at least {node['minItems']} items")
        if "maxItems" in node:
            parts.append(f"at most {node['maxItems']} items")
    if "pattern" in node and not is_name(node):
        parts.append(f"matches `{node['pattern']}`")
    if node.get("minLength", 0) > 0:
        parts.append("not empty")
    items = node.get("items")
    if isinstance(items, dict):
        inner = limits(items)
        if inner:
            parts.append("each " + inner)
    return ", ".join(parts)


def type_text(node):
    if is_value(node):
        return "value"
    options = node.get("anyOf")
    if options and is_value(options[0]) and len(options) == 2:
        return "value or `{table: [[rpm, value], …]}`"
    if "const" in node:
        return f"`{json.dumps(node['const'])}`"
    if "enum" in node:
        return " or ".join(f"`{v}`" for v in node["enum"])
    if "oneOf" in node:
        kinds = []
        for option in node["oneOf"]:
            law = option.get("properties", {}).get("law", {}).get("const")
            kinds.append(f"`law: {law}` block" if law else type_text(option))
        return " or ".join(kinds)
    if is_name(node):
        return "name"
    kind = node.get("type")
    if kind == "array":
        return "list of " + type_text(node["items"])
    if kind == "object":
        if "properties" in node and "additionalProperties" in node and node[
                "additionalProperties"] is False and node.get("maxProperties") == 1:
            return "one of " + ", ".join(f"`{{{k}: …}}`" for k in node["properties"])
        if "properties" in node:
            return "block"
        if isinstance(node.get("additionalProperties"), dict):
            inner = type_text(node["additionalProperties"])
            return "NAME: " + ("{" + inner + "}" if inner.startswith("NAME: ") else inner)
        return "mapping"
    return kind or "any"


class Reference:

    def __init__(self):
        self.rows = {}  # top-level key → rows
        self.undocumented = []

    def row(self, section, path, node, required):
        doc = node.get("description")
        if doc is None:
            self.undocumented.append(path)
            doc = ""
        default = json.dumps(node["default"], ensure_ascii=False) if "default" in node else ""
        self.rows.setdefault(section, []).append(
            (path, type_text(node), "yes" if required else "", default, limits(node), doc))

    def block(self, section, prefix, node, variant=""):
        required = set(node.get("required", []))
        for key, child in node.get("properties", {}).items():
            path = f"{prefix}.{key}" if prefix else key
            self.key(section or key, path + variant, child, key in required)

    def key(self, section, path, node, required):
        self.row(section, path, node, required)
        self.children(section, path, node)

    def children(self, section, path, node):
        if "properties" in node and node.get("maxProperties") != 1:
            self.block(section, path, node)
        values = node.get("additionalProperties")
        if isinstance(values, dict):
            if "properties" in values:
                self.block(section, path + ".NAME", values)
            elif isinstance(values.get("additionalProperties"), dict):
                self.children(section, path + ".NAME", values)
        items = node.get("items")
        if isinstance(items, dict) and "properties" in items:
            self.block(section, path + "[]", items)
        for option in node.get("oneOf", []):
            law = option.get("properties", {}).get("law", {}).get("const")
            if law:
                self.block(section, path, option, f" ({law})")


def cell(text):
    # GitHub's tables split at a bare | even inside `code`.
    return text.replace("|", "\\|")


class Undocumented(Exception):
    pass


def model_reference(schema):
    """The Markdown of docs/reference/model.md from the model format's JSON Schema."""
    reference = Reference()
    reference.block("", "", schema)
    if reference.undocumented:
        raise Undocumented("keys without a description in their declaration (model_io.cpp, the "
                           "options' Fields()):\n  " + "\n  ".join(reference.undocumented))
    out = [HEADER]
    required = set(schema.get("required", []))
    out.append("## The top-level keys\n")
    out.append("| key | type | required | meaning |")
    out.append("|---|---|---|---|")
    for key, node in schema["properties"].items():
        link = f"[`{key}`](#{key})" if len(reference.rows[key]) > 1 else f"`{key}`"
        out.append(f"| {link} | {cell(type_text(node))} | "
                   f"{'yes' if key in required else ''} | {cell(node['description'])} |")
    for key in schema["properties"]:
        rows = reference.rows[key]
        if len(rows) == 1:
            continue  # the table above says all
        out.append(f"\n## {key}\n")
        out.append("| key | type | required | default | limits | meaning |")
        out.append("|---|---|---|---|---|---|")
        for path, kind, req, default, limit, doc in rows:
            out.append(f"| `{path}` | {cell(kind)} | {req} | {cell(default and '`' + default + '`')}"
                       f" | {cell(limit)} | {cell(doc)} |")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    try:
        sys.stdout.write(model_reference(json.load(sys.stdin)))
    except Undocumented as e:
        sys.exit(str(e))
