"""Shared test settings: Hypothesis profiles ("default" for the normal run, "fuzz" for `make fuzz`)."""

from hypothesis import settings

settings.register_profile("default", max_examples=150, deadline=None)
settings.register_profile("fuzz", max_examples=5000, deadline=None)
settings.load_profile("default")
