#!/usr/bin/python3
"""On a real single-node Slurm cluster (tools/local-slurm): a 4-frame x 4-tile job array plus
its merge job, whose frames must equal whole-frame renders bit for bit.

Usage: slurm_test.py SOURCE_DIR GLINT WORKDIR. Prints "N passed, N failed".
"""
import os
import pathlib
import shutil
import subprocess
import sys


def main() -> int:
    source, glint, work = pathlib.Path(sys.argv[1]), sys.argv[2], pathlib.Path(sys.argv[3])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    env = dict(os.environ, GLINT_BINARY=glint,
               GLINT_SLURM_ROOT=str(work / "cluster"),
               SLURM_CONF=str(work / "cluster" / "slurm.conf"))
    local = [str(source / "tools" / "local-slurm")]
    tool = [str(source / "tools" / "glint-slurm")]
    scene = str(source / "tests" / "data" / "anim.yaml")
    size = ["--width", "96", "--height", "54"]
    passed = failed = 0
    # Slurm's default job output is slurm-<job>.out in the job's working folder: none may
    # appear in the source tree or in the folder this test runs in.
    def stray_outputs():
        return {str(p) for d in (source, pathlib.Path.cwd()) for p in d.glob("slurm-*.out")}
    strays_before = stray_outputs()
    try:
        subprocess.run(local + ["up"], check=True, env=env)
        subprocess.run(tool + ["submit", scene, "--frames", "1-4", "--tiles", "2x2", "-o",
                               str(work / "beauty.####.exr"), "--"] + size, check=True, env=env)
        waited = subprocess.run(tool + ["wait", str(work / "slurm"), "--timeout", "300"], env=env)
        if waited.returncode != 0:
            print("jobs did not all complete")
            for log in sorted((work / "slurm" / "logs").glob("*.log")):
                print(log, log.read_text()[-2000:])
            return 1
        # A task killed with SIGKILL mid-frame leaves no final file and is run again.
        kill_work = work / "kill"
        subprocess.run(tool + ["submit", scene, "--frames", "1-2", "-o",
                               str(kill_work / "k.####.exr"), "--", "--width", "640",
                               "--height", "360", "--spp", "16", "--threads", "1"],
                       check=True, env=env)
        killed = False
        for _ in range(300):
            found = subprocess.run(["pgrep", "-f", "glint render .*k\\.####"],
                                   capture_output=True, text=True).stdout.split()
            if found:
                subprocess.run(["sleep", "0.5"])
                subprocess.run(["kill", "-KILL", found[0]])
                killed = True
                break
            subprocess.run(["sleep", "0.1"])
        requeued = subprocess.run(tool + ["wait", str(kill_work / "slurm"), "--timeout", "300"],
                                  env=env)
        complete = all((kill_work / f"k.{f:04d}.exr").exists() for f in (1, 2))
        leftovers = [p.name for p in kill_work.glob(".*tmp*")]
        ok = killed and requeued.returncode == 0 and complete and not leftovers
        passed += ok
        failed += not ok
        print(f"killed task re-run and completed: {ok} (killed {killed}, jobs {requeued.returncode},"
              f" frames complete {complete}, temporary files left {leftovers})")

        for frame in range(1, 5):
            whole = work / f"whole.{frame:04d}.exr"
            subprocess.run([glint, "render", scene, "--frame", str(frame), *size, "-o", str(whole),
                            "-q", "--progress", "none"], check=True)
            merged = work / f"beauty.{frame:04d}.exr"
            diff = subprocess.run([glint, "diff", str(merged), str(whole), "--threshold", "0",
                                   "--max-rmse", "0", "--max-fraction", "0", "-q"],
                                  capture_output=True, text=True)
            ok = diff.returncode == 0
            passed += ok
            failed += not ok
            print(f"frame {frame}: merged tiles {'equal' if ok else 'DIFFER from'} the whole frame")
        strays = sorted(stray_outputs() - strays_before)
        ok = not strays
        passed += ok
        failed += not ok
        print(f"no slurm-*.out outside the work folder: {ok} {strays}")
    finally:
        subprocess.run(local + ["down"], env=env)
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 and passed == 6 else 1


if __name__ == "__main__":
    sys.exit(main())
