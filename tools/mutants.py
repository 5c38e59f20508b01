#!/usr/bin/python3
"""tools/dev mutants: apply one-line bugs to a copy of glint and report which the tests miss.

Each mutant below is a bug someone could plausibly write, in code whose guarantee the docs
state (issue 17, deliverable 7). For each, the tool checks out the current commit into a scratch
worktree, applies the mutant, builds (release, ccache) and runs the test suite; a mutant that
leaves every test green **survived** and is a guarantee no test holds. The score is kept by
rerunning this after changes: every mutant of the list should be killed.

Usage: tools/dev mutants [--tests REGEX] [--only NAME] [--work DIR] [--first-failure] [--list]
  --tests REGEX  ctest -R filter (default: the whole suite except the Slurm, install and Python
                 tests, which exercise no code a mutant touches)
  --only NAME    run the mutants whose name contains NAME (or one of NAME,NAME,...)
  --work DIR     scratch folder for the worktree, its build and the log (default
                 /tmp/glint-mutants)
  --first-failure  end a mutant's run at its first failing test (ctest --stop-on-failure): the
                 same verdicts, a killed mutant costs less than the whole suite, and the log
                 names one test that kills each (the unmutated code's run is always whole)
  --list         print the mutants and exit
Exit status: 0 when every mutant was killed, 1 when one survived (or its run saw a different
test list: INVALID), 2 when one no longer applies (its text is gone from the code: update the
list) or the unmutated code fails the chosen tests.
"""
import argparse
import os
import pathlib
import re
import shutil
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent

