"""Read an X window dump (``xwd -root``, 24/32-bit TrueColor) into an (H, W, 3) uint8 array."""

import struct

import numpy as np


def read_xwd(path) -> np.ndarray:
    raw = open(path, "rb").read()
    fields = struct.unpack(">25I", raw[:100])
    header_size, width, height = fields[0], fields[4], fields[5]
    byte_order, bpp, bytes_per_line, ncolors = fields[7], fields[11], fields[12], fields[19]
    if bpp not in (24, 32):
        raise ValueError(f"{path}: {bpp} bits per pixel, expected 24 or 32")
    k = bpp // 8
    start = header_size + 12 * ncolors
    pix = np.frombuffer(raw, dtype=np.uint8, count=height * bytes_per_line, offset=start)
    pix = pix.reshape(height, bytes_per_line)[:, :k * width].reshape(height, width, k)
    # LSBFirst (0): B, G, R(, x) in memory; MSBFirst: (x,) R, G, B
    return pix[:, :, [2, 1, 0]].copy() if byte_order == 0 else pix[:, :, k - 3:].copy()
