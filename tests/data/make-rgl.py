#!/usr/bin/env python3
"""Writes small RGL tensor files (.bsdf) for the tests, apart from alta.

    python3 make-rgl.py KIND OUT

The files follow the tensor_file layout: the 12 bytes "tensor_file\\0",
version 1.0, a uint32 count of fields, then per field a uint16 name length
and the name, a uint16 number of dimensions, a uint8 element type (1 uint8,
5 uint32, 10 float32, 11 float64), a uint64 offset and one uint64 per
dimension; each field's data at its offset (rounded up to 8 bytes),
little-endian, row-major.

The material is isotropic: theta_i nodes 0, 0.5, 1 (radians), one phi_i
node 0, a 6 x 5 vndf grid of density 1 + x (x, y the grid point in [0, 1]),
an 8 x 4 rgb grid of (0.2, 0.3, 0.4) * (1 + node) + 0.1 x, ndf 2 and sigma
0.5 everywhere, the jacobian flag set, and a valid mask whose bits are set
where the outgoing direction is below the horizon (inverted, as the
database's files are).

KIND:
  good       that material
  spectral   the same with spectra at 450, 550, 650 nm instead of rgb
  aniso      anisotropic: phi_i nodes -pi, -pi/2, 0 (half the circle)
  cut        good, its last 100 bytes cut off
  magic      good, its magic "tensor_fila"
  offset     good, the rgb field's offset beyond the end of the file
  shape      good, the vndf's shape 2^32 x 2^32 x 6 x 5
  dtype      good, theta_i written as float64
  missing    good without its vndf
  nan        good, one rgb value NaN (node 1, channel 0, row 2, column 3)
"""
import math
import struct
import sys

UINT8, UINT32, FLOAT32, FLOAT64 = 1, 5, 10, 11


def tensor_file(fields, magic=b"tensor_file\0"):
    table = 12 + 2 + 4 + sum(2 + len(n) + 2 + 1 + 8 + 8 * len(s) for n, _, s, _ in fields)
    head = magic + bytes([1, 0]) + struct.pack("<I", len(fields))
    body = b""
    at = (table + 7) // 8 * 8
    for name, dtype, shape, data in fields:
        head += struct.pack("<H", len(name)) + name.encode() + struct.pack("<HBQ", len(shape), dtype, at)
        head += b"".join(struct.pack("<Q", n) for n in shape)
        body += b"\0" * (at - table - len(body)) + data
        at = (table + len(body) + 7) // 8 * 8
    return head + body


def f32(values):
    return struct.pack("<%df" % len(values), *values)


def material(kind):
    thetas = [0.0, 0.5, 1.0]
    phis = [-math.pi, -math.pi / 2, 0.0] if kind == "aniso" else [0.0]
    vw, vh, w, h = 6, 5, 8, 4
    nodes = len(phis) * len(thetas)
    vndf = [1 + i / (vw - 1) for _ in range(nodes) for j in range(vh) for i in range(vw)]
    rgb = []
    for n in range(nodes):
        for c in range(3):
            for j in range(h):
                for i in range(w):
                    rgb.append((0.2 + 0.1 * c) * (1 + n % 3) + 0.1 * i / (w - 1))
    if kind == "nan":
        rgb[((1 * 3 + 0) * h + 2) * w + 3] = float("nan")
    # The mask, inverted: set where the outgoing direction is below the
    # horizon. The vndf 1 + x warps grid x to u = sqrt(1 + 3 x / (w - 1)) - 1
    # (the inverse of (u + u^2 / 2) / 1.5), theta_h = u^2 pi / 2.
    bits = []
    for n in range(nodes):
        ti, pi_ = thetas[n % 3], phis[n // 3]
        wi = (math.sin(ti) * math.cos(pi_), math.sin(ti) * math.sin(pi_), math.cos(ti))
        for j in range(h):
            for i in range(w):
                u = math.sqrt(1 + 3 * i / (w - 1)) - 1
                th, ph = u * u * math.pi / 2, (2 * j / (h - 1) - 1) * math.pi + (pi_ if len(phis) == 1 else 0)
                m = (math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th))
                d = 2 * sum(a * b for a, b in zip(wi, m))
                bits.append(1 if d * m[2] - wi[2] <= 0 else 0)
    mask = bytes(sum(b << (7 - k) for k, b in enumerate(bits[i:i + 8])) for i in range(0, len(bits), 8))
    np_, nt = len(phis), len(thetas)
    fields = [
        ("version", UINT32, [2], struct.pack("<II", 1, 0)),
        ("description", UINT8, [9], b"synthetic"),
        ("phi_i", FLOAT32, [np_], f32(phis)),
        ("theta_i", FLOAT64, [nt], struct.pack("<3d", *thetas)) if kind == "dtype"
        else ("theta_i", FLOAT32, [nt], f32(thetas)),
        ("sigma", FLOAT32, [2, 16], f32([0.5] * 32)),
        ("ndf", FLOAT32, [2, 16], f32([2.0] * 32)),
        ("vndf", FLOAT32, [1 << 32, 1 << 32, vh, vw] if kind == "shape" else [np_, nt, vh, vw], f32(vndf)),
        ("luminance", FLOAT32, [np_, nt, h, w], f32([0.3] * (nodes * h * w))),
    ]
    if kind == "spectral":
        fields.append(("wavelengths", FLOAT32, [3], f32([450, 550, 650])))
        fields.append(("spectra", FLOAT32, [np_, nt, 3, h, w], f32(rgb)))
    else:
        fields.append(("rgb", FLOAT32, [np_, nt, 3, h, w], f32(rgb)))
    fields.append(("jacobian", UINT8, [1], b"\1"))
    fields.append(("valid", UINT8, [len(mask)], mask))
    if kind == "missing":
        fields = [f for f in fields if f[0] != "vndf"]
    data = tensor_file(fields, b"tensor_fila\0" if kind == "magic" else b"tensor_file\0")
    if kind == "offset":
        # The rgb entry of the table: its offset is the 8 bytes after its
        # name, ndim and type.
        at = data.index(b"\x03\x00rgb") + 2 + 3 + 2 + 1
        data = data[:at] + struct.pack("<Q", len(data) + 64) + data[at + 8:]
    if kind == "cut":
        data = data[:-100]
    return data


def main():
    kind, out = sys.argv[1], sys.argv[2]
    with open(out, "wb") as f:
        f.write(material(kind))


main()
