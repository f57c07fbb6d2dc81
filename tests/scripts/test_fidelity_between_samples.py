#!/usr/bin/env python3
"""scripts/fidelity/between_samples.py against closed forms: the chord of the d0 circle (a robot at
constant velocity whose samples both lie at d0 from a person dips to sqrt(d0^2 - h^2) at mid-period),
the same with the person moving (only the relative motion counts), and the constant-jerk cubic
against its own end conditions."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "fidelity"))
import between_samples as bs  # noqa: E402

failures = 0


def check(cond, what):
    global failures
    if not cond:
        failures += 1
        print("FAIL:", what)


T, d0 = 0.1, 0.5
for speed in (0.5, 1.0, 1.5):
    h = speed * T / 2
    r = math.sqrt(d0 * d0 - h * h)
    # The robot from (-h, 0) to (h, 0), a person at rest at (0, r): both samples at d0.
    d, tau = bs.interval_min_distance((-h, 0.0), (speed, 0.0), (0.0, 0.0), (0.0, 0.0), (0.0, r, 0.0, 0.0))
    check(abs(d - r) < 1e-12 and abs(tau - T / 2) < 1e-6, f"chord at {speed} m/s: {d} at {tau}, expected {r} at {T / 2}")
    check(abs((d0 - d) - (d0 - math.sqrt(d0 * d0 - h * h))) < 1e-12, "the sagitta")
    # The same relative motion with the robot at rest and the person walking -x.
    d2, tau2 = bs.interval_min_distance((0.0, 0.0), (0.0, 0.0), (0.0, 0.0), (0.0, 0.0), (h, r, -speed, 0.0))
    check(abs(d2 - r) < 1e-12 and abs(tau2 - T / 2) < 1e-6, f"moving person at {speed} m/s: {d2} at {tau2}")
    # Both ends at d0 exactly.
    check(abs(math.hypot(h, r) - d0) < 1e-15, "the samples at d0")

# The cubic: c'' goes linearly from a to a1; its end position and velocity by integration.
c, v, a, a1 = (0.3, -0.2), (0.5, 0.1), (1.0, -2.0), (-3.0, 0.5)
j = tuple((a1[i] - a[i]) / T for i in range(2))
end = bs.com_at(c, v, a, j, T)
for i in range(2):
    expected = c[i] + v[i] * T + (2 * a[i] + a1[i]) * T * T / 6  # exact for a linear c''
    check(abs(end[i] - expected) < 1e-15, f"cubic end {i}: {end[i]} vs {expected}")

# A minimum at the interval's end is found there (no interior dip): moving straight away.
d3, tau3 = bs.interval_min_distance((0.0, 0.0), (-1.0, 0.0), (0.0, 0.0), (0.0, 0.0), (0.6, 0.0, 0.0, 0.0))
check(abs(d3 - 0.6) < 1e-12 and tau3 < 1e-9, f"receding: {d3} at {tau3}")

print("between_samples:", "FAILED" if failures else "ok")
sys.exit(1 if failures else 0)
