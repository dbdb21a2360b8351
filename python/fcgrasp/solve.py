"""Former home of grasp synthesis, kept so that old imports work: see :mod:`fcgrasp.synth`."""

from __future__ import annotations

from .synth import GraspResult, derive_seed, solve, solve_many

__all__ = ["solve", "solve_many", "derive_seed", "GraspResult"]
