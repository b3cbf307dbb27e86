"""Colour from spectra by the definition, for the color-* cases.

X = integral f S x-bar dl / integral S y-bar dl (alta-color(1)), with f a
dataset's values joined by straight lines between its wavelengths and zero
outside them, and S and the CIE 1931 observer linear between the CIE's
5 nm rows, which this reads from libalta/src/color/tables.cpp (a fact
table, checked by the unit tests against published figures). The integral
is the midpoint rule at 0.002 nm: a quadrature of its own, sharing no code
with alta's exact one, whose own error is below 1e-8 relative.
"""
import os
import re

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


def _tables():
    src = open(os.path.join(ROOT, "libalta", "src", "color", "tables.cpp")).read()
    cmf_text = src.split("kCie1931{{")[1].split("}};")[0]
    num = r"([-\d.e+]+)"
    cmf = [tuple(float(v) for v in m)
           for m in re.findall(r"\{%s, %s, %s\}" % (num, num, num), cmf_text)]
    d65_text = src.split("kD65{{")[1].split("}};")[0]
    d65 = [float(v) for line in d65_text.splitlines()
           for v in re.findall(r"([\d.]+),", line.split("//")[0])]
    assert len(cmf) == 95 and len(d65) == 95, (len(cmf), len(d65))
    return cmf, d65


CMF, D65 = _tables()


def _at(rows, l):
    """A table's value at l nm: linear between its rows, zero outside."""
    u = (l - 360) / 5
    i = min(int(u), 93)
    t = u - i
    a, b = rows[i], rows[i + 1]
    if isinstance(a, tuple):
        return tuple(a[k] + (b[k] - a[k]) * t for k in range(3))
    return a + (b - a) * t


def weights(waves, h=0.002):
    """W[k][j]: the part of X, Y, Z (k) the value at waves[j] gives, under D65."""
    n = len(waves)
    w = [[0.0] * n for _ in range(3)]
    den = 0.0
    j = 0
    for s in range(int(round((830 - 360) / h))):
        l = 360 + (s + 0.5) * h
        c = _at(CMF, l)
        p = _at(D65, l)
        den += p * c[1] * h
        if l < waves[0] or l > waves[-1]:
            continue
        while j + 2 < n and l > waves[j + 1]:
            j += 1
        t = (l - waves[j]) / (waves[j + 1] - waves[j])
        for k in range(3):
            q = p * c[k] * h
            w[k][j] += q * (1 - t)
            w[k][j + 1] += q * t
    return [[v / den for v in row] for row in w]


def apply(w, values):
    return [sum(wk[j] * values[j] for j in range(len(values))) for wk in w]


# IEC 61966-2-1:1999: linear sRGB from XYZ.
XYZ_TO_SRGB = [[3.2406, -1.5372, -0.4986], [-0.9689, 1.8758, 0.0415], [0.0557, -0.2040, 1.0570]]


def read_astm(path):
    """The wavelengths and the rows of values of an ASTM file of spectra."""
    lines = open(path).read().split("\n")
    v = next(i for i, l in enumerate(lines) if l.startswith("VARS "))
    names = lines[v][5:].split(",")
    waves = [float(n[:-2]) for n in names[4:]]
    rows = [[float(x) for x in l.split(",")[4:]] for l in lines[v + 1:] if l.strip()]
    return waves, rows


def read_alta_text(path, dim_in):
    """The rows of values of ALTA text, and its header lines."""
    text = open(path).read().split("\n")
    head = [l for l in text if l.startswith("#")]
    rows = [[float(x) for x in l.split()[dim_in:]] for l in text if l.strip() and not l.startswith("#")]
    return head, rows
