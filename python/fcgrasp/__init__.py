"""fcgrasp: force-closure point grasps on 2D polygons, with a Rust core.

Examples
--------
>>> import fcgrasp
>>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
>>> fcgrasp.is_force_closure(square, [[0.5, 0], [0.5, 1]], mu=0.3)
True
"""

from __future__ import annotations

from ._core import __version__

# The former module names, kept so that old imports work; imported first, so that the
# function `solve` below, not the module `fcgrasp.solve`, is the package's `solve`.
from . import analysis as _analysis_module, solve as _solve_module  # noqa: F401
from .closure import epsilon, is_equilibrium, is_force_closure, wrenches
from .quality import GraspAnalysis, analyze, required_friction
from .errors import (
    FcgraspError,
    InvalidArgumentError,
    InvalidContactError,
    InvalidImageError,
    InvalidPolygonError,
)
from . import batch, io, record, shapes
from .imaging import ImageOutline, image_outline, polygon_from_image, read_image
from .imaging import image_outlines, polygons_from_image
from .approach import approachable
from .antipodal import AntipodalGrasps, AntipodalRegion, antipodal_grasps
from .equilibrium import ThreeForceEquilibrium, three_force_equilibrium
from .nguyen import NguyenGrasp, nguyen_grasp, nguyen_grasps
from .geometry import Polygon, contacts_at
from .geometry import BoundaryProjection, snap_contacts
from .synth import GraspResult, derive_seed, solve, solve_many
from . import svg  # notebook pictures: _repr_svg_ and _repr_png_ of the result types

from .regions import ContactRegions, contact_regions
from .robust import RobustQuality, robust_quality
from .standard import resistance

__all__ = [
    "__version__",
    "Polygon",
    "contacts_at",
    "wrenches",
    "is_force_closure",
    "is_equilibrium",
    "epsilon",
    "required_friction",
    "analyze",
    "GraspAnalysis",
    "approachable",
    "antipodal_grasps",
    "AntipodalGrasps",
    "AntipodalRegion",
    "nguyen_grasp",
    "nguyen_grasps",
    "NguyenGrasp",
    "three_force_equilibrium",
    "ThreeForceEquilibrium",
    "solve",
    "solve_many",
    "derive_seed",
    "GraspResult",
    "contact_regions",
    "ContactRegions",
    "robust_quality",
    "RobustQuality",
    "resistance",
    "shapes",
    "io",
    "batch",
    "record",
    "svg",
    "polygon_from_image",
    "image_outline",
    "polygons_from_image",
    "image_outlines",
    "ImageOutline",
    "read_image",
    "FcgraspError",
    "InvalidPolygonError",
    "InvalidContactError",
    "InvalidArgumentError",
    "InvalidImageError",
    "snap_contacts",
    "BoundaryProjection",
]
