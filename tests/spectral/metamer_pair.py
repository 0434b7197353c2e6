#!/usr/bin/env python3
"""The metamer pair of scenes/13-metamerism.json, derived from colord-data's CIE tables.

Surface 1 is the test-colour sample TCS01. Surface 2 is TCS01 plus a "metameric black" b(lambda):
a reflectance difference that D65 cannot see, because it is orthogonal to D65(lambda) x(lambda),
D65(lambda) y(lambda) and D65(lambda) z(lambda) in exactly the sums LightLab makes
(docs/spectral.md#xyz: 1 nm steps from 380 to 780 nm, every table read by linear interpolation).

  b = alpha (f - W^T (W W^T)^-1 W f)

where f(lambda) = sin(2 pi (lambda - 380 nm) / 100 nm) at the 5 nm knots of surface 2, W the 3 x 81
matrix of what each knot contributes to X, Y, Z under D65 (its hat function times D65 times the
colour-matching function, summed at 1 nm), and alpha the largest factor that keeps surface 2 within
[0.02, 0.98]. Under D65 the two surfaces therefore have the same XYZ (up to the six decimals written);
any other light weighs b differently and tells them apart.

  python3 tests/spectral/metamer_pair.py            prints surface 2 as the scene's inline spectrum
  python3 tests/spectral/metamer_pair.py --check F  exits 1 unless F's second surface is that spectrum
Plain python3 (no numpy). The colord folder: $LIGHTLAB_COLORD_DIR or /usr/share/colord.
"""
import json
import math
import os
import sys

COLORD = os.environ.get("LIGHTLAB_COLORD_DIR", "/usr/share/colord")
BASE_SAMPLE = "TCS01"
PERIOD_NM = 100.0
KNOTS = [380 + 5 * k for k in range(81)]
LOW, HIGH = 0.02, 0.98


def read_cgats(path):
    """Sets of a CGATS file as (name, {nm: value}); the SPEC_ fields give the wavelengths."""
    fields, sets, state = [], [], None
    for line in open(path, encoding="utf-8"):
        words = line.split()
        if not words:
            continue
        if words[0] == "BEGIN_DATA_FORMAT":
            state = "format"
        elif words[0] == "END_DATA_FORMAT":
            state = None
        elif words[0] == "BEGIN_DATA":
            state = "data"
        elif words[0] == "END_DATA":
            state = None
        elif state == "format":
            fields += words
        elif state == "data":
            name, spectrum = "set %d" % (len(sets) + 1), {}
            for field, word in zip(fields, words):
                if field == "SAMPLE_ID":
                    name = word
                elif field.startswith("SPEC_"):
                    nm = float(field[5:])
                    spectrum[nm / 1000 if nm > 2000 else nm] = float(word)
            sets.append((name, spectrum))
    return sets


def linear(table):
    """The spectrum read linearly between its samples, its end values outside (docs/spectral.md#spectrum)."""
    nm = sorted(table)

    def at(x):
        if x <= nm[0]:
            return table[nm[0]]
        if x >= nm[-1]:
            return table[nm[-1]]
        lo, hi = 0, len(nm) - 1
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if nm[mid] <= x:
                lo = mid
            else:
                hi = mid
        t = (x - nm[lo]) / (nm[hi] - nm[lo])
        return table[nm[lo]] + t * (table[nm[hi]] - table[nm[lo]])

    return at


def knot_weights(light):
    """W[c][k]: what knot k of a 5 nm reflectance adds to X, Y, Z under `light` (1 nm sums)."""
    cmf = [linear(s) for _, s in read_cgats(os.path.join(COLORD, "cmf", "CIE1931-2deg-XYZ.cmf"))]
    weights = [[0.0] * len(KNOTS) for _ in range(3)]
    for nm in range(380, 781):
        k, t = min((nm - 380) // 5, len(KNOTS) - 2), ((nm - 380) % 5) / 5.0
        if nm == 780:
            k, t = len(KNOTS) - 2, 1.0
        for c in range(3):
            w = light(nm) * cmf[c](nm)
            weights[c][k] += (1 - t) * w
            weights[c][k + 1] += t * w
    return weights


def solve3(a, b):
    """a x = b for a 3 x 3 matrix, by Cramer's rule."""
    def det(m):
        return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
    d = det(a)
    out = []
    for i in range(3):
        m = [row[:] for row in a]
        for r in range(3):
            m[r][i] = b[r]
        out.append(det(m) / d)
    return out


def metamer():
    d65 = linear(read_cgats(os.path.join(COLORD, "illuminant", "CIE-D65.sp"))[0][1])
    tcs = dict(read_cgats(os.path.join(COLORD, "ref", "CIE-TCS.sp")))
    base = [tcs[BASE_SAMPLE][nm] for nm in KNOTS]
    w = knot_weights(d65)
    f = [math.sin(2 * math.pi * (nm - 380) / PERIOD_NM) for nm in KNOTS]
    gram = [[sum(w[i][k] * w[j][k] for k in range(len(KNOTS))) for j in range(3)] for i in range(3)]
    coeff = solve3(gram, [sum(w[i][k] * f[k] for k in range(len(KNOTS))) for i in range(3)])
    black = [f[k] - sum(coeff[i] * w[i][k] for i in range(3)) for k in range(len(KNOTS))]
    alpha = min(((HIGH - r) / b if b > 0 else (LOW - r) / b) for r, b in zip(base, black) if b != 0)
    return [round(r + alpha * b, 6) for r, b in zip(base, black)]


def main():
    values = metamer()
    if len(sys.argv) == 3 and sys.argv[1] == "--check":
        scene = json.load(open(sys.argv[2], encoding="utf-8"))
        written = scene["objects"][1]["material"]["diffuse_spectrum"]
        same = written["nm"] == KNOTS and len(written["values"]) == len(values) and all(
            abs(a - b) <= 1e-6 for a, b in zip(written["values"], values))
        print("%s: objects[1].material.diffuse_spectrum %s the metamer of %s" %
              (sys.argv[2], "is" if same else "is NOT", BASE_SAMPLE))
        return 0 if same else 1
    print(json.dumps({"nm": KNOTS, "values": values}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
