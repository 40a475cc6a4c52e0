"""The zero-phase low-pass filter against its defining gain |H(f)|^2 = 1/(1 + (f/fc)^4)."""

import numpy as np
import pytest

from casadock.simulate.signals import low_pass, low_pass_derivative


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


@pytest.mark.parametrize("f_ratio", [0.2, 1.0, 3.0])
def test_filtered_derivative_of_a_tone(f_ratio):
    """d/dt of the filtered tone, against its closed form: gain times 2 pi f cos."""
    dt, fc = 1e-4, 20.0
    t = np.arange(0, 3.0, dt)
    w = 2 * np.pi * f_ratio * fc
    x = np.sin(w * t) + 0.7 * t  # a tone on a ramp
    y = low_pass_derivative(x, dt, fc)
    core = slice(len(t) // 4, 3 * len(t) // 4)
    expected = w * np.cos(w * t) / (1.0 + f_ratio**4) + 0.7
    np.testing.assert_allclose(y[core], expected[core], atol=2e-3 * w)


def test_filtered_derivative_of_a_coarse_velocity_matches_the_filtered_fine_acceleration():
    """The reason it exists: an acceleration with a 2.3 kHz burst, sampled at 1 kHz, aliases;
    its integral (the velocity) sampled at 1 kHz still gives the filtered acceleration."""
    fine = 1e-5
    t = np.arange(0, 1.0, fine)
    acc = np.sin(2 * np.pi * 3 * t) + 50 * np.sin(2 * np.pi * 2345 * t) * ((t > 0.4) & (t < 0.41))
    vel = np.cumsum(acc) * fine
    reference = low_pass(acc, fine, 20.0)
    step = 100  # 1 kHz
    coarse = low_pass_derivative(vel[::step], fine * step, 20.0)
    core = slice(len(coarse) // 5, 4 * len(coarse) // 5)
    np.testing.assert_allclose(coarse[core], reference[::step][core], atol=2e-3)
    aliased = low_pass(acc[::step], fine * step, 20.0)
    assert np.abs(aliased[core] - reference[::step][core]).max() > 0.1  # what it avoids


def test_fft_length_is_the_smallest_of_factors_2_3_5():
    """Against a brute-force search: the filter pads to the first length >= n with no prime
    factor above 5 (a large prime factor made its FFT several times slower)."""
    from casadock.simulate.signals import _fast_length

    def smooth(m):
        for p in (2, 3, 5):
            while m % p == 0:
                m //= p
        return m == 1

    for n in list(range(1, 2000)) + [80001, 50001, 123457]:
        m = n
        while not smooth(m):
            m += 1
        assert _fast_length(n) == m, n