# (name, file, exact original text, mutated text, the guarantee it breaks)
MUTANTS = [
    ("sphere-cancelling-root", "src/geometry/analytic.cpp",
     "const T q = -(b_half + std::copysign(sqrt_delta, b_half));",
     "const T q = -(b_half - std::copysign(sqrt_delta, b_half));",
     "the sphere's stable quadratic root (docs/extremes.md: a 1e-3 sphere 1e6 away)"),
    ("sphere-tangent-root-unscaled", "src/geometry/analytic.cpp",
     "return accept(T(-2) * b_half / a, tnear, tfar);",
     "return accept(T(-2) * b_half, tnear, tfar);",
     "the far root of a ray leaving a sphere, for non-unit directions (scaled instances)"),
    # (The earlier mesh-offset-2-ulps, 32 → 2 eps·max|vertex|, was equivalent on every case
    # measured: the one-ulp step after the offset covers the rounding it left. The bound is
    # now per triangle; its term for Embree's float triangle test is what a bound of the hit
    # point's rounding alone, pbrt-style, would miss.)
    ("mesh-offset-no-triangle-test", "src/accel/triangle_error.cpp",
     "double object = an.dot(w) + dng.dot(w) / ng_len;",
     "double object = 0.0 * (an.dot(w) + dng.dot(w) / ng_len);",
     "the mesh hit's error bound that ray offsets clear (numerics.md §2, docs/extremes.md)"),
    ("conductor-abs-eta", "src/render/fresnel.cpp",
     "const complex sin2_t = sin2_i / (e * e);",
     "const complex sin2_t = sin2_i / std::norm(e);",
     "conductor Fresnel: sin²θt = sin²θi / η² with complex η (Born & Wolf §14.2)"),
    ("nested-medium-back-to-air", "plugins/integrator/whitted.cpp",
     "return i + 1 == m_size ? m_items[i - 1] : current();",
     "return i + 1 == m_size ? m_items[0] : current();",
     "a ray leaving a nested medium enters the enclosing one, not air"),
    ("write-in-place", "src/image/temporary_file.cpp",
     "m_name = (p.parent_path() / (prefix + \"-\" + hex + suffix)).string();\n"
     "        m_fd = ::open(m_name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);",
     "m_name = final_path;\n"
     "        m_fd = ::open(m_name.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);",
     "outputs are written to a temporary and renamed into place (never a partial file)"),
    # (Not `sin2_t > 1.5`: between 1 and 1.5 the clamped sqrt gives cos θt = 0 and R = 1 anyway,
    # an equivalent mutant that no test can kill.)
    ("dielectric-tir-transmits", "src/render/fresnel.cpp",
     "    if (sin2_t >= 1.0) return 1.0; // total internal reflection, tested before the sqrt",
     "    if (sin2_t >= 1.0) return 0.0; // total internal reflection, tested before the sqrt",
     "total internal reflection past the critical angle"),
    # Guarantees added since the list was written. (`0 *` and `+ 0 *` keep the replaced call
    # used: an unused function or variable is an error under -Werror, which would "kill" the
    # mutant for the wrong reason.)
    ("univariate-no-isolation", "src/geometry/univariate.cpp",
     "const int n_turns = univariate_roots(dc, n - 1, lo, hi, turns);",
     "const int n_turns = 0 * univariate_roots(dc, n - 1, lo, hi, turns);",
     "every root of the lathe's and poly's polynomials: g' splits [lo, hi] (univariate.h)"),
    ("lathe-no-level-path", "src/geometry/solid_lathe.cpp",
     "const bool shallow = std::fabs(l.u.y) < k_shallow;",
     "const bool shallow = std::fabs(l.u.y) < 0.0 * k_shallow;",
     "level and nearly level rays meet a lathe: the switch to the level-line form (solid_lathe.cpp)"),
    ("max-memory-ignores-the-request", "src/core/stop.cpp",
     "if (resident_memory_bytes() + bytes <= m_memory_limit) return true;",
     "if (resident_memory_bytes() <= m_memory_limit) return true;",
     "--max-memory asked before a large allocation, for its size (README \"Limits\")"),
    ("temporary-name-by-pid", "src/image/temporary_file.cpp",
     "static_cast<unsigned long long>(random_64()));",
     "static_cast<unsigned long long>(::getpid() + 0 * random_64()));",
     "temporary names unique across PID namespaces and hosts (random suffix, O_EXCL)"),
    ("mesh-edge-side-not-shared", "src/geometry/solid_mesh.cpp",
     "return (side >= 0.0) != reversed;",
     "return side >= 0.0;",
     "a csg mesh's two triangles of an edge see opposite sides (docs/scene-format.md \"csg\")"),
    ("mesh-no-corner-neighbours", "src/geometry/solid_mesh.cpp",
     "const std::uint32_t corner = m.welded[m.indices[3 * tri + k]];",
     "const std::uint32_t corner = m.welded[m.indices[3 * tri + k]];\n"
     "            if (k >= 0) { triangles.push_back(tri); continue; }",
     "a csg mesh's crossings decided over Embree's triangles and their corner neighbours"),
]

DEFAULT_EXCLUDE = "slurm_farm|install_tree|python_module"


def run(command, cwd, log, timeout=None):
    with open(log, "a", encoding="utf-8") as out:
        out.write("$ " + " ".join(command) + "\n")
        out.flush()
        return subprocess.run(command, cwd=cwd, stdout=out, stderr=subprocess.STDOUT,
                              timeout=timeout).returncode


