"""Light-probe files: Radiance .hdr/.pic, OpenEXR .exr and .pfm, in any layout.

* `.hdr`/`.pic`/`.rgbe`: rgbe.py, decoded the way Radiance decodes (see there why not
  OpenCV), ±Y/±X headers, EXPOSURE/COLORCORR applied, XYZE converted.
* `.exr`: OpenEXR.  R, G, B (or Y) channels.  The `envmap` attribute is honoured: a
  LATLONG file is read in OpenEXR's own lat-long frame and sampling (layouts.py,
  `openexr-latlong`; no --mirror needed), a CUBE file as OpenEXR's cube.
* `.pfm`: OpenCV's codec, which reads colour (PF) and grey (Pf), either byte order and
  the bottom-to-top rows correctly (checked in the tests); a scale other than ±1 is
  refused, since tools disagree about what it means.

`read_envmap(path, layout)` returns an EnvMap in the layout the user named (one of
layouts.LAYOUT_CHOICES), the file's tag says, or its aspect and content show, with the
notes of that choice (layouts.py); `read_probe(paths, layout)` also reads a cube map as
six face files (cubefaces.py), given as six paths or a folder.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from grader.errors import EnvMapError
from grader.probes.cubefaces import assemble_faces, face_paths
from grader.probes.rgbe import read_rgbe
from grader.sh.cubemaps import STRIP_6X1
from grader.sh.envmap import EnvMap
from grader.sh.layouts import (
    LAYOUT_HELP,
    OPENEXR_CUBE,
    OPENEXR_LATLONG,
    LayoutUndecided,
    choose_layout,
    layout_geometry,
    require_light,
)
from grader.text import Text

MAP_SUFFIXES = (".hdr", ".pic", ".rgbe", ".exr", ".pfm")
_RADIANCE_SUFFIXES = (".hdr", ".pic", ".rgbe")
_EXR_MAGIC = b"\x76\x2f\x31\x01"


def map_suffix(head: bytes) -> str | None:
    """The suffix a file's first bytes show (.hdr, .exr, .pfm), or None."""
    if head.startswith(b"#?"):
        return ".hdr"
    if head.startswith(_EXR_MAGIC):
        return ".exr"
    if head[:2] in (b"PF", b"Pf") and head[2:3].isspace():
        return ".pfm"
    return None


def _openexr() -> Any:
    """The OpenEXR module (imported late: it is an optional dependency without stubs)."""
    import OpenEXR  # type: ignore[import-not-found]

    return OpenEXR


def _read_exr(path: Path) -> tuple[NDArray[np.float32], str | None]:
    """(H, W, 3) float32 pixels and the envmap tag ('LATLONG', 'CUBE' or None)."""
    OpenEXR = _openexr()
    with OpenEXR.File(str(path), separate_channels=True) as exr:
        channels = exr.channels()
        names = ["R", "G", "B"] if all(n in channels for n in "RGB") else ["Y"] * 3
        if names[0] not in channels:
            raise EnvMapError(f"{path.name}: no R, G, B (or Y) channels in {sorted(channels)}")
        first = channels[names[0]].pixels
        pixels = np.empty((*first.shape, 3), dtype=np.float32)
        for i, n in enumerate(names):
            pixels[..., i] = channels[n].pixels
        tag = exr.header().get("envmap")
    if tag is None:
        return pixels, None
    text = str(tag).upper()
    kind = "CUBE" if "CUBE" in text else "LATLONG" if "LATLONG" in text else text
    return pixels, kind


def _read_pfm(path: Path) -> NDArray[np.float32]:
    with path.open("rb") as f:
        head = f.read(64).split(maxsplit=4)
    if len(head) < 4 or head[0] not in (b"PF", b"Pf"):
        raise EnvMapError(f"{path.name}: not a PFM file (no 'PF'/'Pf' header)")
    try:
        scale = float(head[3])
    except ValueError as exc:
        raise EnvMapError(f"{path.name}: unreadable PFM scale {head[3]!r}") from exc
    if abs(scale) != 1.0:
        raise EnvMapError(
            f"{path.name}: PFM scale {scale:g}: only ±1 (byte order only) is read, since tools "
            "disagree whether other scales multiply or divide the values"
        )
    try:
        width, height = int(head[1]), int(head[2])
    except ValueError as exc:
        raise EnvMapError(f"{path.name}: unreadable PFM size {head[1]!r} {head[2]!r}") from exc
    channels = 3 if head[0] == b"PF" else 1
    if width < 1 or height < 1 or width * height * channels * 4 > path.stat().st_size:
        raise EnvMapError(f"{path.name}: a {width}x{height} PFM needs more bytes than the file has")
    import cv2

    data = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if data is None:
        raise EnvMapError(f"{path.name}: OpenCV cannot read this PFM file (truncated or malformed)")
    if data.ndim == 2:
        return np.repeat(np.asarray(data, np.float32)[..., None], 3, axis=2)
    return np.ascontiguousarray(data[..., 2::-1], dtype=np.float32)  # BGR → RGB


def _read_pixels(path: Path) -> tuple[NDArray[np.float32], dict[str, str], str | None]:
    suffix = path.suffix.lower()
    if suffix in _RADIANCE_SUFFIXES:
        pixels, meta = read_rgbe(path)
        return pixels, meta, None
    if suffix == ".exr":
        pixels, tag = _read_exr(path)
        return pixels, ({"envmap": tag} if tag else {}), tag
    if suffix == ".pfm":
        return _read_pfm(path), {}, None
    raise EnvMapError(f"{path.name}: unknown map format {suffix!r} (use .hdr, .exr or .pfm)")


