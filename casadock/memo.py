"""The one memo of the package: values built once per key and kept, bounded and thread-safe.

What it keeps is what is costly to build and the same every time: a generated module, a
model's CasADi functions, a run's compiled functions, a transcribed OCP. :class:`Memo` keeps
them by an explicit key; :func:`memo` is the decorator for a function whose arguments are the
key.

* **Bounded**: beyond ``size`` entries the least recently used goes.
* **Thread-safe, built once**: runs in threads (a dask worker's) share a memo; concurrent
  callers of one key wait for the first to build it, while other keys build beside it.
"""

from __future__ import annotations

import functools
import threading
from collections import OrderedDict
from typing import Callable, Generic, Hashable, TypeVar

T = TypeVar("T")


class Memo(Generic[T]):
    """Values by key, the ``size`` most recently used kept (module docstring)."""

    def __init__(self, size: int):
        if size < 1:
            raise ValueError(f"a memo keeps at least one value, not {size}")
        self.size = size
        self._values: OrderedDict[Hashable, T] = OrderedDict()
        self._lock = threading.Lock()  # guards _values and _building
        self._building: dict[Hashable, threading.RLock] = {}  # RLock: a build may ask for its own key

    def get(self, key: Hashable, build: Callable[[], T]) -> T:
        """The value kept for ``key``, else ``build()``'s, kept (an exception keeps nothing)."""
        with self._lock:
            if key in self._values:
                self._values.move_to_end(key)
                return self._values[key]
            building = self._building.setdefault(key, threading.RLock())
        with building:
            with self._lock:
                if key in self._values:  # built by the caller this one waited for
                    self._values.move_to_end(key)
                    return self._values[key]
            try:
                value = build()
            except BaseException:
                with self._lock:
                    self._building.pop(key, None)
                raise
            with self._lock:
                self._values[key] = value
                self._building.pop(key, None)
                while len(self._values) > self.size:
                    self._values.popitem(last=False)
            return value

    def clear(self) -> None:
        with self._lock:
            self._values.clear()

    def __len__(self) -> int:
        return len(self._values)


def memo(size: int) -> Callable[[Callable[..., T]], Callable[..., T]]:
    """Decorator: the function's value kept per (hashable) arguments in a :class:`Memo` of
    ``size``; ``f.cache_clear()`` empties it."""

    def decorate(f: Callable[..., T]) -> Callable[..., T]:
        kept: Memo[T] = Memo(size)

        @functools.wraps(f)
        def wrapper(*args, **kwargs):
            return kept.get((args, tuple(sorted(kwargs.items()))), lambda: f(*args, **kwargs))

        wrapper.cache_clear = kept.clear  # type: ignore[attr-defined]
        wrapper.memo = kept  # type: ignore[attr-defined]
        return wrapper

    return decorate
