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
