#!/usr/bin/python3
"""Every YAML snippet of README.md and docs/*.md passes `glint check` (issue 17, deliverable 6).

A snippet is the text of a ```yaml fence. How it is checked:
  - a map with a `glint:` key is a whole scene and is checked as written;
  - any other map is a fragment: its sections are laid over a small base scene (maps such as
    `materials:` and `definitions:` are merged into the base's, everything else replaces the
    base's section), so a fragment may use the base's materials and definitions (BASE below);
  - a list is a list of shapes and replaces the base's `shapes:`.
A comment line `<!-- docs-check: ... -->` right above the fence changes that:
  - `under KEY`: the snippet is an entry of the map KEY (e.g. `under materials` for an indented
    material written on its own);
  - `in-shape`: the snippet's keys belong to a shape (e.g. a `transform:` list);
  - `skip: REASON`: not checked, for snippets that need files of the reader's project; the reason
    is required and printed.
A snippet with no YAML content (comments only) is reported and not checked. A new snippet that
is not a valid scene fragment fails this test until the docs or the code are fixed.

Usage: docs_snippets_test.py SOURCE_DIR GLINT WORK_DIR
"""
import copy
import pathlib
import re
import shutil
import subprocess
import sys

import yaml

BASE = {
    "glint": 1,
    "image": {"resolution": [8, 6]},
    "camera": {"position": [0, 1.6, 6], "look_at": [0, 0.8, 0], "fov": 40},
    "materials": {
        "floor": {"type": "hall", "color": 0.7},
        "red": {"type": "hall", "color": [0.8, 0.15, 0.1]},
        "gold": {"type": "hall", "preset": "metal"},
        "lamp": {"type": "hall", "color": 1},
    },
    "definitions": {"pebble": {"type": "sphere", "radius": 0.25, "material": "red"}},
    "shapes": [{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "red"}],
    "lights": [{"type": "point", "position": [-4, 6, 5], "intensity": 0.9}],
}
MERGED_SECTIONS = {"materials", "definitions"}
FENCE = re.compile(r"^```yaml\s*$")
MARKER = re.compile(r"^<!--\s*docs-check:\s*(.*?)\s*-->\s*$")


def snippets(path):
    """(line of the fence, text, marker or None) for every ```yaml fence of a Markdown file."""
    lines = path.read_text(encoding="utf-8").splitlines()
    i = 0
    while i < len(lines):
        if FENCE.match(lines[i]):
            marker = MARKER.match(lines[i - 1]) if i > 0 else None
            start = i + 1
            j = start
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            yield start, "\n".join(lines[start:j]) + "\n", marker.group(1) if marker else None
            i = j
        i += 1


def scene_for(text, marker):
    """The scene to check for a snippet, or None when it holds no YAML content."""
    if marker and marker.startswith("under "):
        data = yaml.safe_load(marker[len("under "):] + ":\n" + text)
    else:
        data = yaml.safe_load(text)
    if data is None:
        return None
    scene = copy.deepcopy(BASE)
    if marker == "in-shape":
        scene["shapes"][0].update(data)
        return scene
    if isinstance(data, list):
        scene["shapes"] = data
        return scene
    if isinstance(data, dict) and "glint" in data:
        return data
    for key, value in data.items():
        if key in MERGED_SECTIONS and isinstance(value, dict):
            scene[key].update(value)
        else:
            scene[key] = value
    return scene


def main():
    source, glint, work = pathlib.Path(sys.argv[1]), sys.argv[2], pathlib.Path(sys.argv[3])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    documents = [source / "README.md"] + sorted((source / "docs").glob("*.md"))
    checked = skipped = empty = 0
    failures = []
    for doc in documents:
        for line, text, marker in snippets(doc):
            where = f"{doc.relative_to(source)}:{line}"
            if marker is not None and marker.startswith("skip"):
                reason = marker.partition(":")[2].strip()
                if not reason:
                    failures.append(f"{where}: `docs-check: skip` needs a reason")
                else:
                    print(f"{where}: skipped: {reason}")
                    skipped += 1
                continue
            # Duplicate keys and other YAML faults are glint's to report (with line:col), so a
            # whole scene is handed over as written, not re-serialised.
            try:
                scene = scene_for(text, marker)
            except yaml.YAMLError as error:
                failures.append(f"{where}: not YAML: {error}")
                continue
            if scene is None:
                print(f"{where}: no YAML content (comments only)")
                empty += 1
                continue
            file = work / f"snippet-{checked:03d}.yaml"
            whole = isinstance(yaml.safe_load(text), dict) and "glint" in yaml.safe_load(text)
            file.write_text(text if whole else yaml.safe_dump(scene, sort_keys=False),
                            encoding="utf-8")
            checked += 1
            result = subprocess.run([glint, "check", str(file), "-q"],
                                    capture_output=True, text=True)
            if result.returncode != 0:
                failures.append(f"{where}: glint check exit {result.returncode}:\n"
                                f"{result.stderr.strip()}\n--- snippet ---\n{text}")
            duplicate = duplicate_key(text)
            if duplicate:
                failures.append(f"{where}: {duplicate}")
    print(f"{checked} snippets checked, {skipped} skipped with a reason, {empty} without content")
    for failure in failures:
        print("FAIL " + failure, file=sys.stderr)
    return 1 if failures or checked == 0 else 0


def duplicate_key(text):
    """The first key written twice in one map of the snippet (YAML 1.2 forbids it; glint
    refuses it, but a fragment is re-serialised over the base, which would hide it)."""

    class Strict(yaml.SafeLoader):
        pass

    def construct_mapping(loader, node, deep=False):
        seen = {}
        for key_node, _ in node.value:
            key = loader.construct_object(key_node, deep=deep)
            if key in seen:
                return f"key {key!r} written twice (line {seen[key] + 1} and {key_node.start_mark.line + 1} of the snippet)"
            seen[key] = key_node.start_mark.line
        return None

    class Found(Exception):
        pass

    def check(loader, node):
        message = construct_mapping(loader, node)
        if message:
            raise Found(message)
        return yaml.SafeLoader.construct_mapping(loader, node)

    Strict.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, check)
    try:
        yaml.load(text, Loader=Strict)
    except Found as found:
        return str(found)
    except yaml.YAMLError:
        return None
    return None


if __name__ == "__main__":
    sys.exit(main())
