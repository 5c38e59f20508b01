#!/usr/bin/env python3
"""Which POV-Ray sample scenes glint reads, renders and matches (docs/povray-coverage.md).

usage: tools/pov_coverage.py GLINT OUT_DIR [--qa] [--width W --height H] [SCENE|DIR ...]

Without scene arguments it takes every .pov of Debian's povray-examples
(/usr/share/doc/povray/examples). For each scene it runs `glint check` (20 s limit) and records
whether it imports, or the first unsupported feature, or the SDL error. With --qa each scene
that imports is rendered by glint and by POV-Ray 3.7 at a small size and compared with
`glint diff` at the QA tolerance. Writes OUT_DIR/coverage.json and OUT_DIR/coverage.md.

An animation is read as its .ini says: when a .ini with the scene's stem lies beside it and sets
Final_Frame, both renderers get its frame range and clock range (Initial_Frame, Final_Frame,
Initial_Clock, Final_Clock; POV-Ray's defaults 1, 1, 0, 1 for the ones it leaves out) and render
only its first frame: glint with --frame, POV-Ray with +SF/+EF (reference manual §3.2.1.2-3,
"Internal Animation Loop", "Subsets of Animation Frames"). Other scenes are read at frame 0, clock
0, as glint and POV-Ray do without options.
"""
import argparse
import collections
import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

EXAMPLES = Path("/usr/share/doc/povray/examples")
FEATURE = re.compile(r"unsupported POV-Ray feature '([^']*)'")


def run(cmd, cwd=None, timeout=60):
    start = time.monotonic()
    try:
        p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout,
                           errors="replace")
        return p.returncode, p.stderr, time.monotonic() - start
    except subprocess.TimeoutExpired:
        return None, "timeout", time.monotonic() - start


def scenes(args):
    if not args:
        return sorted(EXAMPLES.rglob("*.pov"))
    out = []
    for a in args:
        p = Path(a)
        out += sorted(p.rglob("*.pov")) if p.is_dir() else [p]
    return out


def animation(scene):
    """The .ini's frame and clock range beside `scene` (same stem), or None for a still: a dict
    with initial_frame, final_frame, initial_clock, final_clock. Keys are case-insensitive and ';'
    starts a comment (reference manual §3.2.1 "INI files"). Cyclic_Animation=on is not read (no
    survey scene sets it; POV-Ray would then end the clock one frame early)."""
    ini = next((p for p in scene.parent.glob("*.ini")
                if p.stem.lower() == scene.stem.lower()), None)
    if ini is None:
        return None
    keys = {}
    for line in ini.read_text(errors="replace").splitlines():
        line = line.split(";")[0].strip()
        if "=" in line:
            k, v = line.split("=", 1)
            keys[k.strip().lower()] = v.strip()

    def number(key, default):
        try:
            return float(keys[key])
        except (KeyError, ValueError):
            return default

    final = number("final_frame", None)
    if final is None:
        return None  # e.g. portfolio/__empty.ini's "Final_Frame=" (a template)
    return {"initial_frame": int(number("initial_frame", 1)), "final_frame": int(final),
            "initial_clock": number("initial_clock", 0.0),
            "final_clock": number("final_clock", 1.0)}


def glint_frame_args(anim):
    if anim is None:
        return []
    return ["--frame", str(anim["initial_frame"]), "--initial-frame", str(anim["initial_frame"]),
            "--final-frame", str(anim["final_frame"]), "--initial-clock",
            repr(anim["initial_clock"]), "--final-clock", repr(anim["final_clock"])]


def povray_frame_args(anim):
    if anim is None:
        return []
    f = anim["initial_frame"]
    return [f"+KFI{f}", f"+KFF{anim['final_frame']}", f"+KI{anim['initial_clock']!r}",
            f"+KF{anim['final_clock']!r}", f"+SF{f}", f"+EF{f}"]


def povray_output(path, anim):
    """The file POV-Ray writes for +O`path`: in an animation the frame number, zero-padded to the
    digits of the final frame, goes before the extension (§3.2.1.2: +KFF100 writes file001.tga)."""
    if anim is None:
        return path
    digits = len(str(anim["final_frame"]))
    return path.with_name(f"{path.stem}{anim['initial_frame']:0{digits}d}{path.suffix}")


def classify(code, err):
    if code is None:
        # Slow, not stuck: the mesh_camera demos parse 307,200 macro iterations (POV-Ray 3.7
        # itself takes 190 s on meshcam_ortho_demo.pov; glint about 40 s on this machine).
        return "over 20 s", "no result within the survey's 20 s limit"
    if code == 0:
        return "imports", ""
    features = FEATURE.findall(err)
    if code == 2 and features:
        return "unsupported", features
    lines = [l for l in err.splitlines() if "error:" in l]
    first = lines[0] if lines else err.strip().splitlines()[-1] if err.strip() else ""
    if code >= 128 or code < 0:
        return "crash", f"exit {code}: {first}"
    return "error", f"exit {code}: {first}"


