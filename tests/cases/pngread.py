"""A PNG reader of the Python standard library alone, for the png-* cases.

It reads what the PNG specification (ISO/IEC 15948, W3C PNG 2nd edition)
defines, apart from libpng and alta: the signature, every chunk's CRC,
IHDR, the IDAT stream inflated by zlib and unfiltered (filter types 0 to
4), and the text chunks tEXt (Latin-1) and iTXt (UTF-8, uncompressed).
Only non-interlaced 8-bit RGB and RGBA images, which alta writes, are
decoded; anything else is an error.
"""
import struct
import zlib


class Png:
    def __init__(self, path):
        data = open(path, "rb").read()
        if data[:8] != b"\x89PNG\r\n\x1a\n":
            raise ValueError("not a PNG file")
        self.chunks, self.text, idat = [], {}, b""
        at = 8
        while at < len(data):
            (n,) = struct.unpack(">I", data[at:at + 4])
            kind, body = data[at + 4:at + 8], data[at + 8:at + 8 + n]
            (crc,) = struct.unpack(">I", data[at + 8 + n:at + 12 + n])
            if zlib.crc32(kind + body) != crc:
                raise ValueError("bad CRC in " + kind.decode())
            self.chunks.append(kind.decode())
            if kind == b"IHDR":
                (self.width, self.height, depth, self.color_type, _, _,
                 interlace) = struct.unpack(">IIBBBBB", body)
                if depth != 8 or self.color_type not in (2, 6) or interlace:
                    raise ValueError("not an 8-bit non-interlaced RGB(A) image")
            elif kind == b"IDAT":
                idat += body
            elif kind == b"tEXt":
                key, text = body.split(b"\0", 1)
                self.text[key.decode("latin-1")] = text.decode("latin-1")
            elif kind == b"iTXt":
                key, rest = body.split(b"\0", 1)
                if rest[0] != 0:
                    raise ValueError("compressed iTXt")
                _, _, text = rest[2:].split(b"\0", 2)
                self.text[key.decode("latin-1")] = text.decode("utf-8")
            elif kind == b"sRGB":
                self.srgb_intent = body[0]
            at += 12 + n
        bpp = 3 if self.color_type == 2 else 4
        raw = zlib.decompress(idat)
        stride = self.width * bpp
        rows, prev = [], bytearray(stride)
        for y in range(self.height):
            f = raw[y * (stride + 1)]
            line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b = prev[i]
                c = prev[i - bpp] if i >= bpp else 0
                if f == 1:
                    line[i] = (line[i] + a) & 255
                elif f == 2:
                    line[i] = (line[i] + b) & 255
                elif f == 3:
                    line[i] = (line[i] + (a + b) // 2) & 255
                elif f == 4:
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    pred = a if pa <= pb and pa <= pc else b if pb <= pc else c
                    line[i] = (line[i] + pred) & 255
                elif f != 0:
                    raise ValueError("unknown filter type %d" % f)
            rows.append(line)
            prev = line
        self.bpp = bpp
        self.rows = rows

    def at(self, x, y):
        """(R, G, B, A) of the pixel x from the left, y from the top."""
        p = self.rows[y][x * self.bpp:(x + 1) * self.bpp]
        return tuple(p) + ((255,) if self.bpp == 3 else ())
