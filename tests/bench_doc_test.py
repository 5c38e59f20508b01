#!/usr/bin/python3
"""tools/bench's docs/performance.md writer and parsers, without running a benchmark: a run
rewrites only the blocks it measured and keeps every other block and any text outside them
(sections other tools add); the legacy file (before blocks) keeps its foreign sections; the
tables carry the figures given (geometric mean, ceiling fraction, scaling); POV-Ray's "Trace
Time" is read from its statistics; the suite takes the scenes povray-coverage.md marks "pass".

Usage: bench_doc_test.py SOURCE_DIR WORKDIR. Prints "N passed, N failed".
"""
import importlib.machinery
import importlib.util
import pathlib
import shutil
import sys

source, work = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
loader = importlib.machinery.SourceFileLoader("bench", str(source / "tools" / "bench"))
spec = importlib.util.spec_from_loader("bench", loader)
bench = importlib.util.module_from_spec(spec)
loader.exec_module(bench)

results = []


def check(ok, what):
    results.append(ok)
    print(("ok   " if ok else "FAIL ") + what)


FOREIGN = "## Scene path at scale\n\nMeasured elsewhere: 1e6 spheres.\n"
LEGACY = ("# Performance\n\nold intro\n\n## glint against POV-Ray 3.7 on bench.pov\n\nold table\n\n"
          + FOREIGN + "\n## What the profile shows\n\nold notes\n")

doc = work / "performance.md"
doc.write_text(LEGACY)
bench.update_performance(doc, {"intro": bench.intro_block(), "profile": bench.profile_block()})
text = doc.read_text()
check(FOREIGN in text, "legacy file: the foreign section is kept verbatim")
check("old table" not in text and "old notes" not in text and "old intro" not in text,
      "legacy file: the sections the old tools/bench wrote are replaced")
check(text.count("<!-- tools/bench:povray begin -->") == 1 and
      "Not measured yet: `tools/bench --parts povray`." in text,
      "a block never measured gets a placeholder")

pov = {n: {"pov": 3.0 / n, "glint": 1.0 / n, "own": 1.2 / n, "glint_write": 0.05,
           "own_write": 0.1, "pov_trace": 2.4 / n, "glint_render": 0.8 / n,
           "glint_load_build": 0.01, "queries": 1000000, "same_rays": True,
           "glint_rate": 1.25 * n, "bare_rate": 2.5 * n, "recording_rate": 0.5 * n,
           "diff": {"pass": True, "rmse": 0.0003, "fraction_over": 0.00001}} for n in (1, 2)}
bench.update_performance(doc, {"povray": bench.povray_block(pov, 0.013, 5)})
text = doc.read_text()
check("| 1 | 3.000 | 1.000 | 3.00× | 3.0× met | 1.200 | 0.050 / 0.100 | pass: RMSE 0.0003, "
      "0.001 % of pixels over 1e-3 |" in text, "with-output row: POV-Ray / glint = 3.00×")
check("| 2 | 1.500 | 0.500 | 3.00× | 3.5× missed |" in text, "2 threads: target 3.5× missed")
check("| 1 | 2.400 | 0.800 | 3.00× | 0.010 |" in text, "render-stage row: 2.4 / 0.8 = 3.00×")
check("| 1 | 1,000,000 | yes | 1.25 | 0.50 | 2.50 | 0.50 | 0.7 missed |" in text,
      "ceiling row: the plain rate over the bare rate, 1.25 / 2.5 = 0.50")
check("| 2 | 2.00× | 2.00× | 1.9× met | 2.00× | 2.00× |" in text,
      "scaling row: 1 → 2 threads 2.00× wall and render stage")
check(FOREIGN in text, "a povray run keeps the foreign section")
povray_block_text = text[text.index("<!-- tools/bench:povray begin"):
                         text.index("<!-- tools/bench:povray end")]

rows = [{"scene": f"s{i}.pov", "pov": p, "glint": 1.0, "pov_trace": p / 2,
         "glint_render": 0.5, "pass": ok, "rmse": 1e-4} for i, (p, ok) in
        enumerate([(2.0, True), (8.0, True), (100.0, False)])]
suite = {"size": [320, 240], "runs": 3, "missing": [], "failed": ["x.pov"],
         "threads": {"1": rows}}
bench.update_performance(doc, {"suite": bench.suite_block(suite)})
text = doc.read_text()
check("| 1 | 2 of 3 | 4.00× | 4.00× |" in text,
      "suite: geometric mean of 2× and 8× is 4.00×, over the QA-passing scenes only")
check("| s2.pov | fail, RMSE 0.0001 | 100.000 | 1.000 | 100.00× (100.00×) |" in text,
      "suite: a failing scene is listed with its figures")
check("Left out because a renderer failed on them: x.pov." in text, "suite: failures named")
check(povray_block_text in text and FOREIGN in text,
      "a suite run keeps the povray block and the foreign section byte for byte")
bench.update_performance(doc, {"suite": bench.suite_block(suite)})
check(doc.read_text() == text, "rewriting a block with the same figures changes nothing")

stats = ("Render Time:\n  Photon Time:      No photons\n  Radiosity Time:   No radiosity\n"
         "  Trace Time:       0 hours  0 minutes  1 seconds (1.105 seconds)\n"
         "              using 1 thread(s) with 0.018 CPU-seconds total\n")
check(bench.pov_trace_seconds(stats) == 1.105, "POV-Ray's Trace Time: 1.105 s")
check(bench.pov_trace_seconds("no statistics") is None, "no statistics: no trace time")

coverage = (source / "docs" / "povray-coverage.md").read_text().splitlines()
passing = [l.split("|")[1].strip() for l in coverage
           if l.startswith("| ") and l.count("|") >= 8 and l.split("|")[4].strip() == "pass"]
scenes = [str(s.relative_to(bench.EXAMPLES)) for s in bench.suite_scenes()]
check(scenes == passing and len(scenes) > 0,
      f"the suite is the {len(passing)} scenes povray-coverage.md marks pass")
check(abs(bench.geomean([2.0, 8.0]) - 4.0) < 1e-12, "geomean(2, 8) = 4")

passed = sum(results)
print(f"{passed} passed, {len(results) - passed} failed")
sys.exit(0 if passed == len(results) else 1)
