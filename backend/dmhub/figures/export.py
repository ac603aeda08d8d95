"""Static export (SVG for the PDF, PNG / PDF on request) through kaleido and a local Chromium.

The export works offline: plotly.js comes from the plotly Python package (kaleido's default), MathJax is
switched off (kaleido would otherwise load it from a CDN; no figure here uses LaTeX), and the browser is
Debian's Chromium — ``browser_path``, else ``$BROWSER_PATH``, else ``/usr/bin/chromium``.

Starting headless Chromium costs ≈ 2–3 s (more on a busy machine), so it is kept alive between calls:
:class:`KeptAliveRenderer` holds one kaleido session (one browser) open in a thread with its own event
loop, renders the figures of one call after another, and closes the browser after
``DMHUB_EXPORT_IDLE_SECONDS`` (default 300 s) without work — and at interpreter exit — so an idle server
does not keep its memory. A session that fails is closed and the next call starts a fresh one.
``keep_alive=False`` renders in a session of its own, as before. Both block: call them from a worker
thread or a job, not from an event loop's thread.
"""

from __future__ import annotations

import asyncio
import atexit
import concurrent.futures
import contextlib
import logging
import os
import threading
from collections.abc import Mapping, Sequence
from typing import Any, Literal

import kaleido  # type: ignore[import-untyped]
import plotly.graph_objects as go  # type: ignore[import-untyped]

from dmhub.figures.serialize import to_json_dict
from dmhub.figures.style import DEFAULT_HEIGHT, DEFAULT_WIDTH

log = logging.getLogger("dmhub.figures")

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


Specs = list[tuple[dict[str, Any], dict[str, Any]]]


async def _render(specs: Specs, kopts: dict[str, Any]) -> list[bytes]:
    async with kaleido.Kaleido(**kopts) as renderer:
        return [bytes(await renderer.calc_fig(fig, opts=opts)) for fig, opts in specs]


def idle_seconds() -> float:
    try:
        return max(1.0, float(os.environ.get("DMHUB_EXPORT_IDLE_SECONDS", "300")))
    except ValueError:
        return 300.0


class KeptAliveRenderer:
    """One kaleido/Chromium session kept open between calls (see the module docstring); thread-safe,
    calls are served one after the other."""

    def __init__(self, kopts: dict[str, Any], *, idle_s: float) -> None:
        self.kopts = kopts
        self.idle_s = idle_s
        self._lock = threading.Lock()
        self._thread: threading.Thread | None = None
        self._loop: asyncio.AbstractEventLoop | None = None
        self._queue: asyncio.Queue[tuple[Specs, concurrent.futures.Future[list[bytes]]] | None] | None = None
        self._closing = False
        self.sessions_started = 0

    def render(self, specs: Specs, *, timeout_s: float) -> list[bytes]:
        done: concurrent.futures.Future[list[bytes]] = concurrent.futures.Future()
        with self._lock:
            self._ensure_started()
            assert self._loop is not None and self._queue is not None
            self._loop.call_soon_threadsafe(self._queue.put_nowait, (specs, done))
        try:
            return done.result(timeout=timeout_s * max(1, len(specs)) + 60.0)
        except Exception:
            self.close()  # a failed or stuck browser: the next call starts a fresh one
            raise

    def is_running(self) -> bool:
        return self._thread is not None and self._thread.is_alive() and not self._closing

    def close(self) -> None:
        with self._lock:
            thread, loop, queue = self._thread, self._loop, self._queue
            self._closing = True
        if thread is not None and thread.is_alive() and loop is not None and queue is not None:
            with contextlib.suppress(RuntimeError):  # its loop has already stopped
                loop.call_soon_threadsafe(queue.put_nowait, None)
            thread.join(30)

    def _ensure_started(self) -> None:
        if self._thread is not None and self._thread.is_alive() and not self._closing:
            return
        if self._thread is not None:
            self._thread.join(30)  # a session closing (idle): let it finish
        ready: concurrent.futures.Future[None] = concurrent.futures.Future()
        self._closing = False
        self._thread = threading.Thread(
            target=asyncio.run, args=(self._serve(ready),), name="figure-export-session", daemon=True
        )
        self._thread.start()
        ready.result(timeout=120)
        self.sessions_started += 1

    async def _serve(self, ready: concurrent.futures.Future[None]) -> None:
        self._loop = asyncio.get_running_loop()
        self._queue = asyncio.Queue()
        try:
            browser = kaleido.Kaleido(**self.kopts)
            await browser.__aenter__()
        except BaseException as exc:
            self._closing = True
            ready.set_exception(exc)
            return
        ready.set_result(None)
        try:
            while True:
                try:
                    item = await asyncio.wait_for(self._queue.get(), timeout=self.idle_s)
                except TimeoutError:
                    with self._lock:  # no call may queue work on a session that is closing
                        await asyncio.sleep(0)  # run a put a caller scheduled before we took the lock
                        if self._queue.empty():
                            self._closing = True
                            return
                    continue
                if item is None:
                    return
                specs, done = item
                try:
                    done.set_result([bytes(await browser.calc_fig(fig, opts=opts)) for fig, opts in specs])
                except Exception as exc:  # reported to the caller, which closes the session
                    done.set_exception(exc)
        finally:
            self._closing = True
            try:
                await browser.__aexit__(None, None, None)
            except Exception:
                log.warning("closing the kept-alive export browser failed", exc_info=True)


_renderers: dict[tuple[str, float], KeptAliveRenderer] = {}
_renderers_lock = threading.Lock()


def kept_alive_renderer(kopts: dict[str, Any]) -> KeptAliveRenderer:
    """The process's renderer for this browser and timeout (created on first use)."""
    key = (str(kopts["path"]), float(kopts["timeout"]))
    with _renderers_lock:
        renderer = _renderers.get(key)
        if renderer is None:
            renderer = _renderers[key] = KeptAliveRenderer(kopts, idle_s=idle_seconds())
        return renderer


@atexit.register
def close_renderers() -> None:
    """Close every kept-alive browser (at exit, so no Chromium outlives the process)."""
    with _renderers_lock:
        renderers = list(_renderers.values())
    for renderer in renderers:
        renderer.close()


def export_figures(
    figures: Sequence[go.Figure | Mapping[str, Any]],
    *,
    format: ExportFormat = "svg",
    width: int | None = None,
    height: int | None = None,
    scale: float = 1.0,
    browser_path: str | os.PathLike[str] | None = None,
    timeout_s: float = 60.0,
    keep_alive: bool = True,
) -> list[bytes]:
    """Render figures to images in one Chromium session (the kept-alive one by default).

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
    keep_alive : bool
        Render in the process's kept-alive browser session (default) rather than one started for
        this call.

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
    if keep_alive:
        return kept_alive_renderer(kopts).render(specs, timeout_s=timeout_s)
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
