"""Static export (SVG for the PDF, PNG / PDF on request) through kaleido and a local Chromium.

The export works offline: plotly.js comes from the plotly Python package (kaleido's default), MathJax is
switched off (kaleido would otherwise load it from a CDN; no figure here uses LaTeX), and the browser is
Debian's Chromium — ``browser_path``, else ``$BROWSER_PATH``, else ``/usr/bin/chromium``.

Each call starts one headless Chromium (≈ 2–3 s); :func:`export_figures` renders many figures in one
session, which is what a report with a dozen plots wants. Both block: call them from a worker thread or
a job, not from an event loop's thread (they run their own loop in a helper thread, so they are safe to
call from async code too, but they hold the caller until the images are done).
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import os
from collections.abc import Mapping, Sequence
from typing import Any, Literal

import kaleido  # type: ignore[import-untyped]
import plotly.graph_objects as go  # type: ignore[import-untyped]

from dmhub.figures.serialize import to_json_dict
from dmhub.figures.style import DEFAULT_HEIGHT, DEFAULT_WIDTH

ExportFormat = Literal["svg", "png", "pdf", "jpeg", "webp"]
DEFAULT_BROWSER_PATH = "/usr/bin/chromium"
FORMATS: tuple[str, ...] = ("svg", "png", "pdf", "jpeg", "webp")


class ExportUnavailableError(RuntimeError):
    """No usable Chromium for kaleido (the message says where it looked and how to point at one)."""


def resolve_browser_path(browser_path: str | os.PathLike[str] | None = None) -> str:
    """``browser_path``, else ``$BROWSER_PATH``, else ``/usr/bin/chromium``."""
    if browser_path is not None:
        return os.fspath(browser_path)
    return os.environ.get("BROWSER_PATH") or DEFAULT_BROWSER_PATH


def browser_available(browser_path: str | os.PathLike[str] | None = None) -> bool:
    """True when the resolved browser path is an executable file."""
    path = resolve_browser_path(browser_path)
    return os.path.isfile(path) and os.access(path, os.X_OK)


def _options(
    fig: Mapping[str, Any], fmt: str, width: int | None, height: int | None, scale: float
) -> dict[str, Any]:
    if fmt not in FORMATS:
        raise ValueError(f"format={fmt!r} must be one of {', '.join(FORMATS)}")
    if not scale > 0:
        raise ValueError(f"scale={scale!r} must be positive")
    layout = fig.get("layout", {})
    return {
        "format": fmt,
        "width": int(width or layout.get("width") or DEFAULT_WIDTH),
        "height": int(height or layout.get("height") or DEFAULT_HEIGHT),
        "scale": float(scale),
    }


async def _render(specs: list[tuple[dict[str, Any], dict[str, Any]]], kopts: dict[str, Any]) -> list[bytes]:
    async with kaleido.Kaleido(**kopts) as renderer:
        return [bytes(await renderer.calc_fig(fig, opts=opts)) for fig, opts in specs]


def export_figures(
    figures: Sequence[go.Figure | Mapping[str, Any]],
    *,
    format: ExportFormat = "svg",
    width: int | None = None,
    height: int | None = None,
    scale: float = 1.0,
    browser_path: str | os.PathLike[str] | None = None,
    timeout_s: float = 60.0,
) -> list[bytes]:
    """Render figures to images in one Chromium session.

    Parameters
    ----------
    figures : sequence of Figure or figure dicts
    format : {"svg", "png", "pdf", "jpeg", "webp"}
        ``"svg"`` (vector, for the PDF report) by default.
    width, height : int, optional
        Image size [px] (default each figure's layout size).
    scale : float
        Pixel scale for raster formats.
    browser_path : path, optional
        Chromium executable (default ``$BROWSER_PATH`` or ``/usr/bin/chromium``).
    timeout_s : float
        Limit per image [s].

    Raises
    ------
    ExportUnavailableError
        When no browser is found at the resolved path.
    """
    path = resolve_browser_path(browser_path)
    if not browser_available(path):
        raise ExportUnavailableError(
            f"no Chromium executable at {path!r}; install chromium or set BROWSER_PATH to a Chrome/Chromium binary"
        )
    specs = []
    for fig in figures:
        data = to_json_dict(fig)
        specs.append((data, _options(data, format, width, height, scale)))
    kopts: dict[str, Any] = {"n": 1, "timeout": timeout_s, "mathjax": False, "path": path}
    # kaleido needs an event loop of its own; a helper thread keeps this callable from async code too
    with concurrent.futures.ThreadPoolExecutor(max_workers=1, thread_name_prefix="figure-export") as pool:
        return pool.submit(asyncio.run, _render(specs, kopts)).result()


def export_figure(
    fig: go.Figure | Mapping[str, Any],
    *,
    format: ExportFormat = "svg",
    width: int | None = None,
    height: int | None = None,
    scale: float = 1.0,
    browser_path: str | os.PathLike[str] | None = None,
    timeout_s: float = 60.0,
) -> bytes:
    """Render one figure (see :func:`export_figures`); SVG bytes by default."""
    return export_figures(
        [fig],
        format=format,
        width=width,
        height=height,
        scale=scale,
        browser_path=browser_path,
        timeout_s=timeout_s,
    )[0]
