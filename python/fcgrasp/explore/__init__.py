"""`fcgrasp explore`: a local web page to drag fingers along a part and watch its grasp measures live, served by the standard library.

The server is :mod:`http.server` (``ThreadingHTTPServer``): a page for one local user
needs no framework, and the bare wheel then needs nothing beyond numpy. It listens
on 127.0.0.1 only, serves the page's three files from the package, and answers a few
JSON requests; every request is validated (a 4xx answer carries the message the page
shows) and no request can stop the server.
"""

from __future__ import annotations

import base64
import binascii
import json
import math
import tempfile
import threading
import traceback
import webbrowser
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any, Optional

import numpy as np

__all__ = ["ExploreServer", "make_server", "serve", "Part", "load_part"]

STATIC = Path(__file__).resolve().parent / "static"
FILES = {"/": ("index.html", "text/html; charset=utf-8"),
         "/static/app.js": ("app.js", "text/javascript; charset=utf-8"),
         "/static/style.css": ("style.css", "text/css; charset=utf-8")}
#: Limits on what a request may ask for (a page for one part, not a batch service).
MAX_BODY = 16 * 1024 * 1024
MAX_VERTICES = 2000
MAX_GENERATIONS = 1000
MAX_POPULATION = 1000
IMAGE_TYPES = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg", ".bmp": "image/bmp"}


class RequestError(Exception):
    """A request the server refuses: HTTP ``status`` and the message the page shows."""

    def __init__(self, status: int, message: str) -> None:
        super().__init__(message)
        self.status = status


class Part:
    """The part on the page: its name, vertices and, for a photo, the image (a data URL)."""

    def __init__(self, name: str, vertices: Any, image: Optional[str] = None, size: Optional[tuple[int, int]] = None):
        self.name, self.vertices, self.image, self.size = name, np.asarray(vertices, dtype=float), image, size

    def to_dict(self) -> dict[str, Any]:
        """The part as the page reads it.

        Examples
        --------
        >>> from fcgrasp.explore import Part
        >>> d = Part("square", [[0, 0], [1, 0], [1, 1], [0, 1]]).to_dict()
        >>> sorted(d)
        ['image', 'image_size', 'name', 'vertices']
        >>> d["name"], d["vertices"], d["image"], d["image_size"]
        ('square', [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None, None)

        A photo's part carries its image and its size ``[w, h]`` as a list:

        >>> photo = Part("photo.png", [[0, 0], [60, 0], [0, 40]], "data:image/png;base64,", (60, 40))
        >>> photo.to_dict()["image_size"]
        [60, 40]
        """
        return {"name": self.name, "vertices": self.vertices.tolist(), "image": self.image,
                "image_size": list(self.size) if self.size else None}


def _solid(name: str, shape: Any) -> Any:
    """``shape``'s vertices; a part with holes (a :class:`fcgrasp.Polygon` from
    :func:`fcgrasp.io.load_shape`) is refused: the page draws one outline."""
    holes = getattr(shape, "holes", None)
    if holes:
        from ..errors import InvalidPolygonError

        raise InvalidPolygonError(
            f"{name}: the part has {len(holes)} hole(s), which the explorer cannot show; "
            "grasp it with fcgrasp.solve or `fcgrasp solve` (docs/holes.md)"
        )
    return shape


def load_part(spec: Optional[str], data: Optional[bytes] = None, **image_options: Any) -> Part:
    """A gallery name, a vertices file or a photo (path ``spec``, or its bytes ``data``
    with ``spec`` the file name) as a :class:`Part`.

    Examples
    --------
    >>> from fcgrasp.explore import load_part
    >>> load_part("square").vertices.shape
    (4, 2)
    """
    from ..imaging import image_outline
    from ..io import load_shape

    spec = spec or "l_shape"
    suffix = Path(spec).suffix.lower()
    if data is None:
        if suffix in IMAGE_TYPES and Path(spec).exists():
            data = Path(spec).read_bytes()
        else:
            return Part(Path(spec).name, _solid(spec, load_shape(spec)))
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / ("upload" + (suffix if suffix in IMAGE_TYPES or suffix in (".json", ".txt", ".geojson")
                                           else ".txt"))
        path.write_bytes(data)
        if suffix in IMAGE_TYPES:
            outline = image_outline(path, **image_options)
            h, w = outline.image.shape[:2]
            url = f"data:{IMAGE_TYPES[suffix]};base64," + base64.b64encode(data).decode()
            return Part(Path(spec).name, outline.vertices, url, (w, h))
        return Part(Path(spec).name, _solid(spec, load_shape(path)))


