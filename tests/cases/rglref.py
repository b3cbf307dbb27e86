"""An RGL tensor file (.bsdf) reader and BSDF of the Python standard library
alone, for the read-rgl-* cases, written apart from alta's.

It reads the tensor_file layout (magic, version, a table of named fields:
name, ndim, dtype, offset, shape; little-endian) and evaluates the BSDF as
Dupuy and Jakob's parameterization defines it: the half vector's
u_m = (sqrt(2 theta_h / pi), (phi_h - phi_i + pi) / 2 pi) for an isotropic
file, the vndf's piecewise-bilinear density per incident node (normalized,
its marginal and conditional distributions blended linearly between
theta_i nodes), the value grid bilinear at the point the vndf's
distributions map u_m to, times ndf(u_m) / (4 sigma(u_wi)) with the
jacobian flag, divided by cos theta_o. The vndf's sampling (grid point to
u_m) is solved by bisection on its distributions, not by their closed
form, and the measured outgoing direction is the incident one mirrored
about the half vector. Isotropic RGB files only.
"""
import math
import struct

TYPES = {1: ("B", "uint8"), 5: ("I", "uint32"), 10: ("f", "float32"), 11: ("d", "float64")}


def read_fields(path):
    b = open(path, "rb").read()
    if b[:12] != b"tensor_file\0":
        raise ValueError("not a tensor file")
    count = struct.unpack_from("<I", b, 14)[0]
    at, fields = 18, {}
    for _ in range(count):
        n = struct.unpack_from("<H", b, at)[0]
        name = b[at + 2:at + 2 + n].decode()
        at += 2 + n
        ndim, dtype, offset = struct.unpack_from("<HBQ", b, at)
        at += 11
        shape = list(struct.unpack_from("<%dQ" % ndim, b, at))
        at += 8 * ndim
        size = 1
        for s in shape:
            size *= s
        values = list(struct.unpack_from("<%d%s" % (size, TYPES[dtype][0]), b, offset))
        fields[name] = (TYPES[dtype][1], shape, values)
    return (b[12], b[13]), fields


class Grid:
    """Values on a W x H grid over [0, 1]^2, per slice; with cdf, a density."""

    def __init__(self, values, w, h, cdf):
        self.w, self.h, self.cdf = w, h, cdf
        n = w * h
        self.slices = [values[k:k + n] for k in range(0, len(values), n)]
        if not cdf:
            return
        self.cond, self.marg = [], []
        for s in range(len(self.slices)):
            d = self.slices[s]
            rows = []
            for j in range(h):
                acc, row = 0.0, [0.0]
                for i in range(w - 1):
                    acc += (d[j * w + i] + d[j * w + i + 1]) / 2
                    row.append(acc)
                rows.append(row)
            marg, acc = [0.0], 0.0
            for j in range(h - 1):
                acc += (rows[j][-1] + rows[j + 1][-1]) / 2
                marg.append(acc)
            self.slices[s] = [v / acc for v in d]
            self.cond.append([[v / acc for v in row] for row in rows])
            self.marg.append([v / acc for v in marg])

    def cell(self, u, v):
        x = min(max(u, 0.0), 1.0) * (self.w - 1)
        y = min(max(v, 0.0), 1.0) * (self.h - 1)
        i, j = min(int(x), self.w - 2), min(int(y), self.h - 2)
        return i, j, x - i, y - j

    def value(self, s, u, v):
        i, j, a, b = self.cell(u, v)
        d, w = self.slices[s], self.w
        f = (1 - b) * ((1 - a) * d[j * w + i] + a * d[j * w + i + 1]) + \
            b * ((1 - a) * d[(j + 1) * w + i] + a * d[(j + 1) * w + i + 1])
        return f * (self.w - 1) * (self.h - 1) if self.cdf else f

    def distribution(self, weights, u, v):
        """The point of the unit square whose sampling gives (u, v)."""
        i, j, a, b = self.cell(u, v)
        x = y = row = 0.0
        for s, k in weights:
            d, c, m, w = self.slices[s], self.cond[s], self.marg[s], self.w
            e0 = (1 - b) * d[j * w + i] + b * d[(j + 1) * w + i]
            e1 = (1 - b) * d[j * w + i + 1] + b * d[(j + 1) * w + i + 1]
            x += k * (a * e0 + a * a * (e1 - e0) / 2 + (1 - b) * c[j][i] + b * c[j + 1][i])
            r0, r1 = c[j][-1], c[j + 1][-1]
            row += k * ((1 - b) * r0 + b * r1)
            y += k * (m[j] + b * r0 + b * b * (r1 - r0) / 2)
        return (x / row if row > 0 else 0.0), y

    def sample(self, weights, sx, sy):
        lo, hi = 0.0, 1.0
        for _ in range(56):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if self.distribution(weights, 0.0, mid)[1] < sy else (lo, mid)
        v = (lo + hi) / 2
        lo, hi = 0.0, 1.0
        for _ in range(56):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if self.distribution(weights, mid, v)[0] < sx else (lo, mid)
        return (lo + hi) / 2, v


