#!/usr/bin/python3
"""Image-diff QA against POV-Ray 3.7: for every scene in scenes/qa/, export it to POV-Ray SDL,
render it with POV-Ray and with glint at the same resolution and thread count, compare with
`glint diff`, and write out/qa/index.html (glint | POV-Ray | heat map, metrics, times).

Usage: qa.py GLINT SOURCE_DIR OUT_DIR [--scale S] [--threads N] [--only NAME]...

Scenes whose name starts with "hall_" use the physical material, and those starting with "noise_"
use glint's noise, which is not POV-Ray's; they are compared and reported, but do not fail the
run (docs/povray-compat.md explains their differences). Every
other scene must match: at least 99.5 % of pixels within 1e-3 (linear) and RMSE <= 1e-3.
Exit 1 if any gating scene fails, 2 if a tool fails. Prints a closing "N passed, N failed".

--tolerances FILE adds each scene's own limits (JSON: {"scene": {"rmse": R, "max_abs": M}}),
about ten times the agreement measured for it, so that a bug far below the shared gate but far
above the scene's real agreement still fails (a phong error 2500 times the normal one passed
the shared gate). --measure-tolerances FILE writes such a file from this run: 10 x each scene's
RMSE and largest channel difference, at least 2e-5 and 1e-4 (a few steps of POV-Ray's 16-bit
output), for the same --scale (the test suite's is 0.5).
"""
import argparse
import html
import json
import os
import pathlib
import subprocess
import sys
import time


def run(cmd, **kw):
    start = time.monotonic()
    result = subprocess.run(cmd, capture_output=True, text=True, **kw)
    return result, time.monotonic() - start


def scene_resolution(path):
    for line in path.read_text().splitlines():
        if "resolution:" in line:
            inside = line.split("resolution:")[1].split("[")[1].split("]")[0]
            w, h = (int(v) for v in inside.split(","))
            return w, h
    return 640, 480