def _number(body: dict[str, Any], name: str, default: Any, lo: float, hi: float, integer: bool = False) -> Any:
    value = body.get(name, default)
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or (integer and not float(value).is_integer()):
        raise RequestError(400, f"`{name}` must be {'an integer' if integer else 'a number'}, got {value!r}")
    if not (lo <= value <= hi) or not math.isfinite(value):
        raise RequestError(422, f"`{name}` must lie in [{lo:g}, {hi:g}], got {value!r}")
    return int(value) if integer else float(value)


def _points(body: dict[str, Any], name: str, lo: int, hi: int) -> np.ndarray:
    value = body.get(name)
    if not isinstance(value, list):
        raise RequestError(400, f"`{name}` must be a list of [x, y] pairs")
    if not lo <= len(value) <= hi:
        status = 413 if len(value) > hi else 422
        raise RequestError(status, f"`{name}` must hold {lo} to {hi} points, got {len(value)}")
    for i, p in enumerate(value):
        if (not isinstance(p, list) or len(p) != 2
                or not all(isinstance(c, (int, float)) and not isinstance(c, bool) for c in p)):
            raise RequestError(400, f"`{name}` entry {i} must be an [x, y] pair of numbers, got {p!r}")
    return np.asarray(value, dtype=float)


def analyze_request(body: dict[str, Any]) -> dict[str, Any]:
    """``{"vertices", "contacts", "mu"}`` -> the analysis (``GraspAnalysis.to_dict()``)
    with the grasp's independent contact regions under ``"regions"`` (their ``radius``
    and their ``ends``, (k, 2, 2); no ends when the grasp is not force closure).

    Examples
    --------
    Two fingers pinching a unit square across, with ``mu = 0.3``: force closure, and
    each finger may slide up to ``0.15`` (the line between them then tilts by
    ``2 * 0.15 / 1 = mu``, the edge of the friction cones):

    >>> from fcgrasp.explore import analyze_request
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> out = analyze_request({"vertices": square, "contacts": [[0.5, 0], [0.5, 1]], "mu": 0.3})
    >>> out["force_closure"], round(out["regions"]["radius"], 4), len(out["regions"]["ends"])
    (True, 0.15, 2)

    Without friction two fingers never close, so there are no regions:

    >>> out = analyze_request({"vertices": square, "contacts": [[0.5, 0], [0.5, 1]], "mu": 0.0})
    >>> out["force_closure"], out["regions"]
    (False, {'radius': 0.0, 'ends': None})
    """
    from ..quality import analyze
    from ..regions import contact_regions

    vertices = _points(body, "vertices", 3, MAX_VERTICES)
    contacts = _points(body, "contacts", 1, 16)
    mu = _number(body, "mu", 0.3, 0.0, 1e6)
    out = analyze(vertices, contacts, mu=mu).to_dict()
    regions = contact_regions(vertices, contacts, mu=mu) if len(contacts) >= 2 else None
    ends = np.asarray(regions.ends) if regions is not None and regions.force_closure else None
    out["regions"] = {
        "radius": float(regions.radius) if regions is not None else 0.0,
        "ends": ends.tolist() if ends is not None else None,
    }
    return out


