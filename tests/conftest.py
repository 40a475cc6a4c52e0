"""Shared test fixtures."""

from __future__ import annotations

import os
from pathlib import Path

import pytest


def _test_cache() -> Path:
    """The cache the suite shares between its runs: ``$CASADOCK_TEST_CACHE``, else
    ``casadock-tests`` beside the user's cache (never the user's own ``casadock`` folder).

    Sharing it is safe because every entry is keyed by its content: a compiled library is
    named by the SHA-256 of its C source and flags, a generated module carries the hash of the
    derivation inputs it came from, and each entry is checked against its manifest before it
    is loaded (casadock.model.cache). An edit that changes the code therefore builds new
    entries and never loads an old one; an edit that does not, reuses what earlier runs
    compiled. The tests of the cache itself point CASADOCK_CACHE at empty folders of their own."""
    if os.environ.get("CASADOCK_TEST_CACHE"):
        return Path(os.environ["CASADOCK_TEST_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "casadock-tests"


@pytest.fixture(autouse=True, scope="session")
def _shared_cache():
    """Point CASADOCK_CACHE (read by casadock.model.cache_dir()) at the suite's own cache, so
    that no test writes into the user's cache and compiled code is reused between runs."""
    mp = pytest.MonkeyPatch()
    mp.setenv("CASADOCK_CACHE", str(_test_cache()))
    yield
    mp.undo()
