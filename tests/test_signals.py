"""The zero-phase low-pass filter against its defining gain |H(f)|^2 = 1/(1 + (f/fc)^4)."""

import numpy as np
import pytest

from casadock.signals import low_pass


@pytest.mark.parametrize("f_ratio", [0.1, 0.5, 1.0, 2.0, 5.0])
def test_gain_and_zero_phase_on_a_pure_tone(f_ratio):
    dt, fc = 1e-4, 50.0
    t = np.arange(0, 2.0, dt)
    x = np.sin(2 * np.pi * f_ratio * fc * t)
    y = low_pass(x, dt, fc)
    core = slice(len(t) // 4, 3 * len(t) // 4)  # away from the padded ends
    expected = x * (1.0 / (1.0 + f_ratio**4))  # zero phase: a pure scaling of the tone
    np.testing.assert_allclose(y[core], expected[core], atol=2e-3)


def test_constant_and_ramp_pass_unchanged():
    dt = 1e-3
    t = np.arange(0, 1, dt)
    for x in (np.full_like(t, 3.0), 2.0 * t - 1.0):
        np.testing.assert_allclose(low_pass(x, dt, 20.0), x, atol=1e-9)


def test_rejects_bad_cutoff():
    with pytest.raises(ValueError):
        low_pass(np.zeros(10), 1e-3, 0.0)
