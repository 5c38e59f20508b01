#!/usr/bin/python3
"""Validates every scene file under a folder against docs/scene.schema.json.

Usage: check_schema.py SCHEMA FOLDER. Files under a folder named "bad" are malformed on purpose
and skipped. Prints one line per file and a closing "N passed, N failed" line.
"""
import json
import pathlib
import sys

import jsonschema
import yaml


def json_keys(node):
    """YAML allows numbers as map keys (animation keys: {1: 40}); JSON, and so the schema, has
    only string keys."""
    if isinstance(node, dict):
        return {str(k): json_keys(v) for k, v in node.items()}
    if isinstance(node, list):
        return [json_keys(v) for v in node]
    return node


def main() -> int:
    schema = json.loads(pathlib.Path(sys.argv[1]).read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    passed = failed = 0
    for path in sorted(pathlib.Path(sys.argv[2]).rglob("*")):
        if path.suffix not in (".yaml", ".yml", ".json") or "bad" in path.parts:
            continue
        document = json_keys(yaml.safe_load(path.read_text()))
        errors = sorted(validator.iter_errors(document), key=lambda e: list(e.path))
        if errors:
            failed += 1
            for e in errors:
                print(f"{path}: {'/'.join(map(str, e.path))}: {e.message}")
        else:
            passed += 1
            print(f"{path}: ok")
    print(f"{passed} passed, {failed} failed")
    return 1 if failed or passed == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