def solve_request(body: dict[str, Any]) -> dict[str, Any]:
    """``{"vertices", "fingers", "mu", "objective", "seed"}`` -> the GA's result and its convergence picture.

    Examples
    --------
    >>> from fcgrasp.explore import RequestError, solve_request
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> out = solve_request({"vertices": square, "fingers": 3, "seed": 1, "generations": 5})
    >>> sorted(out)
    ['convergence_svg', 'result']
    >>> len(out["result"]["contacts"]), out["result"]["seed"], len(out["result"]["history"])
    (3, 1, 6)
    >>> chart = out["convergence_svg"]
    >>> chart.startswith("<svg"), chart.count("<polygon")  # one polygon: the chart's frame
    (True, 1)

    A setting out of range is refused with the status and message the page shows:

    >>> try:
    ...     solve_request({"vertices": square, "fingers": 0})
    ... except RequestError as err:
    ...     print(err.status, err)
    422 `fingers` must lie in [1, 16], got 0
    """
    from .. import svg
    from ..synth import solve

    vertices = _points(body, "vertices", 3, MAX_VERTICES)
    objective = body.get("objective", "paper")
    if not isinstance(objective, str):
        raise RequestError(400, f"`objective` must be a string, got {objective!r}")
    result = solve(vertices, fingers=_number(body, "fingers", 3, 1, 16, integer=True),
                   mu=_number(body, "mu", 0.3, 0.0, 1e6), objective=objective,
                   generations=_number(body, "generations", None, 1, MAX_GENERATIONS, integer=True),
                   population=_number(body, "population", None, 2, MAX_POPULATION, integer=True),
                   seed=_number(body, "seed", None, 0, 2**53, integer=True))
    chart = svg.Panel(width=360, height=200, title="convergence (best, mean; log)")
    svg.draw_convergence(chart, result.history)
    return {"result": result.to_dict(), "convergence_svg": svg.Figure([chart]).to_svg()}


class ExploreServer(ThreadingHTTPServer):
    """The explorer's HTTP server (loopback only) holding the part it was started with."""

    daemon_threads = True

    def __init__(self, part: Part, port: int = 0) -> None:
        self.part = part
        super().__init__(("127.0.0.1", port), _Handler)

    @property
    def url(self) -> str:
        """The page's address.

        Examples
        --------
        >>> import json, threading, urllib.request
        >>> from fcgrasp.explore import ExploreServer, Part
        >>> server = ExploreServer(Part("square", [[0, 0], [1, 0], [1, 1], [0, 1]]))
        >>> server.server_address[1] > 0, server.url == f"http://127.0.0.1:{server.server_address[1]}/"
        (True, True)
        >>> thread = threading.Thread(target=server.serve_forever, daemon=True)
        >>> thread.start()
        >>> opener = urllib.request.build_opener(urllib.request.ProxyHandler({}))  # loopback: no proxy
        >>> with opener.open(server.url + "api/part", timeout=10) as answer:
        ...     json.loads(answer.read())["name"]
        'square'
        >>> server.shutdown(); thread.join(); server.server_close()
        """
        return f"http://127.0.0.1:{self.server_address[1]}/"


