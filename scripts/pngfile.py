"""PNG bytes of 8-bit texels with the standard library only, for the scripts that write
test fixtures and benchmark scenes (tests/scene/fixtures/*/make_*.py, bench/peer/textured).

    from pngfile import png
    png(width, height, pixels)   # pixels: rows top down, each an (r, g, b) or (r, g, b, a)
"""

import struct
import zlib


def png(width, height, pixels):
    """RGB when the pixels have three components, RGBA when four."""
    channels = len(pixels[0])
    if channels not in (3, 4) or len(pixels) != width * height:
        raise ValueError("png: width x height pixels of 3 or 4 components are needed")
    raw = b"".join(b"\0" + bytes(c for px in pixels[y * width:(y + 1) * width] for c in px) for y in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    colour_type = 2 if channels == 3 else 6
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
