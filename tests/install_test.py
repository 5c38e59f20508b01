#!/usr/bin/env python3
"""cmake --install into a temporary prefix, then render from the installed tree alone.

The installed glint runs with an empty environment (no LD_LIBRARY_PATH, GLINT_PLUGIN_PATH or
OCIO) in a private mount namespace where the source and build trees are covered by empty tmpfs
mounts, so it can only use what was installed. Its EXR and PNG must equal the build tree's
render of the same scene exactly (glint diff: max abs 0), `glint plugins` must list the
installed plugin folder, and with the Python module the installed `import glint` must render the
same pixels bit for bit. Usage (ctest install_tree):
  install_test.py CMAKE BUILD_DIR SOURCE_DIR GLINT LIBDIR [PYTHON_DIR PYTHON]
"""
import os
import shutil
import subprocess
import sys
import tempfile

cmake, build_dir, source_dir, build_glint, libdir = sys.argv[1:6]
python_dir = sys.argv[6] if len(sys.argv) > 7 else ""
python = sys.argv[7] if len(sys.argv) > 7 else ""
build_dir = os.path.realpath(build_dir)
source_dir = os.path.realpath(source_dir)
build_glint = os.path.realpath(build_glint)

# A hall plastic with a checker texture (two plugins) and a PNG output (the OIIO module and the
# OCIO config), 32x24.
SCENE = """glint: 1
image: {resolution: [32, 24], spp: 2}
camera: {type: perspective, position: [0, 1, 5], look_at: [0, 0, 0], up: [0, 1, 0], fov: 40}
background: [0.25, 0.5, 0.75]
materials:
  floor: {type: hall, preset: plastic,
          color: {type: checker, size: 0.5, color1: [0.7, 0.7, 0.7], color2: [0.2, 0.2, 0.3]}}
  red: {type: hall, preset: plastic, color: [0.8, 0.15, 0.1]}
shapes:
  - {type: plane, point: [0, -1, 0], normal: [0, 1, 0], material: floor}
  - {type: sphere, center: [0, 0, 0], radius: 1, material: red}
lights:
  - {type: point, position: [-4, 6, 5], intensity: [0.9, 0.9, 0.85]}
"""

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