def describe(path):
    first = path.read_text().splitlines()[0]
    return first.lstrip("# ").strip()


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("glint")
    ap.add_argument("source")
    ap.add_argument("out")
    ap.add_argument("--scale", type=float, default=1.0)
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--only", action="append", default=[])
    ap.add_argument("--tolerances")
    ap.add_argument("--measure-tolerances")
    args = ap.parse_args()
    own_limits = json.loads(pathlib.Path(args.tolerances).read_text()) if args.tolerances else {}
    measured = {}

    glint = str(pathlib.Path(args.glint).resolve())
    out = pathlib.Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    scenes = sorted((pathlib.Path(args.source) / "scenes" / "qa").glob("*.yaml"))
    if args.only:
        scenes = [s for s in scenes if s.stem in args.only]
    rows, passed, failed = [], 0, 0
    for scene in scenes:
        name = scene.stem
        w, h = scene_resolution(scene)
        w, h = max(1, round(w * args.scale)), max(1, round(h * args.scale))
        pov_file = out / f"{name}.pov"
        files = {k: out / f"{name}.{k}" for k in ("glint.exr", "glint.png", "pov.png",
                                                     "pov_display.png", "heat.png")}
        res, _ = run([glint, "export-pov", str(scene), "-o", str(pov_file), "-q"])
        if res.returncode != 0:
            print(f"{name}: export failed\n{res.stderr}")
            return 2
        warnings = [l for l in res.stderr.splitlines() if "warning" in l]
        gl, gl_time = run([glint, "render", str(scene), "--width", str(w), "--height", str(h),
                           "--threads", str(args.threads), "-o", str(files["glint.exr"]),
                           "-o", str(files["glint.png"]), "-q"])
        if gl.returncode != 0:
            print(f"{name}: glint failed\n{gl.stderr}")
            return 2
        # POV-Ray's 16-bit linear PNG is exact to 7.6e-6 but clips at 1; brighter scenes are
        # compared against its half-float EXR (relative error <= 4.9e-4) instead.
        peak = json.loads(run([glint, "diff", str(files["glint.exr"]), str(files["glint.exr"]),
                               "--json", "-q"])[0].stdout)["peak"][0]
        pov_out = out / (f"{name}.pov.exr" if peak > 1.0 else f"{name}.pov.png")
        fmt = ["+FE"] if peak > 1.0 else ["+FN16", "File_Gamma=1.0"]
        pov, pov_time = run(["povray", f"+I{pov_file.name}", f"+O{pov_out.name}", *fmt,
                             f"+W{w}", f"+H{h}", "-D", "-A", "-GA", f"+WT{args.threads}"], cwd=out)
        if pov.returncode != 0 or not pov_out.exists():
            print(f"{name}: povray failed\n{pov.stderr[-2000:]}")
            return 2
        files["pov.png"] = pov_out
        run([glint, "convert", str(files["pov.png"]), "-o", str(files["pov_display.png"]), "-q"])
        diff, _ = run([glint, "diff", str(files["glint.exr"]), str(files["pov.png"]), "--json",
                       "--heatmap", str(files["heat.png"]), "-q"])
        if diff.returncode == 2:
            print(f"{name}: cannot compare\n{diff.stderr}")
            return 2
        m = json.loads(diff.stdout)
        gating = not name.startswith(("hall_", "noise_"))
        max_abs = max(m["max_abs"])
        measured[name] = {"rmse": max(10 * m["rmse"], 2e-5), "max_abs": max(10 * max_abs, 1e-4)}
        own = own_limits.get(name)
        beyond_own = own is not None and (m["rmse"] > own["rmse"] or max_abs > own["max_abs"])
        scene_pass = m["pass"] and not beyond_own
        ok = scene_pass or not gating
        passed += ok
        failed += not ok
        within = 100.0 * (1.0 - m["fraction_over"])
        status = "pass" if scene_pass else ("FAIL" if gating else "differs (report only)")
        if beyond_own and m["pass"]:
            status += (f" (beyond the scene's own limits: rmse {own['rmse']:.2e}, "
                       f"max {own['max_abs']:.2e})")
        print(f"{name}: {status}: {within:.3f} % within 1e-3, rmse {m['rmse']:.2e}, "
              f"max {max_abs:.2e}; glint {gl_time:.2f} s, POV-Ray {pov_time:.2f} s")
        rows.append((name, describe(scene), m, status, gl_time, pov_time, warnings))

    with open(out / "index.html", "w") as f:
        f.write("<!doctype html><meta charset=utf-8><title>glint QA against POV-Ray</title>"
                "<style>body{font-family:sans-serif}td{vertical-align:top;padding:4px}"
                "img{image-rendering:pixelated;width:240px}.FAIL{color:#b00}.pass{color:#070}"
                "</style><h1>glint against POV-Ray 3.7</h1>"
                f"<p>{passed} passed, {failed} failed; {args.threads} threads; linear "
                "comparison (POV-Ray: +FN16 File_Gamma=1.0), 1 sample per pixel.</p><table>"
                "<tr><th>scene</th><th>glint</th><th>POV-Ray</th><th>|difference|</th>"
                "<th>metrics</th></tr>")
        for name, desc, m, status, gt, pt, warnings in rows:
            cls = status.split()[0]
            f.write(f"<tr><td><b>{html.escape(name)}</b><br>{html.escape(desc)}"
                    f"<br><span class={cls}>{html.escape(status)}</span></td>"
                    f"<td><img src='{name}.glint.png'></td><td><img src='{name}.pov_display.png'></td>"
                    f"<td><img src='{name}.heat.png'></td><td>"
                    f"{100 * (1 - m['fraction_over']):.3f} % within {m['threshold']}<br>"
                    f"RMSE {m['rmse']:.2e}, PSNR {m['psnr']:.1f} dB<br>"
                    f"max {', '.join(f'{v:.2e}' for v in m['max_abs'])}<br>"
                    f"worst pixel {m['worst'][0]},{m['worst'][1]}<br>"
                    f"glint {gt:.2f} s, POV-Ray {pt:.2f} s"
                    + "".join(f"<br><small>{html.escape(w)}</small>" for w in warnings)
                    + "</td></tr>")
        f.write("</table>")
    print(f"report: {out / 'index.html'}")
    if args.measure_tolerances:
        pathlib.Path(args.measure_tolerances).write_text(
            json.dumps({k: {kk: float(f"{vv:.3g}") for kk, vv in v.items()}
                        for k, v in sorted(measured.items())}, indent=1) + "\n")
        print(f"tolerances: {args.measure_tolerances}")
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
