"""The glint Python module (docs/python.md), against the CLI and closed forms.

Run by ctest (test python_module) with PYTHONPATH holding the built module and GLINT_BINARY the
CLI of the same build; plain unittest, Debian's python3 and python3-numpy.
"""
import os
import subprocess
import tempfile
import unittest

import numpy as np

import glint

GLINT = os.environ["GLINT_BINARY"]

# A red sphere lit by one point light on a background of exact binary fractions: a camera ray
# that misses returns the background, and the box filter's mean of equal samples is exact.
SCENE = """glint: 1
image: {resolution: [32, 24], spp: 2}
camera: {type: perspective, position: [0, 0, 5], look_at: [0, 0, 0], up: [0, 1, 0], fov: 40}
background: [0.25, 0.5, 0.75]
materials:
  red: {type: hall, preset: plastic, color: [0.8, 0.15, 0.1]}
shapes:
  - {type: sphere, center: [0, 0, 0], radius: 1, material: red}
lights:
  - {type: point, position: [-4, 6, 5], intensity: [0.9, 0.9, 0.85]}
"""

# A sphere with a misspelt key: validation's exact message (file:line:col: error: ...).
BROKEN = """glint: 1
image: {resolution: [32, 24], spp: 1}
camera: {type: perspective, position: [0, 0, 5], look_at: [0, 0, 0], up: [0, 1, 0], fov: 40}
shapes:
  - {type: sphere, center: [0, 0, 0], raduis: 1}
"""


class GlintModuleTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="glint-python-test-")
        cls.dir = cls.tmp.name
        cls.scene = os.path.join(cls.dir, "scene.yaml")
        with open(cls.scene, "w") as f:
            f.write(SCENE)
        cls.broken = os.path.join(cls.dir, "broken.yaml")
        with open(cls.broken, "w") as f:
            f.write(BROKEN)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def cli(self, *args):
        return subprocess.run([GLINT, *args], cwd=self.dir, capture_output=True, text=True)

    def test_render_matches_the_cli_exr_bit_for_bit(self):
        cli_exr = os.path.join(self.dir, "cli.exr")
        r = self.cli("render", "scene.yaml", "-o", cli_exr, "-q", "--threads", "2")
        self.assertEqual(r.returncode, 0, r.stderr)
        image = glint.load(self.scene).render(threads=1)
        self.assertEqual(image.dtype, np.float32)
        self.assertEqual(image.shape, (24, 32, 3))
        cli = glint.read(cli_exr)
        self.assertEqual(cli.shape, image.shape)
        # Bit patterns, so that -0 against +0 or a NaN would fail too.
        self.assertTrue(np.array_equal(cli.view(np.uint32), image.view(np.uint32)))

    def test_corner_is_the_background_and_centre_is_the_sphere(self):
        image = glint.load(self.scene).render()
        self.assertEqual(image[0, 0].tolist(), [0.25, 0.5, 0.75])
        self.assertEqual(image[23, 31].tolist(), [0.25, 0.5, 0.75])
        # The sphere (red plastic) covers the centre: red dominates and it is not background.
        centre = image[12, 16]
        self.assertGreater(centre[0], centre[1])
        self.assertGreater(centre[0], centre[2])

    def test_overrides_change_pixels_as_expected(self):
        background = glint.load(self.scene, set=["background=[0.5, 0.25, 0.125]"]).render()
        self.assertEqual(background[0, 0].tolist(), [0.5, 0.25, 0.125])
        # The sphere (radius 1 at distance 5) is a disc of radius tan(asin(1/5)) = 0.204 on the
        # image plane at distance 1. At fov 40 the frame's half height is at most tan 20 deg =
        # 0.364 (fov vertical) or 0.273 (fov horizontal, 32:24): row 1's centre, 10.5 of 12
        # half-rows up, is at >= 0.239 > 0.204, background. At fov 10 the frame's corner is at
        # most 0.146 from the axis (tan 5 deg = 0.0875 for the longer side): all sphere.
        wide = glint.load(self.scene).render()
        narrow = glint.load(self.scene, set=["camera.fov=10"]).render()
        self.assertEqual(wide[1, 16].tolist(), [0.25, 0.5, 0.75])
        self.assertNotEqual(narrow[1, 16].tolist(), [0.25, 0.5, 0.75])
        self.assertNotEqual(narrow[0, 0].tolist(), [0.25, 0.5, 0.75])

    def test_render_arguments_override_the_image_settings(self):
        scene = glint.load(self.scene)
        self.assertEqual((scene.width, scene.height, scene.spp), (32, 24, 2))
        image = scene.render(width=16, height=12, spp=1)
        self.assertEqual(image.shape, (12, 16, 3))
        cli_exr = os.path.join(self.dir, "small.exr")
        r = self.cli("render", "scene.yaml", "-o", cli_exr, "-q", "--width", "16", "--height",
                     "12", "--spp", "1")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(np.array_equal(glint.read(cli_exr).view(np.uint32),
                                       image.view(np.uint32)))

    def test_write_uses_the_cli_output_code(self):
        image = glint.load(self.scene).render()
        exr = os.path.join(self.dir, "py.exr")
        png = os.path.join(self.dir, "py.png")
        glint.write(image, exr)
        glint.write(image, png)
        self.assertTrue(np.array_equal(glint.read(exr).view(np.uint32), image.view(np.uint32)))
        cli_png = os.path.join(self.dir, "cli.png")
        r = self.cli("render", "scene.yaml", "-o", cli_png, "-q")
        self.assertEqual(r.returncode, 0, r.stderr)
        # The same OCIO display transform and quantisation: equal decoded pixels.
        self.assertTrue(np.array_equal(glint.read(png), glint.read(cli_png)))

    def test_broken_scene_raises_glints_message(self):
        with self.assertRaises(glint.Error) as caught:
            glint.load(self.broken)
        expected = (self.broken + ":5:39: error: shapes[0] key \"raduis\": unknown (expected "
                    "one of: center, graze_tolerance, material, radius, transform, type, "
                    "visibility)")
        self.assertEqual(str(caught.exception), expected)
        self.assertEqual(caught.exception.kind, "scene")
        self.assertEqual(caught.exception.diagnostics, [expected])
        self.assertIsInstance(caught.exception, RuntimeError)
        # The CLI prints the same line (with the path as it was given).
        r = self.cli("check", self.broken)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(r.stderr.strip(), expected)

    def test_errors_of_arguments_and_files(self):
        with self.assertRaises(glint.Error) as caught:
            glint.load(os.path.join(self.dir, "missing.yaml"))
        self.assertEqual(caught.exception.kind, "missing_file")
        with self.assertRaises(glint.Error) as caught:
            glint.load(self.scene).render(width=0)
        self.assertEqual(str(caught.exception), "error: Scene.render(width, height, spp): width "
                         "expected an integer in [1, 65536], got 0")
        with self.assertRaises(glint.Error) as caught:
            glint.load(self.scene, set=["camera.nothing.fov=3"])
        self.assertEqual(caught.exception.kind, "scene")
        with self.assertRaises(glint.Error) as caught:
            glint.write(np.zeros((4, 4), np.float32), os.path.join(self.dir, "x.exr"))
        self.assertEqual(str(caught.exception),
                         "error: glint.write: expected an array of shape (height, width, 3), got (4, 4)")


if __name__ == "__main__":
    unittest.main()
