#!/usr/bin/env python3
"""Hashes the outputs record.sh kept, with the two fields that vary from run
to run set to 0 first:

- a fitted model's FitSummary.seconds, in every model frame of a file made of
  alta frames (Cap'n Proto messages; format/alta.capnp: Frame.model is
  pointer 0 with union tag 3, Model.fit pointer 2, seconds data word 3);
- the figure of ", N s" in fitters' -v lines, and "seconds" in alta-dump's
  JSON and text forms of a model.

  python3 compat.py manifest OUTDIR     one "SHA-256  path" line per file
"""
import hashlib
import os
import re
import struct
import sys


class NotFrames(Exception):
    pass


def _messages(data):
    """Yields (segments, byte offsets of each segment in data) per message."""
    pos = 0
    while pos < len(data):
        if pos + 4 > len(data):
            raise NotFrames()
        count = struct.unpack_from("<I", data, pos)[0] + 1
        if count > 512:
            raise NotFrames()
        table = 4 + 4 * count
        table += table % 8
        if pos + table > len(data):
            raise NotFrames()
        sizes = struct.unpack_from("<%dI" % count, data, pos + 4)
        starts = []
        at = pos + table
        for s in sizes:
            starts.append(at)
            at += 8 * s
        if at > len(data) or sizes[0] == 0:
            raise NotFrames()
        yield starts, sizes
        pos = at


def _word(data, seg_start, index):
    return struct.unpack_from("<Q", data, seg_start + 8 * index)[0]


def _struct_at(data, starts, sizes, seg, index):
    """Follows the struct pointer at word `index` of segment `seg`: returns
    (segment, first data word, data words, pointer words) or None."""
    for _ in range(3):
        if index >= sizes[seg]:
            raise NotFrames()
        p = _word(data, starts[seg], index)
        kind = p & 3
        if p == 0:
            return None
        if kind == 0:
            off = (p >> 2) & 0x3FFFFFFF
            if off & 0x20000000:
                off -= 0x40000000
            dwords = (p >> 32) & 0xFFFF
            pwords = (p >> 48) & 0xFFFF
            first = index + 1 + off
            if first < 0 or first + dwords + pwords > sizes[seg]:
                raise NotFrames()
            return seg, first, dwords, pwords
        if kind == 2:
            double = (p >> 2) & 1
            pad = (p >> 3) & 0x1FFFFFFF
            seg = (p >> 32) & 0xFFFFFFFF
            if seg >= len(sizes) or double:
                raise NotFrames()
            index = pad
            continue
        raise NotFrames()
    raise NotFrames()


def zero_fit_seconds(data):
    """data with every model frame's fit seconds set to 0; raises NotFrames
    when data is not a sequence of Cap'n Proto messages."""
    out = bytearray(data)
    for starts, sizes in _messages(data):
        frame = _struct_at(data, starts, sizes, 0, 0)
        if frame is None:
            continue
        seg, first, dwords, pwords = frame
        if dwords < 1 or pwords < 1:
            continue
        tag = _word(data, starts[seg], first) & 0xFFFF
        if tag != 3:
            continue
        model = _struct_at(data, starts, sizes, seg, first + dwords)
        if model is None:
            continue
        mseg, mfirst, mdwords, mpwords = model
        if mpwords < 3:
            continue
        fit = _struct_at(data, starts, sizes, mseg, mfirst + mdwords + 2)
        if fit is None:
            continue
        fseg, ffirst, fdwords, _ = fit
        if fdwords >= 4:
            at = starts[fseg] + 8 * (ffirst + 3)
            out[at:at + 8] = b"\0" * 8
    return bytes(out)


NUMBER = rb"[0-9]+(?:\.[0-9]+)?(?:e-?[0-9]+)?"
# "..., 0.019 s;" in a fitter's -v line; "seconds": 0.02 in alta-dump's
# JSON, seconds = 0.02 in its text form.
SECONDS = [(re.compile(rb"(, )" + NUMBER + rb"( s\b)"), rb"\g<1>0\g<2>"),
           (re.compile(rb'("seconds": ?|seconds = )' + NUMBER), rb"\g<1>0")]


def normalized(data):
    if data[:4] in (b"\0\0\0\0", b"\1\0\0\0", b"\2\0\0\0"):
        try:
            return zero_fit_seconds(data)
        except (NotFrames, struct.error):
            pass
    for pattern, replacement in SECONDS:
        data = pattern.sub(replacement, data)
    return data


def manifest(root):
    lines = []
    for d, _, files in os.walk(root):
        for f in files:
            p = os.path.join(d, f)
            if os.path.islink(p):
                continue
            with open(p, "rb") as fh:
                data = fh.read()
            rel = os.path.relpath(p, root)
            lines.append("%s  %s" % (hashlib.sha256(normalized(data)).hexdigest(), rel))
    for line in sorted(lines, key=lambda l: l[66:]):
        print(line)


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] != "manifest":
        sys.exit("usage: compat.py manifest OUTDIR")
    manifest(sys.argv[2])
