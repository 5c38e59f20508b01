#!/usr/bin/env python3
"""Render Khronos glTF sample models on their own and print the docs/gltf.md table rows.

usage: tools/gltf_samples.py GLINT SAMPLES_DIR OUT_DIR [--size 320] [--notes NOTES] [MODEL ...]

SAMPLES_DIR is a glTF-Sample-Models checkout's 2.0/ folder (<Model>/glTF-Binary/*.glb,
<Model>/glTF/*.gltf, <Model>/glTF-Embedded/*.gltf, <Model>/screenshot/). Each model is rendered
with `GLINT render FILE -o OUT_DIR/<Model>.png --width S --height S` under `/usr/bin/time -f
"%e %M"` (wall seconds, peak resident KiB), and OUT_DIR/<Model>.cmp.png puts the render next to
the model's screenshot (oiiotool) for looking at them side by side. NOTES is a text file of
`Model: result` lines (what was seen), merged into the table's result column. The models are
not part of the repository (their licences vary); the tests do not use them.
"""
import argparse
import pathlib
import subprocess
import sys

VARIANTS = [("glTF-Binary", "*.glb"), ("glTF", "*.gltf"), ("glTF-Embedded", "*.gltf")]


def model_files(folder):
    """The model's files in order of preference (a variant whose buffers or images are absent,
    being 4 MiB or more, fails with exit 3 and the next one is tried)."""
    found = []
    for variant, pattern in VARIANTS:
        for f in sorted((folder / variant).glob(pattern))[:1]:
            found.append((variant, f))
    return found


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("glint")
    ap.add_argument("samples", type=pathlib.Path)
    ap.add_argument("out", type=pathlib.Path)
    ap.add_argument("--size", type=int, default=320)
    ap.add_argument("--notes", type=pathlib.Path)
    ap.add_argument("models", nargs="*")
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    notes = {}
    if a.notes and a.notes.exists():
        for line in a.notes.read_text().splitlines():
            if ":" in line:
                k, v = line.split(":", 1)
                notes[k.strip()] = v.strip()
    names = a.models or sorted(p.name for p in a.samples.iterdir() if p.is_dir())
    print("| model | file | result | exit | time (s) | peak memory (MiB) |")
    print("|---|---|---|---|---|---|")
    for name in names:
        files = model_files(a.samples / name)
        if not files:
            print(f"| {name} | — | no glTF file (absent: 4 MiB or more) | — | — | — |")
            continue
        png = a.out / f"{name}.png"
        for variant, f in files:
            cmd = ["/usr/bin/time", "-f", "%e %M", a.glint, "render", str(f), "-o", str(png),
                   "--width", str(a.size), "--height", str(a.size), "-q"]
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode != 3:
                break
        lines = r.stderr.strip().splitlines()
        seconds, kib = lines[-1].split() if lines else ("?", "0")
        (a.out / f"{name}.log").write_text(r.stderr)
        shots = sorted((a.samples / name / "screenshot").glob("screenshot.*"))
        if png.exists() and shots:
            subprocess.run(["oiiotool", str(png), "--ch", "R,G,B", str(shots[0]), "--ch",
                            "R,G,B", "--resize", f"{a.size}x{a.size}", "--mosaic", "2x1", "-o",
                            str(a.out / f"{name}.cmp.png")], capture_output=True)
        code = r.returncode
        result = notes.get(name, "" if code == 0 else (lines[0][:120] if lines else ""))
        print(f"| {name} | {variant}/{f.name} | {result} | {code} | {seconds} | "
              f"{int(kib) / 1024:.0f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
