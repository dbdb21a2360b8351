"""Shared test settings: Hypothesis profiles ("default" for the normal run, "fuzz" for `make fuzz`)."""

from hypothesis import settings

# The normal run (and CI) draws the same examples every time, so that a pass or a
# failure repeats; `make fuzz` draws new ones on every run.
settings.register_profile("default", max_examples=150, deadline=None, derandomize=True)
settings.register_profile("fuzz", max_examples=5000, deadline=None)
settings.load_profile("default")
