"""The exceptions fcgrasp raises: one base class, input errors also ValueErrors."""

from __future__ import annotations

__all__ = [
    "FcgraspError",
    "InvalidPolygonError",
    "InvalidContactError",
    "InvalidArgumentError",
    "InvalidImageError",
]


class FcgraspError(Exception):
    """Base class of every error fcgrasp raises on purpose.

    Examples
    --------
    >>> import fcgrasp
    >>> try:
    ...     fcgrasp.Polygon([[0, 0], [1, 1], [2, 2]])
    ... except fcgrasp.FcgraspError as err:
    ...     print(type(err).__name__)
    InvalidPolygonError
    """


class InvalidPolygonError(FcgraspError, ValueError):
    """The vertices do not describe a valid simple polygon; the message names the
    vertex or edges at fault."""


class InvalidContactError(FcgraspError, ValueError):
    """A contact is off the boundary, on a vertex, or malformed; the message names
    the contact (and grasp, in a batch)."""


class InvalidArgumentError(FcgraspError, ValueError):
    """A numeric or named argument (``mu``, ``fingers``, ...) is out of range."""


class InvalidImageError(FcgraspError, ValueError):
    """An image cannot be decoded (corrupt, empty, not PNG/JPEG/BMP) or holds no
    object to outline; the message says which and, for files, names the path."""