tmp = os.path.realpath(tempfile.mkdtemp(prefix="glint-install-test-"))
try:
    for tree in (build_dir, source_dir):
        if os.path.commonpath([tmp, tree]) == tree:
            sys.exit("install_test: the temporary folder " + tmp + " is inside " + tree)
    prefix = os.path.join(tmp, "prefix")
    work = os.path.join(tmp, "work")
    os.makedirs(work)
    r = run([cmake, "--install", build_dir, "--prefix", prefix])
    check(r.returncode == 0, "cmake --install: " + r.stderr.strip())

    # The layout (GNUInstallDirs).
    plugin_dir = os.path.join(prefix, libdir, "glint", "plugins")
    for path in ("bin/glint", libdir + "/libglint_core.so", libdir + "/glint/glint_oiio.so",
                 "share/glint/ocio/config.ocio", "share/doc/glint/README.md",
                 "share/doc/glint/scene-format.md", "share/doc/glint/scene.schema.json",
                 "include/glint/plugin/plugin_abi.h"):
        check(os.path.isfile(os.path.join(prefix, path)), "installed " + path)
    # The Draco module (built when libdraco was found) is installed beside glint_oiio.so.
    if os.path.isfile(os.path.join(build_dir, libdir, "glint", "glint_draco.so")):
        check(os.path.isfile(os.path.join(prefix, libdir, "glint", "glint_draco.so")),
              "installed " + libdir + "/glint/glint_draco.so")
    built_plugins = sorted(f for f in os.listdir(os.path.join(build_dir, libdir, "glint",
                                                              "plugins")) if f.endswith(".so"))
    installed_plugins = sorted(f for f in os.listdir(plugin_dir) if f.endswith(".so"))
    check(installed_plugins == built_plugins and len(built_plugins) > 0,
          "installed plugins %s equal the built ones %s" % (installed_plugins, built_plugins))
    # No installed ELF file points into the build or source tree (RPATH/RUNPATH).
    elf_files, pointing = 0, []
    for root, _, files in os.walk(prefix):
        for f in files:
            path = os.path.join(root, f)
            with open(path, "rb") as fh:
                if fh.read(4) != b"\x7fELF":
                    continue
            elf_files += 1
            dyn = run(["readelf", "-d", path]).stdout
            if build_dir in dyn or source_dir in dyn:
                pointing.append(os.path.relpath(path, prefix))
    check(elf_files > 3 and not pointing, "%d installed ELF files, none with a build or source "
          "path in its dynamic section %s" % (elf_files, pointing))
    dyn = run(["readelf", "-d", os.path.join(prefix, "bin/glint")]).stdout
    check("$ORIGIN/../" + libdir in dyn, "bin/glint has an RPATH of $ORIGIN/../" + libdir)

    with open(os.path.join(work, "scene.yaml"), "w") as f:
        f.write(SCENE)
    r = run([build_glint, "render", "scene.yaml", "-o", "build.exr", "-o", "build.png", "-q"],
            cwd=work)
    check(r.returncode == 0, "build-tree render: " + r.stderr.strip())

    # Inside a private mount namespace: the trees hidden, then the installed glint alone.
    hide = ""
    for tree in (build_dir, source_dir):
        hide += "if [ -d '%s' ]; then mount -t tmpfs tmpfs '%s' || exit 97; fi\n" % (tree, tree)
    py = ""
    if python_dir:
        py = ("PYTHONPATH='%s' '%s' -c 'import glint, numpy; "
              "print(glint.__file__); a = glint.load(\"scene.yaml\").render(); "
              "b = glint.read(\"build.exr\"); "
              "print(\"bit-identical\" if numpy.array_equal(a.view(numpy.uint32), "
              "b.view(numpy.uint32)) else \"differs\")' > python.txt\n"
              % (os.path.join(prefix, python_dir), python))
    script = hide + """
test -e '{glint}' && exit 98
cd '{work}' || exit 99
'{prefix}/bin/glint' render scene.yaml -o installed.exr -o installed.png -q || exit 1
'{prefix}/bin/glint' plugins > plugins.txt || exit 2
'{prefix}/bin/glint' diff build.exr installed.exr > diff_exr.txt
'{prefix}/bin/glint' diff build.png installed.png > diff_png.txt
{py}""".format(glint=build_glint, work=work, prefix=prefix, py=py)
    env = {"PATH": "/usr/bin:/bin", "HOME": tmp}
    hidden = False
    for unshare in (["unshare", "--mount", "--propagation", "private"],
                    ["unshare", "--map-root-user", "--mount", "--propagation", "private"]):
        r = run(unshare + ["sh", "-c", script], env=env)
        if r.returncode != 97 and "unshare failed" not in r.stderr:
            hidden = True
            break
    if not hidden:
        # No mount namespace here (an unprivileged container): the trees stay visible, but the
        # environment is still empty and no installed file names them (checked above).
        print("note: cannot hide the source and build trees (no mount namespace)")
        visible = "\n".join(line for line in script.splitlines()
                            if "mount -t tmpfs" not in line and not line.startswith("test -e"))
        r = run(["sh", "-c", visible], env=env)
    check(r.returncode == 0, "installed render with the trees hidden=%s (exit %d): %s"
          % (hidden, r.returncode, r.stderr.strip()))
    if r.returncode == 0:
        for name in ("diff_exr.txt", "diff_png.txt"):
            text = open(os.path.join(work, name)).read()
            check("max abs   0 0 0\n" in text, name + ": " + text.split("\n")[1])
        listing = open(os.path.join(work, "plugins.txt")).read()
        for so in installed_plugins:
            check("(" + os.path.join(plugin_dir, so) + ")" in listing,
                  "glint plugins lists " + os.path.join(plugin_dir, so))
        check(build_dir not in listing and source_dir not in listing,
              "glint plugins names nothing in the build or source tree")
        if python_dir:
            text = open(os.path.join(work, "python.txt")).read()
            check(text.startswith(os.path.join(prefix, python_dir)) and "bit-identical" in text,
                  "installed Python module renders the build tree's pixels: " +
                  text.replace("\n", " "))

    # Trust (src/plugin/plugin_trust.cpp): a root-owned tree serves every user, a user's own
    # tree serves that user, a tree owned by someone else is refused. Needs root to switch users.
    if os.geteuid() == 0 and shutil.which("setpriv"):
        nobody = ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"]
        os.chmod(tmp, 0o755)
        user_work = os.path.join(tmp, "user-work")
        os.makedirs(user_work)
        shutil.copy(os.path.join(work, "scene.yaml"), user_work)
        os.chown(user_work, 65534, 65534)
        r = run(nobody + [os.path.join(prefix, "bin/glint"), "render", "scene.yaml", "-o",
                          "user.exr", "-q"], cwd=user_work, env=env)
        check(r.returncode == 0, "user 65534 renders from the root-owned tree: " + r.stderr.strip())
        if r.returncode == 0:
            d = run([build_glint, "diff", os.path.join(work, "build.exr"),
                     os.path.join(user_work, "user.exr")]).stdout
            check("max abs   0 0 0\n" in d, "user 65534's render equals the build tree's")
        user_prefix = os.path.join(tmp, "user-prefix")
        shutil.copytree(prefix, user_prefix, symlinks=True)
        for root, dirs, files in os.walk(user_prefix):
            for name in dirs + files + ["."]:
                os.lchown(os.path.join(root, name), 65534, 65534)
        user_plugins = os.path.join(user_prefix, libdir, "glint", "plugins")
        r = run(nobody + [os.path.join(user_prefix, "bin/glint"), "render", "scene.yaml", "-o",
                          "own.exr", "-q"], cwd=user_work, env=env)
        check(r.returncode == 0 and os.path.isfile(os.path.join(user_work, "own.exr")),
              "user 65534 renders from its own tree: " + r.stderr.strip())
        r = run([os.path.join(user_prefix, "bin/glint"), "render", "scene.yaml", "-o",
                 "refused.exr", "-q"], cwd=work, env=env)
        refusal = 'plugin folder "%s": owned by user 65534, not by you or root' % user_plugins
        check(r.returncode == 2 and refusal in r.stderr,
              "root refuses user 65534's tree (exit %d): %s" % (r.returncode, r.stderr.strip()))
    else:
        print("note: not root, the trust cases with another user are skipped")
finally:
    shutil.rmtree(tmp, ignore_errors=True)

if failures:
    sys.exit("%d checks failed" % len(failures))
