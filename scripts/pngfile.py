"""PNG bytes of 8- or 16-bit texels with the standard library only, for the scripts that
write test fixtures and benchmark scenes (tests/scene/fixtures/*/make_*.py, bench/peer/textured).

    from pngfile import png
    png(width, height, pixels)   # pixels: rows top down, each an (r, g, b) or (r, g, b, a)
    png(width, height, pixels, bits=16)   # components 0..65535
"""

import struct
import zlib


def png(width, height, pixels, bits=8):
    """RGB when the pixels have three components, RGBA when four; 8 or 16 bits a component
    (16: big-endian, as PNG stores them)."""
    channels = len(pixels[0])
    if channels not in (3, 4) or len(pixels) != width * height or bits not in (8, 16):
        raise ValueError("png: width x height pixels of 3 or 4 components, of 8 or 16 bits, are needed")

    def row(y):
        values = [c for px in pixels[y * width:(y + 1) * width] for c in px]
        return bytes(values) if bits == 8 else struct.pack(f">{len(values)}H", *values)
    raw = b"".join(b"\0" + row(y) for y in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    colour_type = 2 if channels == 3 else 6
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bits, colour_type, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
