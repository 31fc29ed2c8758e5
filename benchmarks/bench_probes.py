"""Time and peak memory of reading and projecting big light probes, per file format.

    python benchmarks/bench_probes.py [--width 8192] [--out docs/probe-bench.json]

Synthesizes a W × W/2 lat-long map (Grace Cathedral's order-2 radiance plus a small
bright sun, float32), writes it as run-length .hdr (OpenCV's writer), flat .hdr,
float32 ZIP .exr and .pfm, and a W/2 × W/2 angular .hdr, then reads and projects each
one (order 2) in a fresh process, the way the service's projection child does: the
figures are that process's wall time for reading and for projecting, and its peak
resident memory (VmHWM, imports included).  The .hdr files are also decoded with
OpenCV for comparison (the reader the toolkit used before rgbe.py).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from grader.probes.mapfiles import write_envmap
from grader.probes.rgbe import write_rgbe
from grader.sh.basis import real_sh
from grader.sh.envmap import EnvMap

ROOT = Path(__file__).resolve().parents[1]
_COURSE = json.loads((ROOT / "shaders" / "ggsample10" / "shcoeff.json").read_text())
GRACE = np.array(next(s["coefficients"] for s in _COURSE["sets"] if s["name"] == "Grace Cathedral"))

# VmHWM, the peak resident size of this process's own memory: ru_maxrss would not do, Linux
# carries it over from the parent through fork and exec.
PEAK = """
def peak_mib():
    for line in open("/proc/self/status"):
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) / 1024
"""

CHILD = (
    PEAK
    + """
import sys, time, json
t0 = time.perf_counter()
from grader.probes.mapfiles import read_envmap
from grader.sh.project import project
t1 = time.perf_counter()
env = read_envmap(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else None)
t2 = time.perf_counter()
coefficients = project(env, 2)
t3 = time.perf_counter()
print(json.dumps({"import_s": t1 - t0, "read_s": t2 - t1, "project_s": t3 - t2, "layout": env.layout,
                  "l00": coefficients[0].tolist(),
                  "peak_rss_mib": peak_mib()}))
"""
)

OPENCV_CHILD = (
    PEAK
    + """
import sys, time, json
import cv2
t0 = time.perf_counter()
image = cv2.imread(sys.argv[1], cv2.IMREAD_UNCHANGED)
print(json.dumps({"read_s": time.perf_counter() - t0,
                  "peak_rss_mib": peak_mib()}))
"""
)


def latlong_rows(height: int, width: int, rows: slice) -> np.ndarray:
    """The map's radiance for a block of rows (docs/sh-toolkit.md's lat-long frame)."""
    theta = (np.arange(height)[rows] + 0.5) * math.pi / height
    lam = math.pi * (2.0 * np.arange(width) + 1.0 - width) / width
    t, lm = np.meshgrid(theta, lam, indexing="ij")
    d = np.stack([np.sin(t) * np.sin(lm), np.cos(t), np.sin(t) * np.cos(lm)], axis=-1).reshape(-1, 3)
    values = real_sh(d, 2) @ GRACE + 0.2
    sun = d @ np.array([0.6, 0.5, 0.62]) / np.linalg.norm([0.6, 0.5, 0.62]) > math.cos(0.02)
    values[sun] += 5000.0
    return values.reshape(t.shape[0], width, 3).astype(np.float32)


def synthesize(width: int) -> np.ndarray:
    height = width // 2
    pixels = np.empty((height, width, 3), dtype=np.float32)
    step = max(1, (1 << 20) // width)
    for r0 in range(0, height, step):
        rows = slice(r0, min(height, r0 + step))
        pixels[rows] = latlong_rows(height, width, rows)
    return pixels


def angular_from(latlong: np.ndarray, size: int) -> np.ndarray:
    """Nearest-pixel resampling of the lat-long map into prefilter.c's angular layout."""
    height, width = latlong.shape[:2]
    k = (2.0 * np.arange(size) + 1.0) / size - 1.0
    u, v = np.meshgrid(k, -k)
    r = np.hypot(u, v)
    radial = np.pi * np.sinc(r)
    x, y, z = radial * u, radial * v, np.cos(np.pi * r)
    theta = np.arccos(np.clip(y, -1, 1))
    lam = np.arctan2(x, z)
    row = np.clip((theta / math.pi * height).astype(np.int64), 0, height - 1)
    col = np.clip(((lam / (2 * math.pi) + 0.5) * width).astype(np.int64), 0, width - 1)
    out = latlong[row, col]
    out[r > 1] = 0.0
    return out


def run_child(code: str, *args: str) -> dict[str, float]:
    started = time.perf_counter()
    done = subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True, check=True)
    result: dict[str, float] = json.loads(done.stdout)
    result["wall_s"] = time.perf_counter() - started
    return result


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--width", type=int, default=8192)
    parser.add_argument("--out", type=Path, default=None, help="write the figures as JSON here")
    args = parser.parse_args()
    width = args.width
    results: dict[str, object] = {
        "command": f"python benchmarks/bench_probes.py --width {width}",
        "machine": f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}",
        "load_average_at_start": os.getloadavg(),
        "maps": {},
    }
    with tempfile.TemporaryDirectory() as folder:
        root = Path(folder)
        pixels = synthesize(width)
        write_envmap(root / "rle.hdr", EnvMap(pixels))
        write_rgbe(root / "flat.hdr", pixels)
        write_envmap(root / "float.exr", EnvMap(pixels))
        write_envmap(root / "map.pfm", EnvMap(pixels))
        write_envmap(root / "angular.hdr", EnvMap(angular_from(pixels, width // 2)))
        del pixels
        maps: dict[str, object] = {}
        for name in ("rle.hdr", "flat.hdr", "float.exr", "map.pfm", "angular.hdr"):
            path = root / name
            figures = run_child(CHILD, str(path))
            figures["file_mib"] = path.stat().st_size / 2**20
            if name.endswith(".hdr"):
                figures["opencv"] = run_child(OPENCV_CHILD, str(path))
            maps[name] = figures
            print(name, json.dumps(figures), flush=True)
        results["maps"] = maps
    if args.out:
        args.out.write_text(json.dumps(results, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
