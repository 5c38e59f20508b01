#!/usr/bin/python3
"""The farm job templates give command lines glint accepts: tools/openjd/glint-job.yaml is an
OpenJD 2023-09 job template with the keys a runtime needs and a frame-range task parameter,
and its onRun command, with the parameters substituted as an OpenJD runtime does, renders each
frame and prints the OpenJD stdout messages; tools/deadline/glint/glint.py's command line
renders a chunk with monotonic ALF_PROGRESS lines.

Usage: farm_templates_test.py SOURCE_DIR GLINT WORKDIR. Prints "N passed, N failed".
"""
import importlib.util
import pathlib
import re
import shutil
import subprocess
import sys

import yaml

TINY = """glint: 1
image: {resolution: [32, 24], spp: 1}
camera: {position: [0, 0, 4], look_at: [0, 0, 0], fov: 40}
materials: {m: {type: hall, color: [0.8, 0.3, 0.2]}}
shapes: [{type: sphere, center: [0, 0, 0], radius: 1, material: m}]
lights: [{type: point, position: [3, 3, 4], intensity: 1}]
"""

results = []


def check(ok, what):
    results.append(bool(ok))
    print(("ok   " if ok else "FAIL ") + what)


def substitute(text, values):
    """OpenJD format strings (2023-09 "Format Strings"): {{ Name }} replaced by its value."""
    return re.sub(r"\{\{\s*([A-Za-z0-9_.]+)\s*\}\}", lambda m: str(values[m.group(1)]), text)


def expand_range(expr):
    """OpenJD 2023-09 range expressions: comma-separated integers and ranges a-b[:step]."""
    frames = []
    for part in expr.split(","):
        m = re.fullmatch(r"\s*(-?\d+)\s*(?:-\s*(-?\d+)\s*(?::\s*(\d+))?)?\s*", part)
        first = int(m.group(1))
        last = int(m.group(2)) if m.group(2) else first
        frames += range(first, last + 1, int(m.group(3) or 1))
    return frames


def openjd_template(source, glint, work):
    t = yaml.safe_load((source / "tools" / "openjd" / "glint-job.yaml").read_text())
    check(t["specificationVersion"] == "jobtemplate-2023-09", "OpenJD: specificationVersion")
    check(isinstance(t["name"], str) and t["name"], "OpenJD: the job has a name")
    params = {p["name"]: p for p in t["parameterDefinitions"]}
    check(params["SceneFile"]["type"] == "PATH" and params["SceneFile"]["dataFlow"] == "IN",
          "OpenJD: SceneFile is an input PATH (path mapping applies)")
    check(params["OutputFile"]["type"] == "PATH" and params["OutputFile"]["dataFlow"] == "OUT",
          "OpenJD: OutputFile is an output PATH")
    step = t["steps"][0]
    task = step["parameterSpace"]["taskParameterDefinitions"]
    check(task == [{"name": "Frame", "type": "INT", "range": "{{Param.Frames}}"}],
          "OpenJD: one INT task parameter Frame over the Frames range")
    run = step["script"]["actions"]["onRun"]
    used = set(re.findall(r"\{\{\s*Param\.(\w+)\s*\}\}", yaml.safe_dump(t)))
    check(used <= set(params), f"OpenJD: every Param.* used is declared ({sorted(used)})")

    scene = work / "tiny.yaml"
    scene.write_text(TINY)
    values = {"Param.SceneFile": scene, "Param.OutputFile": work / "oj.####.exr",
              "Param.Frames": "1-3:2", "Param.GlintExecutable": glint, "Param.Threads": 0}
    frames = expand_range(substitute(task[0]["range"], values))
    check(frames == [1, 3], f"OpenJD: the range 1-3:2 gives frames {frames}")
    for frame in frames:
        values["Task.Param.Frame"] = frame
        cmd = [substitute(run["command"], values)] + [substitute(a, values) for a in run["args"]]
        r = subprocess.run(cmd, capture_output=True, text=True)
        lines = r.stdout.splitlines()
        check(r.returncode == 0 and (work / f"oj.{frame:04d}.exr").exists(),
              f"OpenJD: task Frame={frame} exits 0 and writes oj.{frame:04d}.exr")
        check(lines[:1] == [f"openjd_status: rendering frame {frame} (1 of 1)"] and
              lines[-1:] == ["openjd_progress: 100.0"],
              f"OpenJD: task Frame={frame} prints a status line, then progress to 100.0")
    # A failing task says why on stdout, where the runtime reads it.
    values["Param.SceneFile"] = work / "missing.yaml"
    cmd = [substitute(run["command"], values)] + [substitute(a, values) for a in run["args"]]
    r = subprocess.run(cmd, capture_output=True, text=True)
    missing = work / "missing.yaml"
    expected = f'openjd_fail: {missing}: error: scene file "{missing}": does not exist'
    check(r.returncode == 3 and r.stdout.splitlines() == [expected],
          f"OpenJD: a missing scene exits 3 with one openjd_fail line ({r.returncode}, "
          f"{r.stdout!r})")


def deadline_plugin(source, glint, work):
    spec = importlib.util.spec_from_file_location(
        "glint_deadline", source / "tools" / "deadline" / "glint" / "glint.py")
    plugin = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(plugin)
    args = plugin.glint_arguments(str(work / "tiny.yaml"), str(work / "dl.####.exr"), 4, 6,
                                  threads=1, extra="--spp 1")
    r = subprocess.run([glint] + args, capture_output=True, text=True)
    pct = [int(m.group(1)) for m in re.finditer(r"ALF_PROGRESS ([0-9]+)%", r.stdout)]
    check(r.returncode == 0 and all((work / f"dl.{f:04d}.exr").exists() for f in (4, 5, 6)),
          "Deadline: the chunk 4-6 exits 0 and writes its three frames")
    check(pct and pct == sorted(set(pct)) and pct[-1] == 100 and pct.count(100) == 1,
          f"Deadline: ALF_PROGRESS rises to 100 % once over the chunk ({pct})")


def main():
    source, glint, work = pathlib.Path(sys.argv[1]), sys.argv[2], pathlib.Path(sys.argv[3])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    openjd_template(source, glint, work)
    deadline_plugin(source, glint, work)
    failed = results.count(False)
    print(f"{len(results) - failed} passed, {failed} failed")
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