def count_tests(ctest):
    """How many tests `ctest` (a ctest command line) would run."""
    listing = subprocess.run(ctest + ["-N"], capture_output=True, text=True).stdout
    found = re.search(r"Total Tests: (\d+)", listing)
    return int(found.group(1)) if found else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tests", default=None)
    parser.add_argument("--only", default="")
    parser.add_argument("--work", default="/tmp/glint-mutants")
    parser.add_argument("--first-failure", action="store_true")
    parser.add_argument("--list", action="store_true")
    args = parser.parse_args()
    chosen = [m for m in MUTANTS if any(part in m[0] for part in args.only.split(","))]
    if args.list:
        for name, file, _, _, guarantee in chosen:
            print(f"{name:32} {file:34} {guarantee}")
        return 0
    # Every mutant must still apply to the code as it is (else the list is stale).
    stale = [m[0] for m in chosen if (ROOT / m[1]).read_text().count(m[2]) != 1]
    if stale:
        print("mutants that no longer apply (their text is not found exactly once): " +
              ", ".join(stale), file=sys.stderr)
        return 2
    work = pathlib.Path(args.work)
    # The build lives inside the worktree and ccache's base folder is the worktree, so compile
    # commands match the main checkout's and unmutated files come from the cache.
    tree, log = work / "src", work / "log.txt"
    build = tree / "build"
    os.environ.update(CCACHE_BASEDIR=str(tree), CCACHE_NOHASHDIR="true")
    work.mkdir(parents=True, exist_ok=True)
    log.write_text("")
    # The working tree's state, committed or not, is what is mutated.
    if tree.exists():
        subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=ROOT,
                       capture_output=True)
        shutil.rmtree(tree, ignore_errors=True)
    subprocess.run(["git", "worktree", "prune"], cwd=ROOT, check=True)
    subprocess.run(["git", "worktree", "add", "--detach", str(tree), "HEAD"], cwd=ROOT,
                   check=True, capture_output=True)
    try:
        for changed in subprocess.run(["git", "diff", "--name-only", "HEAD"], cwd=ROOT,
                                      capture_output=True, text=True, check=True).stdout.split():
            shutil.copy2(ROOT / changed, tree / changed)
        if run(["cmake", "--preset", "release", "-DCMAKE_C_COMPILER_LAUNCHER=ccache",
                "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"], tree, log) != 0:
            print(f"configure failed: {log}", file=sys.stderr)
            return 2
        ctest = ["ctest", "--test-dir", str(build), "-j2", "--timeout", "600"]
        ctest += ["-R", args.tests] if args.tests else ["-E", DEFAULT_EXCLUDE]
        # The unmutated code first: the chosen tests must pass, and their number is what every
        # mutant's run must see too. (GoogleTest discovery runs at build time with a timeout; on
        # a loaded machine it can list only part of a binary's tests, and a mutant would then
        # "survive" tests that never ran.)
        if run(["cmake", "--build", str(build), "-j2"], ROOT, log) != 0:
            print(f"the unmutated code does not build: {log}", file=sys.stderr)
            return 2
        baseline = count_tests(ctest)
        if baseline == 0 or run(ctest, ROOT, log) != 0:
            print(f"the unmutated code fails its tests ({baseline} chosen): {log}", file=sys.stderr)
            return 2
        print(f"{baseline} tests chosen; all pass on the unmutated code", flush=True)
        survived = []
        for name, file, original, mutated, guarantee in chosen:
            path = tree / file
            text = path.read_text()
            path.write_text(text.replace(original, mutated))
            start = time.monotonic()
            try:
                if run(["cmake", "--build", str(build), "-j2"], ROOT, log) != 0:
                    verdict = "killed (does not build)"
                elif (seen := count_tests(ctest)) != baseline:
                    verdict = f"INVALID ({seen} of {baseline} tests listed)"
                else:
                    fast = ["--stop-on-failure"] if args.first_failure else []
                    verdict = "killed" if run(ctest + fast, ROOT, log) != 0 else "SURVIVED"
            finally:
                path.write_text(text)
            if verdict == "SURVIVED" or verdict.startswith("INVALID"):
                survived.append(name)
            print(f"{name:32} {verdict:24} {time.monotonic() - start:6.0f} s  {guarantee}",
                  flush=True)
        # Leave the build matching the unmutated code for the next run's incremental build.
        run(["cmake", "--build", str(build), "-j2"], ROOT, log)
        killed = len(chosen) - len(survived)
        print(f"score: {killed}/{len(chosen)} killed" +
              (f"; survived: {', '.join(survived)}" if survived else "") + f" (log: {log})")
        return 1 if survived else 0
    finally:
        subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=ROOT,
                       capture_output=True)
        subprocess.run(["git", "worktree", "prune"], cwd=ROOT, capture_output=True)


if __name__ == "__main__":
    sys.exit(main())