class Bsdf:
    def __init__(self, path):
        self.version, f = read_fields(path)
        self.fields = f
        self.theta = f["theta_i"][2]
        if len(f["phi_i"][2]) > 2:
            raise ValueError("isotropic files only")
        self.jacobian = f["jacobian"][2][0]
        _, s, v = f["ndf"]
        self.ndf = Grid(v, s[1], s[0], False)
        _, s, v = f["sigma"]
        self.sigma = Grid(v, s[1], s[0], False)
        _, s, v = f["vndf"]
        self.vndf = Grid(v, s[3], s[2], True)
        _, s, v = f["rgb"]
        self.rgb = Grid(v, s[4], s[3], False)
        self.w, self.h = s[4], s[3]
        self.mask = f["valid"][2]

    def weights(self, theta):
        t = self.theta
        if theta <= t[0]:
            return [(0, 1.0)]
        for k in range(len(t) - 1):
            if theta <= t[k + 1]:
                a = (theta - t[k]) / (t[k + 1] - t[k])
                return [(k, 1 - a), (k + 1, a)]
        return [(len(t) - 1, 1.0)]

    def factor(self, um, theta_i, wo_z):
        k = 1 / wo_z
        if self.jacobian:
            k *= self.ndf.value(0, *um) / (4 * self.sigma.value(0, math.sqrt(2 * theta_i / math.pi), 0.5))
        return k

    def eval(self, wi, wo):
        h = [a + b for a, b in zip(wi, wo)]
        n = math.sqrt(sum(c * c for c in h))
        h = [c / n for c in h]
        ti = math.atan2(math.hypot(wi[0], wi[1]), wi[2])
        pi_ = math.atan2(wi[1], wi[0])
        th = math.atan2(math.hypot(h[0], h[1]), h[2])
        ph = math.atan2(h[1], h[0]) - pi_
        um = (math.sqrt(2 * th / math.pi), ((ph + math.pi) / (2 * math.pi)) % 1.0)
        w = self.weights(ti)
        s = self.vndf.distribution(w, *um)
        k = self.factor(um, ti, wo[2])
        return [sum(c * self.rgb.value(3 * node + ch, *s) for node, c in w) * k for ch in range(3)]

    def measurement(self, b, x, y):
        """wi, wo, the values and the mask's bit of grid point (x, y) at node b."""
        ti = self.theta[b]
        wi = (math.sin(ti), 0.0, math.cos(ti))
        um = self.vndf.sample([(b, 1.0)], x / (self.w - 1), y / (self.h - 1))
        th, ph = um[0] ** 2 * math.pi / 2, (2 * um[1] - 1) * math.pi
        m = (math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th))
        d = 2 * sum(a * c for a, c in zip(wi, m))
        wo = tuple(d * c - a for a, c in zip(wi, m))
        k = self.factor(um, ti, wo[2])
        n = self.w * self.h
        values = [self.rgb.slices[3 * b + ch][y * self.w + x] * k for ch in range(3)]
        bit = b * n + y * self.w + x
        return wi, wo, values, (self.mask[bit // 8] >> (7 - bit % 8)) & 1