def _layout_for(
    pixels: NDArray[np.float32], requested: str | None, tag: str | None, name: str
) -> tuple[str, tuple[Text, ...]]:
    if tag is None:
        return choose_layout(pixels, requested)
    wanted = {"LATLONG": ("latlong", OPENEXR_LATLONG), "CUBE": ("strip", OPENEXR_CUBE)}.get(tag)
    if wanted is None:
        raise EnvMapError(f"{name}: the file says it is a {tag} map; only LATLONG and CUBE are known")
    if requested not in (None, wanted[0]):
        raise EnvMapError(
            f"{name}: the file's envmap tag says {tag}, so it cannot be read as {requested!r}; "
            "leave --layout out (the layouts are " + LAYOUT_HELP + ")"
        )
    layout_geometry(wanted[1], pixels.shape[0], pixels.shape[1], slice(0, 0))  # checks the shape
    require_light(pixels)
    return wanted[1], ()


def read_envmap(path: str | Path, layout: str | None = None) -> EnvMap:
    """Read a .hdr/.exr/.pfm map as float32 RGB in the layout named, tagged or detected.

    `layout` is one of layouts.LAYOUT_CHOICES or None; an unknown or ambiguous layout is
    an EnvMapError naming the supported ones.
    """
    p = Path(path)
    pixels, meta, tag = _read_checked(p)
    try:
        chosen, notes = _layout_for(pixels, layout, tag, p.name)
    except LayoutUndecided as exc:
        raise LayoutUndecided(Text(f"{p.name}: {exc.text.en}", f"{p.name}: {exc.text.ja}")) from exc
    except EnvMapError as exc:
        raise EnvMapError(exc.args[0] if str(exc).startswith(p.name) else f"{p.name}: {exc}") from exc
    meta = {"path": p.name, "format": p.suffix.lower(), "layout": chosen, **meta}
    return EnvMap(np.ascontiguousarray(pixels), p.name, meta, chosen, notes=notes)


def _read_checked(p: Path) -> tuple[NDArray[np.float32], dict[str, str], str | None]:
    try:
        pixels, meta, tag = _read_pixels(p)
    except (EnvMapError, MemoryError):
        raise  # a MemoryError is the caller's limit, not a broken file
    except ImportError as exc:
        raise EnvMapError(f"{p.name}: reading {p.suffix} needs OpenEXR/OpenCV: {exc}") from exc
    except Exception as exc:  # the libraries raise OSError, RuntimeError, ValueError ...
        raise EnvMapError(f"{p.name}: cannot read: {exc}") from exc
    if pixels.ndim != 3 or pixels.shape[2] != 3 or pixels.shape[0] < 1 or pixels.shape[1] < 1:
        raise EnvMapError(f"{p.name}: expected an RGB image, got shape {pixels.shape}")
    return pixels, meta, tag


def _read_face(path: Path) -> NDArray[np.float32]:
    pixels, _, tag = _read_checked(path)
    if tag is not None:
        raise EnvMapError(f"{path.name}: a face file cannot itself be a tagged {tag} environment map")
    return pixels


def read_probe(paths: Sequence[str | Path], layout: str | None = None) -> EnvMap:
    """One map file, or a cube map as six face files (six paths, or one folder of them)."""
    found = [Path(p) for p in paths]
    if len(found) == 1 and not found[0].is_dir():
        return read_envmap(found[0], layout)
    if layout not in (None, "strip", "cross"):
        raise EnvMapError(f"six face files are a cube map; they cannot be read as {layout!r}")
    faces = face_paths(found)
    pixels = assemble_faces(faces, _read_face)
    require_light(pixels)
    name = found[0].name if len(found) == 1 else faces["px"].parent.name or "cube"
    meta = {"path": name, "format": "six faces", "layout": STRIP_6X1.name}
    return EnvMap(pixels, name, meta, STRIP_6X1.name)


def write_envmap(path: str | Path, envmap: EnvMap) -> None:
    """Write .hdr (OpenCV: run-length RGBE, '-Y H +X W'), .exr (OpenEXR, float32, ZIP, with
    the envmap tag of an openexr-* layout) or .pfm (OpenCV)."""
    p = Path(path)
    pixels = np.ascontiguousarray(envmap.pixels, dtype=np.float32)
    suffix = p.suffix.lower()
    if suffix in (".hdr", ".pfm"):
        import cv2

        if not cv2.imwrite(str(p), np.ascontiguousarray(pixels[..., ::-1])):  # OpenCV is BGR
            raise EnvMapError(f"{p.name}: OpenCV could not write it")
    elif suffix == ".exr":
        OpenEXR = _openexr()
        header: dict[str, Any] = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
        if envmap.layout == OPENEXR_LATLONG:
            header["envmap"] = OpenEXR.ENVMAP_LATLONG
        elif envmap.layout == OPENEXR_CUBE:
            header["envmap"] = OpenEXR.ENVMAP_CUBE
        planes = {name: np.ascontiguousarray(pixels[..., i]) for i, name in enumerate("RGB")}
        with OpenEXR.File(header, planes) as exr:
            exr.write(str(p))
    else:
        raise EnvMapError(f"{p.name}: can only write .hdr, .exr or .pfm")
