#!/usr/bin/env python3
"""Which POV-Ray sample scenes glint reads, renders and matches (docs/povray-coverage.md).

usage: tools/pov_coverage.py GLINT OUT_DIR [--qa] [--width W --height H] [SCENE|DIR ...]

Without scene arguments it takes every .pov of Debian's povray-examples
(/usr/share/doc/povray/examples). For each scene it runs `glint check` (20 s limit) and records
whether it imports, or the first unsupported feature, or the SDL error. With --qa each scene
that imports is rendered by glint and by POV-Ray 3.7 at a small size and compared with
`glint diff` at the QA tolerance. Writes OUT_DIR/coverage.json and OUT_DIR/coverage.md.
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


def classify(code, err):
    if code is None:
        return "hang", "no result within the time limit"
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


def qa(glint, scene, out, width, height):
    name = re.sub(r"[^A-Za-z0-9]+", "_", str(scene.relative_to(EXAMPLES) if
                                               scene.is_relative_to(EXAMPLES) else scene.name))
    g_exr, p_exr = out / f"{name}.glint.exr", out / f"{name}.pov.exr"
    code, err, g_time = run([glint, "render", str(scene), "-o", str(g_exr), "--width",
                             str(width), "--height", str(height), "-q", "--progress", "none"],
                            timeout=120)
    if code != 0:
        return {"qa": "glint failed", "detail": err.strip()[-300:]}
    code, err, p_time = run(["povray", f"+I{scene.name}", f"+O{p_exr}", f"+W{width}",
                             f"+H{height}", "-D", "-A", "-GA", "+FE", "-V"],
                            cwd=scene.parent, timeout=300)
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
        code, err, seconds = run([a.glint, "check", str(scene), "-q"], timeout=20)
        status, detail = classify(code, err)
        row = {"scene": str(scene.relative_to(EXAMPLES) if scene.is_relative_to(EXAMPLES)
                            else scene), "status": status, "detail": detail,
               "check_s": round(seconds, 3)}
        if a.qa and status == "imports":
            row.update(qa(a.glint, scene, out, a.width, a.height))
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
            md.write(f"| {r['scene']} | {r['status']} | {d.replace('|', '/')} | "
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