class _Handler(BaseHTTPRequestHandler):
    server: ExploreServer
    server_version = "fcgrasp-explore"

    def log_message(self, format: str, *args: Any) -> None:  # noqa: A002 - the base class's name
        pass  # quiet: the page shows every error

    def _send(self, status: int, body: bytes, content_type: str) -> None:
        self.send_response(status)
        self.send_header("Content-Type", content_type)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.end_headers()
        self.wfile.write(body)

    def _json(self, status: int, value: Any) -> None:
        self._send(status, json.dumps(value, allow_nan=False).encode(), "application/json")

    def _guard(self, work: Any) -> None:
        try:
            work()
        except RequestError as err:
            self._json(err.status, {"error": str(err)})
        except (ValueError, TypeError) as err:  # fcgrasp's input errors are ValueErrors
            self._json(422, {"error": str(err).replace("\n", " ")})
        except Exception as err:  # never let one request stop the server
            traceback.print_exc()
            self._json(500, {"error": f"internal error: {type(err).__name__}: {err}"})

    def do_GET(self) -> None:  # noqa: N802 - http.server's name
        def work() -> None:
            path = self.path.split("?", 1)[0]
            if path in FILES:
                name, content_type = FILES[path]
                self._send(200, (STATIC / name).read_bytes(), content_type)
            elif path == "/api/part":
                from .. import shapes

                self._json(200, {**self.server.part.to_dict(), "shapes": shapes.names()})
            else:
                raise RequestError(404, f"no such page: {path}")

        self._guard(work)

    def do_POST(self) -> None:  # noqa: N802 - http.server's name
        def work() -> None:
            routes = {"/api/analyze": analyze_request, "/api/solve": solve_request, "/api/load": self._load}
            if self.path not in routes:
                raise RequestError(404, f"no such request: POST {self.path}")
            self._json(200, routes[self.path](self._body()))

        self._guard(work)

    def _body(self) -> dict[str, Any]:
        length = self.headers.get("Content-Length")
        if length is None or not length.isdigit():
            raise RequestError(411, "a request body with Content-Length is required")
        if int(length) > MAX_BODY:
            raise RequestError(413, f"request body of {int(length)} bytes; at most {MAX_BODY}")
        raw = self.rfile.read(int(length))
        try:
            body = json.loads(raw)
        except (ValueError, UnicodeDecodeError) as err:
            raise RequestError(400, f"the request body is not JSON: {err}") from err
        if not isinstance(body, dict):
            raise RequestError(400, "the request body must be a JSON object")
        return body

    def _load(self, body: dict[str, Any]) -> dict[str, Any]:
        from .. import shapes

        if isinstance(body.get("name"), str) and "data" not in body:
            if body["name"] not in shapes.names():
                raise RequestError(422, f"no gallery shape {body['name']!r}")
            return Part(body["name"], shapes.get(body["name"])).to_dict()
        filename, data = body.get("filename"), body.get("data")
        if not isinstance(filename, str) or not isinstance(data, str):
            raise RequestError(400, "a file upload needs `filename` and base64 `data` strings")
        try:
            raw = base64.b64decode(data.split(",", 1)[-1], validate=True)
        except (binascii.Error, ValueError) as err:
            raise RequestError(400, f"`data` is not base64: {err}") from err
        invert = body.get("invert", False)
        if not isinstance(invert, bool):
            raise RequestError(400, "`invert` must be true or false")
        part = load_part(filename, raw, invert=invert) if Path(filename).suffix.lower() in IMAGE_TYPES \
            else load_part(filename, raw)
        if len(part.vertices) > MAX_VERTICES:
            raise RequestError(413, f"{len(part.vertices)} vertices; at most {MAX_VERTICES}")
        return part.to_dict()


def make_server(spec: Optional[str] = None, port: int = 0, **image_options: Any) -> ExploreServer:
    """The explorer's server for a gallery name, vertices file or photo (not started).

    Examples
    --------
    >>> from fcgrasp.explore import make_server
    >>> server = make_server("square")
    >>> server.url.startswith("http://127.0.0.1:")
    True
    >>> server.server_close()
    """
    return ExploreServer(load_part(spec, **image_options), port)


def serve(spec: Optional[str] = None, port: int = 0, open_browser: bool = True, **image_options: Any) -> int:
    """Run the explorer until Ctrl-C (what ``fcgrasp explore`` does); returns 0.

    Examples
    --------
    It blocks until Ctrl-C, so this example is not run (``ExploreServer.url``
    shows a server answering, and ``tests/test_explore.py`` stops one by Ctrl-C):

    >>> from fcgrasp.explore import serve
    >>> serve("square", port=8765, open_browser=False)  # doctest: +SKIP
    fcgrasp explore: square at http://127.0.0.1:8765/ (Ctrl-C stops)
    fcgrasp explore: stopped
    0
    """
    server = make_server(spec, port, **image_options)
    print(f"fcgrasp explore: {server.part.name} at {server.url} (Ctrl-C stops)", flush=True)
    if open_browser:
        threading.Thread(target=webbrowser.open, args=(server.url,), daemon=True).start()
    try:
        server.serve_forever(poll_interval=0.2)
    except KeyboardInterrupt:
        print("fcgrasp explore: stopped", flush=True)
    finally:
        server.server_close()
    return 0
