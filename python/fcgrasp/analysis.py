"""Former home of the grasp tests and the analysis, kept so that old imports work: see :mod:`fcgrasp.closure` and :mod:`fcgrasp.quality`."""

from __future__ import annotations

from .closure import BoolResult, FloatResult, epsilon, is_equilibrium, is_force_closure, wrenches  # noqa: F401
from .quality import GraspAnalysis, analyze, required_friction

__all__ = ["wrenches", "is_force_closure", "is_equilibrium", "epsilon", "required_friction", "analyze", "GraspAnalysis"]
