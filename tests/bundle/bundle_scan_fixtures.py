"""Small range-scan PLY and PNG files for the bundle tests (imported by name, not via conftest)."""
import numpy as np


def small_scan_ply(n=5):
    """A point-cloud PLY of ``n`` points on a plane 0.5 m in front of the scanner."""
    from physcan.bundle.ply import encode_scan_ply
    pix = np.stack([np.arange(n) % 12, np.arange(n) % 16], axis=1)
    pts = np.column_stack([(pix[:, 1] - 7.5) / 40.0, (pix[:, 0] - 5.5) / 40.0, np.full(n, 0.5)])
    return encode_scan_ply(pts, np.linspace(0.2, 1.0, n), pix)


def png_bytes(width, height):
    import io
    from PIL import Image
    buf = io.BytesIO()
    Image.new("RGB", (width, height), (90, 120, 150)).save(buf, format="PNG")
    return buf.getvalue()
