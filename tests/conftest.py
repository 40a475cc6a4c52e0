"""Shared test fixtures."""

from __future__ import annotations

import pytest


@pytest.fixture(autouse=True, scope="session")
def _isolated_cache(tmp_path_factory):
    """Point CASADOCK_CACHE (read by casadock.model.cache_dir()) at a temporary folder, so that
    no test writes generated modules into the user's ~/.cache."""
    mp = pytest.MonkeyPatch()
    mp.setenv("CASADOCK_CACHE", str(tmp_path_factory.mktemp("casadock_cache")))
    yield
    mp.undo()
