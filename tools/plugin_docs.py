#!/usr/bin/python3
"""Regenerates (or, with --check, verifies) the parts of the docs made from plugin schemas:
docs/plugins.md and the plugin $defs of docs/scene.schema.json.

Usage: plugin_docs.py GLINT_BINARY SOURCE_DIR [--check]
"""
import json
import os
import pathlib
import subprocess
import sys

PLUGIN_KINDS = ("material", "light", "texture", "integrator")


def run(binary, *args):
    env = {k: v for k, v in os.environ.items() if k != "GLINT_PLUGIN_PATH"}
    return subprocess.run([binary, "plugins", *args], check=True, capture_output=True, text=True,
                          env=env).stdout


KEYED = {
    "title": "Keyframed value",
    "description": "An animated value: {keys: {FRAME: VALUE, ...}, interpolation: linear|smooth}; "
                   "evaluated for the frame being rendered (docs/scene-format.md, Animation).",
    "type": "object",
    "required": ["keys"],
    "additionalProperties": False,
    "properties": {
        "keys": {"type": "object", "minProperties": 1,
                 "patternProperties": {"^-?[0-9]+(\\.[0-9]+)?$": {}},
                 "additionalProperties": False},
        "interpolation": {"enum": ["linear", "smooth"], "default": "linear"},
    },
}
VALUE_DEFS = ("number", "vec3", "point", "direction", "color")


def keyed(sub):
    return {"anyOf": [sub, {"$ref": "#/$defs/keyed"}]}


def is_numeric(sub):
    if not isinstance(sub, dict) or "anyOf" in sub:
        return False
    if sub.get("type") in ("number", "integer"):
        return True
    if sub.get("type") == "array" and isinstance(sub.get("items"), dict):
        items = sub["items"]
        return items.get("type") == "number" or items.get("$ref") == "#/$defs/number"
    return "oneOf" in sub and any(isinstance(o, dict) and o.get("type") == "number"
                                  for o in sub["oneOf"])


def allow_keyed_values(schema):
    """Every number, vector and colour may be keyframed: wraps the value definitions and every
    numeric property in anyOf [value, keyed]. Idempotent."""
    defs = schema["$defs"]
    defs["keyed"] = KEYED
    for name in VALUE_DEFS:
        if name in defs and "anyOf" not in defs[name]:
            inner = defs[name]
            defs[name + "_value"] = inner
            defs[name] = {"title": inner.get("title", name), "description": inner.get("description", ""),
                          "anyOf": [{"$ref": f"#/$defs/{name}_value"}, {"$ref": "#/$defs/keyed"}]}
    def walk(node):
        if isinstance(node, dict):
            props = node.get("properties")
            if isinstance(props, dict):
                for key, sub in props.items():
                    if is_numeric(sub):
                        props[key] = keyed(sub)
            for key, value in node.items():
                if key != "keyed":
                    walk(value)
        elif isinstance(node, list):
            for value in node:
                walk(value)
    walk(defs)
    walk(schema.get("properties", {}))


def main() -> int:
    binary, source = sys.argv[1], pathlib.Path(sys.argv[2])
    check = "--check" in sys.argv[3:]
    markdown = run(binary, "--markdown")
    generated = json.loads(run(binary, "--schema"))

    schema_path = source / "docs" / "scene.schema.json"
    schema = json.loads(schema_path.read_text())
    defs = schema["$defs"]
    for key in list(defs):
        if key in PLUGIN_KINDS or any(key.endswith("_" + k) for k in PLUGIN_KINDS):
            del defs[key]
    defs.update(generated)
    allow_keyed_values(schema)
    schema["$defs"] = dict(sorted(schema["$defs"].items()))  # stable text, whatever the order
    schema_text = json.dumps(schema, indent=2, ensure_ascii=False) + "\n"

    outputs = {source / "docs" / "plugins.md": markdown, schema_path: schema_text}
    stale = [str(p) for p, text in outputs.items() if not p.exists() or p.read_text() != text]
    if check:
        for p in stale:
            print(f"{p}: stale; run tools/dev docs")
        print(f"{len(outputs) - len(stale)} passed, {len(stale)} failed")
        return 1 if stale else 0
    for p, text in outputs.items():
        p.write_text(text)
        print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
