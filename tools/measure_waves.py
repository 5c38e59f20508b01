#!/usr/bin/env python3
"""Measures POV-Ray's ripples and waves normals (docs/povray-compat.md "Normals").

usage: tools/measure_waves.py OUT_DIR [--count N]

For k = 1..N it renders, with POV-Ray 3.7, the plane y = 0 under `normal { ripples 0.2k }` (and
`waves 0.2k`) with `global_settings { number_of_waves k }`, seen from straight above (orthographic,
4×4 units about the origin, 128×128, 16-bit linear PPM), lit by a parallel light from +y, from
(1, 1, 0) and from (0, 1, 1); the three diffuse values give the perturbed normal at every pixel.
It then fits, by Gauss-Newton on all three images, the model

    N' = normalize(N + A · Σ_i w_i(r_i) · (P − c_i)/r_i),  r_i = |P − c_i|
    ripples: w_i(r) = sin(2π r)          waves: w_i(r) = sin(2π s_i r)/s_i

the centres c_1..c_{k-1} known from the counts before (each count adds one centre to the ones
before: measured), so only c_k (ripples) or s_k (waves) and A are free. Prints the centres and
factors; the residual RMS is that of the 16-bit quantisation (4e-6) when the model holds.
Pure Python (no numpy); several minutes.
"""
import argparse
import math
import subprocess
from pathlib import Path

SCENE = """#version 3.7;
global_settings {{ assumed_gamma 1 ambient_light 0 number_of_waves {k} }}
camera {{ orthographic sky z location <0, 10, 0> look_at <0, 0, 0> right x*4 up z*4 }}
light_source {{ <{lx}, 10, {lz}> color 1 parallel point_at <0, 0, 0> }}
plane {{ y, 0 pigment {{ rgb 1 }} finish {{ ambient 0 diffuse 1 }} normal {{ {pattern} {amount} }} }}
"""
LIGHTS = {"top": (0, 0), "px": (10, 0), "pz": (0, 10)}
SIZE, WIDTH = 128, 4.0
TWO_PI = 2 * math.pi


def read_ppm(path):
    data = path.read_bytes()
    fields, i = [], 0
    while len(fields) < 4:
        while data[i:i + 1].isspace():
            i += 1
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        fields.append(data[i:j])
        i = j
    i += 1
    w, h, top = int(fields[1]), int(fields[2]), int(fields[3])
    return [[int.from_bytes(data[i + 6 * (y * w + x):i + 6 * (y * w + x) + 2], "big") / top
             for x in range(w)] for y in range(h)]


def render(out, pattern, k):
    images = {}
    for name, (lx, lz) in LIGHTS.items():
        pov = out / f"{pattern}{k}_{name}.pov"
        ppm = pov.with_suffix(".ppm")
        pov.write_text(SCENE.format(k=k, lx=lx, lz=lz, pattern=pattern, amount=0.2 * k))
        subprocess.run(["povray", "-D", f"+W{SIZE}", f"+H{SIZE}", "-A", "File_Gamma=1.0", "+FP16",
                        f"+O{ppm}", str(pov)], check=True, capture_output=True)
        images[name] = read_ppm(ppm)
    # The image's right is world −x (POV-Ray is left-handed), its top +z.
    points = []
    for j in range(0, SIZE, 4):
        for i in range(0, SIZE, 4):
            x = WIDTH / 2 - (i + 0.5) * WIDTH / SIZE
            z = WIDTH / 2 - (j + 0.5) * WIDTH / SIZE
            points.append((x, z, images["top"][j][i], images["px"][j][i], images["pz"][j][i]))
    return points


def residuals(points, amplitude, centres, factors):
    s2 = 1 / math.sqrt(2)
    out = []
    for x, z, top, px, pz in points:
        n = [0.0, 1.0, 0.0]
        for (cx, cy, cz), s in zip(centres, factors):
            d = (x - cx, -cy, z - cz)
            r = math.sqrt(d[0] ** 2 + d[1] ** 2 + d[2] ** 2)
            w = amplitude * math.sin(TWO_PI * s * r) / (s * r)
            n = [n[a] + w * d[a] for a in range(3)]
        length = math.sqrt(sum(v * v for v in n))
        n = [v / length for v in n]
        out += [max(0, n[1]) - top, max(0, (n[0] + n[1]) * s2) - px,
                max(0, (n[2] + n[1]) * s2) - pz]
    return out


def gauss_newton(f, params, iterations=8):
    for _ in range(iterations):
        r0 = f(params)
        jac = []
        for k in range(len(params)):
            q = list(params)
            q[k] += 1e-6
            jac.append([(a - b) / 1e-6 for a, b in zip(f(q), r0)])
        n = len(params)
        m = [[sum(a * b for a, b in zip(jac[i], jac[j])) for j in range(n)] +
             [-sum(a * b for a, b in zip(jac[i], r0))] for i in range(n)]
        for c in range(n):
            p = max(range(c, n), key=lambda r: abs(m[r][c]))
            m[c], m[p] = m[p], m[c]
            for r in range(n):
                if r != c and m[c][c] != 0:
                    f_ = m[r][c] / m[c][c]
                    m[r] = [a - f_ * b for a, b in zip(m[r], m[c])]
        params = [params[i] + m[i][n] / m[i][i] for i in range(n)]
    rms = math.sqrt(sum(v * v for v in f(params)) / len(f(params)))
    return params, rms


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--count", type=int, default=10)
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    centres = []
    grid = [-1.5 + 0.25 * i for i in range(13)]
    for k in range(1, args.count + 1):
        points = render(out, "ripples", k)
        coarse = points[::4]
        best = min((sum(v * v for v in residuals(coarse, 0.2, centres + [(x, y, z)], [1] * k)),
                    (x, y, z)) for x in grid for y in grid for z in grid)[1]
        fitted, rms = gauss_newton(
            lambda p: residuals(points, p[0], centres + [tuple(p[1:])], [1] * k),
            [0.2, *best])
        centres.append(tuple(fitted[1:]))
        print(f"ripples centre {k}: {fitted[1]:.6f} {fitted[2]:.6f} {fitted[3]:.6f} "
              f"amplitude/amount·n {fitted[0]:.6f} rms {rms:.2e}", flush=True)
    factors = []
    for k in range(1, args.count + 1):
        points = render(out, "waves", k)
        best = min((sum(v * v for v in residuals(points[::4], 0.2, centres[:k], factors + [s])), s)
                   for s in [0.02 + 0.005 * i for i in range(600)])[1]
        fitted, rms = gauss_newton(
            lambda p: residuals(points, p[0], centres[:k], factors + [p[1]]), [0.2, best])
        factors.append(fitted[1])
        print(f"waves factor {k}: {fitted[1]:.6f} amplitude/amount·n {fitted[0]:.6f} "
              f"rms {rms:.2e}", flush=True)


if __name__ == "__main__":
    main()
