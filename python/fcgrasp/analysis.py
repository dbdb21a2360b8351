"""Former home of the grasp tests and the analysis, kept so that old imports work: see :mod:`fcgrasp.closure` and :mod:`fcgrasp.quality`."""

from __future__ import annotations

from .closure import epsilon, is_equilibrium, is_force_closure, wrenches
from .quality import GraspAnalysis, analyze, required_friction

__all__ = ["wrenches", "is_force_closure", "is_equilibrium", "epsilon", "required_friction", "analyze", "GraspAnalysis"]
