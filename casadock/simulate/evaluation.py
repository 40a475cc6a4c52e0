"""A CasADi function evaluated in place into numpy arrays (:class:`Evaluation`): what every
repeated call of a run (a chunk, a contact re-sampling, a block of diagnostics) goes through."""

from __future__ import annotations

import casadi as ca
import numpy as np


class Evaluation:
    """A CasADi function of numpy vectors with one dense output, evaluated in place
    (Function.buffer: no DM in between); the output comes back as a (columns, rows) array, i.e.
    one row per output point. A failed evaluation is repeated as an ordinary call, which raises
    CasADi's RuntimeError with its message."""

    def __init__(self, f: ca.Function):
        self.f = f
        self._buffer, self._trigger = f.buffer()
        self._args = [np.zeros(f.nnz_in(i)) for i in range(f.n_in())]
        for i, a in enumerate(self._args):
            self._buffer.set_arg(i, memoryview(a))
        self._shape = (f.size2_out(0), f.size1_out(0))

    def __call__(self, *args) -> np.ndarray:
        for a, v in zip(self._args, args):
            a[:] = v
        out = np.empty(self._shape)  # CasADi's column-major (rows, columns) is this C-ordered array
        self._buffer.set_res(0, memoryview(out))
        self._trigger()
        if self._buffer.ret():
            self.f(*args)
            raise RuntimeError(f"evaluation of {self.f.name()} failed")
        return out
