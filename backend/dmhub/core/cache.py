"""A bounded, thread-safe LRU of byte strings, counted by their size (the figure and asset caches).

Everything kept here is derived from immutable inputs (a result blob named by its hash, a hashed asset
file), so an entry never goes stale: it is only evicted, least recently used first, once the bytes held
exceed the budget. One entry may take at most ``max_item_fraction`` of the budget, so a single huge
figure cannot flush everything else. The budgets are settings (``DMHUB_FIGURE_CACHE_BYTES``,
``DMHUB_ASSET_CACHE_BYTES``) documented in ``docs/performance.md``.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from dataclasses import dataclass


@dataclass(frozen=True)
class CachedBody:
    """One cached HTTP body: the identity bytes and, once asked for, their gzip form."""

    raw: bytes
    gzip: bytes | None = None

    @property
    def size(self) -> int:
        return len(self.raw) + (len(self.gzip) if self.gzip is not None else 0)


@dataclass(frozen=True)
class CacheStats:
    items: int
    bytes: int
    budget_bytes: int
    hits: int
    misses: int
    evictions: int


class ByteLRU:
    """Least-recently-used bodies up to ``budget_bytes`` in total (see the module docstring)."""

    def __init__(self, budget_bytes: int, *, max_item_fraction: float = 0.25) -> None:
        if budget_bytes < 0:
            raise ValueError(f"budget_bytes={budget_bytes} must be >= 0")
        self.budget_bytes = budget_bytes
        self.max_item_bytes = int(budget_bytes * max_item_fraction)
        self._items: OrderedDict[str, CachedBody] = OrderedDict()
        self._bytes = 0
        self._lock = threading.Lock()
        self._hits = self._misses = self._evictions = 0

    def get(self, key: str) -> CachedBody | None:
        with self._lock:
            hit = self._items.get(key)
            if hit is None:
                self._misses += 1
                return None
            self._items.move_to_end(key)
            self._hits += 1
            return hit

    def put(self, key: str, body: CachedBody) -> None:
        """Keep ``body`` under ``key`` (replacing what was there); one too large is not kept."""
        size = body.size
        with self._lock:
            old = self._items.pop(key, None)
            if old is not None:
                self._bytes -= old.size
            if size > self.max_item_bytes:
                return
            self._items[key] = body
            self._bytes += size
            while self._bytes > self.budget_bytes and self._items:
                _, evicted = self._items.popitem(last=False)
                self._bytes -= evicted.size
                self._evictions += 1

    def clear(self) -> None:
        with self._lock:
            self._items.clear()
            self._bytes = 0

    def stats(self) -> CacheStats:
        with self._lock:
            return CacheStats(
                items=len(self._items),
                bytes=self._bytes,
                budget_bytes=self.budget_bytes,
                hits=self._hits,
                misses=self._misses,
                evictions=self._evictions,
            )
