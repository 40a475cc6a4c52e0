"""casadock.memo: values built once per key, the least recently used dropped beyond the bound,
one build per key when threads ask at once."""

from __future__ import annotations

import threading
import time

import pytest

from casadock.memo import Memo, memo


def test_a_value_is_built_once_and_the_least_recently_used_goes():
    built = []
    kept = Memo(2)

    def build(k):
        built.append(k)
        return k * 10

    assert [kept.get(k, lambda k=k: build(k)) for k in (1, 2, 1)] == [10, 20, 10]
    kept.get(3, lambda: build(3))  # 2 is the least recently used
    assert len(kept) == 2 and kept.get(1, lambda: build(1)) == 10
    kept.get(2, lambda: build(2))
    assert built == [1, 2, 3, 2]


def test_a_failed_build_keeps_nothing():
    kept = Memo(4)
    with pytest.raises(ZeroDivisionError):
        kept.get("k", lambda: 1 / 0)
    assert kept.get("k", lambda: 5) == 5


def test_threads_asking_for_one_key_share_one_build():
    calls = []

    @memo(8)
    def slow(k):
        calls.append(k)
        time.sleep(0.05)
        return object()

    out = []
    threads = [threading.Thread(target=lambda: out.append(slow(1))) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert calls == [1] and len({id(v) for v in out}) == 1
    slow.cache_clear()
    slow(1)
    assert calls == [1, 1]
