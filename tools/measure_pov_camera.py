#!/usr/bin/python3
"""Measures the ray direction of every pixel of a POV-Ray camera (docs/povray-compat.md
"Angular cameras"): renders an empty scene whose sky_sphere colour is (d + 1)/2 for the unit ray
direction d (POV-Ray 3.7, -D -A -GA +FE, half floats: about 5e-4 per component) and prints the
direction at the pixels asked for, or "black" where POV-Ray shot no ray (the background is
rgb <0.25, 0.5, 0.75>, so a black pixel is not a missed ray).

Usage: measure_pov_camera.py 'CAMERA ITEMS' WIDTH HEIGHT [PX,PY ...]
  e.g. measure_pov_camera.py 'fisheye angle 180 right x up y' 160 120 80,60 20,60
Without pixels it prints the centre row and column every tenth of the image. x0, y0 printed
are the pixel centre's offsets in [-1/2, 1/2] across and up.
"""
import pathlib
import re
import subprocess
import sys
import tempfile

SKY = """#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.25, 0.5, 0.75> }
sky_sphere { pigment { average pigment_map {
  [1 function { (x + 1)/2 } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
  [1 function { (y + 1)/2 } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
  [1 function { (z + 1)/2 } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
} } }
camera { %s }
"""


def render(camera, width, height):
    with tempfile.TemporaryDirectory() as tmp:
        d = pathlib.Path(tmp)
        (d / "c.pov").write_text(SKY % camera)
        subprocess.run(["povray", "+Ic.pov", "+Oc.exr", "+W%d" % width, "+H%d" % height, "-D",
                        "-A", "-GA", "+FE", "-V"], cwd=d, capture_output=True, check=True)
        out = subprocess.run(["oiiotool", "--dumpdata", str(d / "c.exr")], capture_output=True,
                             text=True, check=True).stdout
    pixels = {}
    for line in out.splitlines():
        m = re.match(r"\s*Pixel \((\d+), (\d+)\):\s*(.*)", line)
        if m:
            pixels[(int(m[1]), int(m[2]))] = [float(v) for v in m[3].split()[:3]]
    return pixels


def main():
    camera, width, height = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    pixels = render(camera, width, height)
    asked = [tuple(int(v) for v in p.split(",")) for p in sys.argv[4:]]
    if not asked:
        asked = [(x, height // 2) for x in range(0, width, max(1, width // 10))]
        asked += [(width // 2, y) for y in range(0, height, max(1, height // 10))]
    for px, py in asked:
        c = pixels[(px, py)]
        x0, y0 = (px + 0.5) / width - 0.5, 0.5 - (py + 0.5) / height
        where = "%4d %4d  x0 %+.5f y0 %+.5f  " % (px, py, x0, y0)
        if c == [0.0, 0.0, 0.0]:
            print(where + "black")
        else:
            print(where + "d %+.4f %+.4f %+.4f" % tuple(2 * v - 1 for v in c))


if __name__ == "__main__":
    main()
