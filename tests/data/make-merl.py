#!/usr/bin/env python3
"""Writes a full-size MERL BRDF binary file for the tests (no real one is stored).

    python3 make-merl.py {exact|arbitrary} OUT

Layout (see ../shared/data/README.md): int32 LE dimensions 90 90 180, then
three planes (R, G, B) of 90*90*180 little-endian doubles, index
phi_d + 180*theta_d + 16200*theta_h. Cells with theta_d bin >= 80, and cells
with phi_d bin 179, are -1 in every channel (MERL's mark for cells not
measured): 90*10*180 + 90*80*1 = 169,200 cells, leaving 1,288,800.

Values are small positive raw numbers (before MERL's 1/1500 scaling):
  exact      (1 + m/256) * 2^-e with m in 0..63, e in 0..7: mantissas below
             1.25, where raw -> raw*scale is one-to-one for all three of
             MERL's scales, so the raw number is recoverable from the value.
  arbitrary  n/997 with n in 1..10007: the kind of numbers real files hold.
Green is twice red and blue half of red (exact in binary).
"""
import struct
import sys
from array import array

TH, TD, PD = 90, 90, 180


def raw(kind, i, j, k):
    if kind == "exact":
        return (1 + ((7 * i + 3 * j + k) % 64) / 256) * 2.0 ** -((i + j) % 8)
    return ((131 * i + 71 * j + 29 * k) % 10007 + 1) / 997.0


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in ("exact", "arbitrary"):
        sys.exit(__doc__)
    kind, out = sys.argv[1], sys.argv[2]
    red = array("d")
    dead = [-1.0] * PD
    for i in range(TH):
        for j in range(TD):
            if j >= 80:
                red.extend(dead)
            else:
                red.extend([raw(kind, i, j, k) for k in range(PD - 1)])
                red.append(-1.0)
    green = array("d", (v if v < 0 else 2 * v for v in red))
    blue = array("d", (v if v < 0 else v / 2 for v in red))
    planes = [red, green, blue]
    if sys.byteorder != "little":
        for p in planes:
            p.byteswap()
    with open(out, "wb") as f:
        f.write(struct.pack("<3i", TH, TD, PD))
        for p in planes:
            f.write(p.tobytes())


if __name__ == "__main__":
    main()