def qa(glint, scene, out, width, height, anim):
    name = re.sub(r"[^A-Za-z0-9]+", "_", str(scene.relative_to(EXAMPLES) if
                                               scene.is_relative_to(EXAMPLES) else scene.name))
    g_exr, p_exr = out / f"{name}.glint.exr", out / f"{name}.pov.exr"
    code, err, g_time = run([glint, "render", str(scene), "-o", str(g_exr), "--width",
                             str(width), "--height", str(height), "-q", "--progress", "none"] +
                            glint_frame_args(anim),
                            timeout=120)
    if code != 0:
        return {"qa": "glint failed", "detail": err.strip()[-300:]}
    for stale in {p_exr, povray_output(p_exr, anim)}:
        stale.unlink(missing_ok=True)
    code, err, p_time = run(["povray", f"+I{scene.name}", f"+O{p_exr}", f"+W{width}",
                             f"+H{height}", "-D", "-A", "-GA", "+FE", "-V"] +
                            povray_frame_args(anim), cwd=scene.parent, timeout=300)
    if anim is not None and povray_output(p_exr, anim).exists():
        povray_output(p_exr, anim).replace(p_exr)
    if code != 0 or not p_exr.exists():
        return {"qa": "povray failed", "glint_s": g_time, "detail": err.strip()[-300:]}
    code, out_text, _ = run([glint, "diff", str(g_exr), str(p_exr), "--json"], timeout=60)
    try:
        m = json.loads(subprocess.run([glint, "diff", str(g_exr), str(p_exr), "--json"],
                                      capture_output=True, text=True).stdout.replace(
                                          "1e999", "1e308"))
    except json.JSONDecodeError:
        return {"qa": "diff failed", "glint_s": g_time, "pov_s": p_time}
    # Display images and a heat map for the HTML report.
    for exr in (g_exr, p_exr):
        run([glint, "convert", str(exr), "-o", str(exr.with_suffix(".png")), "-q"])
    run([glint, "diff", str(g_exr), str(p_exr), "--heatmap", str(out / f"{name}.heat.png")])
    return {"qa": "pass" if m["pass"] else "fail", "glint_s": round(g_time, 3),
            "pov_s": round(p_time, 3), "rmse": m["rmse"], "fraction_over": m["fraction_over"],
            "max_abs": max(m["max_abs"]), "images": name}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("glint")
    ap.add_argument("out")
    ap.add_argument("--qa", action="store_true")
    ap.add_argument("--width", type=int, default=160)
    ap.add_argument("--height", type=int, default=120)
    ap.add_argument("scenes", nargs="*")
    a = ap.parse_intermixed_args()
    out = Path(a.out).resolve()  # POV-Ray runs in each scene's folder
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for scene in scenes(a.scenes):
        anim = animation(scene)
        code, err, seconds = run([a.glint, "check", str(scene), "-q"] + glint_frame_args(anim),
                                 timeout=20)
        status, detail = classify(code, err)
        row = {"scene": str(scene.relative_to(EXAMPLES) if scene.is_relative_to(EXAMPLES)
                            else scene), "status": status, "detail": detail,
               "check_s": round(seconds, 3)}
        if anim is not None:
            row["frame"] = anim["initial_frame"]
        if a.qa and status == "imports":
            row.update(qa(a.glint, scene, out, a.width, a.height, anim))
        rows.append(row)
        print(f"{row['scene']}: {status} {detail if isinstance(detail, str) else detail[0]}"
              f" {row.get('qa', '')}", flush=True)
    (out / "coverage.json").write_text(json.dumps(rows, indent=1))
    counts = collections.Counter(r["status"] for r in rows)
    first = collections.Counter(r["detail"][0] for r in rows if r["status"] == "unsupported")
    every = collections.Counter(f for r in rows if r["status"] == "unsupported"
                                for f in r["detail"])
    with open(out / "coverage.md", "w") as md:
        md.write(f"{len(rows)} scenes: " + ", ".join(f"{k} {v}" for k, v in
                                                      sorted(counts.items())) + "\n\n")
        if a.qa:
            q = collections.Counter(r.get("qa") for r in rows if "qa" in r)
            md.write("QA of the scenes that import: " +
                     ", ".join(f"{k} {v}" for k, v in sorted(q.items())) + "\n\n")
        md.write("| Feature | scenes it blocks first | scenes using it |\n|---|---|---|\n")
        for f, n in every.most_common():
            md.write(f"| {f} | {first.get(f, 0)} | {n} |\n")
        md.write("\n| Scene | Result | Detail | QA | RMSE | glint s | POV-Ray s |\n"
                 "|---|---|---|---|---|---|---|\n")
        for r in rows:
            d = r["detail"] if isinstance(r["detail"], str) else r["detail"][0]
            at = f" (frame {r['frame']})" if "frame" in r else ""
            md.write(f"| {r['scene']}{at} | {r['status']} | {d.replace('|', '/')} | "
                     f"{r.get('qa', '')} | {r.get('rmse', '')} | {r.get('glint_s', '')} | "
                     f"{r.get('pov_s', '')} |\n")
    if a.qa:
        with open(out / "index.html", "w") as html:
            html.write("<!doctype html><meta charset=utf-8><title>glint vs POV-Ray: .pov scenes"
                       "</title><style>td{vertical-align:top;font:12px sans-serif}</style>"
                       "<table><tr><th>scene</th><th>result</th><th>glint</th><th>POV-Ray</th>"
                       "<th>difference</th></tr>\n")
            for r in rows:
                d = r["detail"] if isinstance(r["detail"], str) else r["detail"][0]
                html.write(f"<tr><td>{r['scene']}</td><td>{r['status']} {r.get('qa', '')}<br>"
                           f"{d}<br>RMSE {r.get('rmse', '')}<br>over {r.get('fraction_over', '')}"
                           f"</td>")
                if "images" in r:
                    n = r["images"]
                    html.write(f"<td><img src='{n}.glint.png'></td><td><img src='{n}.pov.png'>"
                               f"</td><td><img src='{n}.heat.png'></td>")
                html.write("</tr>\n")
            html.write("</table>\n")
    print(dict(counts))
    return 0


if __name__ == "__main__":
    sys.exit(main())
