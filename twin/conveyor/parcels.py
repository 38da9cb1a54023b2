"""Parcel geometry: boxes and trimesh-loaded meshes, with mass properties and a 2-D footprint.

The footprint is the convex hull of the parcel's outline seen from above, in the body frame
centred on the centre of mass; the inverse kinematics drives the rollers under it.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from twin.errors import ScenarioError
from twin.models import GRAVITY
from twin.scenario.schema import ParcelConfig


@dataclass(frozen=True)
class ParcelShape:
    """A parcel ready to be placed: body-frame geometry about its centre of mass [m, kg]."""

    footprint: np.ndarray  # (k, 2) convex polygon, counter-clockwise
    bottom: float  # height of the centre of mass above the parcel's lowest point
    mass: float
    inertia: np.ndarray  # (3, 3) about the centre of mass
    friction: float
    half_size: np.ndarray | None  # box half-edges (3,), or None for a mesh
    vertices: np.ndarray | None  # mesh vertices (n, 3) about the centre of mass
    faces: np.ndarray | None  # mesh triangles (m, 3)

    @functools.cached_property
    def radius(self) -> float:
        """Largest footprint distance from the centre of mass."""
        return float(np.max(np.hypot(self.footprint[:, 0], self.footprint[:, 1])))

    @functools.cached_property
    def _area_radii(self) -> np.ndarray:
        """Distances from the centre of a 100 × 100 grid of cell centres covering the footprint's area [m]."""
        lo, hi = self.footprint.min(axis=0), self.footprint.max(axis=0)
        axes = [np.linspace(a, b, 101)[:-1] + 0.005 * (b - a) for a, b in zip(lo, hi, strict=True)]
        pts = np.stack(np.meshgrid(*axes), axis=-1).reshape(-1, 2)
        normals, offsets = self.halfplanes
        pts = pts[np.all(pts @ normals.T <= offsets, axis=1)]
        return np.hypot(pts[:, 0], pts[:, 1])

    @property
    def mean_radius(self) -> float:
        """Mean distance of the footprint's area from the centre [m]: the lever arm of uniform-pressure friction."""
        return float(np.mean(self._area_radii))

    @property
    def gyration(self) -> float:
        """The footprint's radius of gyration about its centre [m]: turns ω into the rim speed it causes."""
        return float(np.sqrt(np.mean(self._area_radii**2)))

    def friction_limits(self, roller_friction: float) -> tuple[float, float]:
        """Largest accelerations friction gives the parcel: a_max = μ g [m/s²], α_max = μ m g r̄ / I_zz [rad/s²].

        μ is the parcel–roller pair friction, the smaller of the two coefficients (as in the MJCF's pairs).
        """
        mu = min(roller_friction, self.friction)
        return mu * GRAVITY, mu * self.mass * GRAVITY * self.mean_radius / float(self.inertia[2, 2])

    @functools.cached_property
    def halfplanes(self) -> tuple[np.ndarray, np.ndarray]:
        """Outward edge normals (k, 2) and offsets (k,): a point p is inside when n·p ≤ d for every edge."""
        edges = np.roll(self.footprint, -1, axis=0) - self.footprint
        normals = np.column_stack([edges[:, 1], -edges[:, 0]])
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        return normals, np.einsum("ij,ij->i", normals, self.footprint)


def _cross(a: np.ndarray, b: np.ndarray) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def _convex_hull_2d(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise convex hull (monotone chain) of (n, 2) points."""
    pts = np.unique(np.round(points, 12), axis=0)
    if len(pts) < 3:
        return pts

    def half(seq: np.ndarray) -> list[np.ndarray]:
        out: list[np.ndarray] = []
        for p in seq:
            while len(out) >= 2 and _cross(out[-1] - out[-2], p - out[-2]) <= 0:
                out.pop()
            out.append(p)
        return out

    lower, upper = half(pts), half(pts[::-1])
    return np.array(lower[:-1] + upper[:-1])


def box_shape(cfg: ParcelConfig) -> ParcelShape:
    """A solid box of uniform density."""
    hx, hy, hz = (0.5 * s for s in cfg.size)
    m = cfg.mass
    inertia = np.diag([m * (hy**2 + hz**2) / 3, m * (hx**2 + hz**2) / 3, m * (hx**2 + hy**2) / 3])
    footprint = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
    return ParcelShape(
        footprint=footprint,
        bottom=hz,
        mass=m,
        inertia=inertia,
        friction=cfg.friction,
        half_size=np.array([hx, hy, hz]),
        vertices=None,
        faces=None,
    )


MIN_EXTENT, MAX_EXTENT = 1e-3, 100.0  # a parcel's smallest and largest allowed extent [m]


def _format_problem(path: Path) -> str | None:
    """Why `path` cannot be an STL or OBJ file, found before trimesh reads it, else None.

    trimesh reads a file that is not a binary STL as ASCII, and for bytes that are not UTF-8 it
    imports an optional encoding detector: the error then named a missing module, not the file.
    """
    suffix = path.suffix.lower()
    if suffix not in (".stl", ".obj"):
        return f"its suffix is {suffix or 'missing'!r}; allowed: .stl or .obj"
    try:
        data = path.read_bytes()
    except OSError as exc:
        return f"it cannot be read ({exc.strerror})"
    if suffix == ".stl" and len(data) >= 84 and len(data) == 84 + 50 * int.from_bytes(data[80:84], "little"):
        return None  # a binary STL: header, triangle count, 50 bytes per triangle
    try:
        data.decode("utf-8")
    except UnicodeDecodeError:
        if suffix == ".stl":
            return "neither a binary STL (its size does not match its triangle count) nor ASCII text"
        return "not UTF-8 text (OBJ is a text format)"
    return None


@functools.lru_cache(maxsize=32)
def _load_mesh(path: str, modified_ns: int, scale: float, label: str):
    """The scaled mesh of `path` (cached per file version and scale: sweeps reuse it)."""
    import trimesh

    problem = _format_problem(Path(path))
    if problem:
        raise ScenarioError(f"{label}: not a readable STL/OBJ mesh: {problem}")
    try:
        mesh = trimesh.load_mesh(path, force="mesh")
    except Exception as exc:  # trimesh raises many types for unreadable files
        detail = str(exc).splitlines()[0] if str(exc) else ""
        raise ScenarioError(f"{label}: not a readable STL/OBJ mesh ({type(exc).__name__}: {detail})") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) < 4:
        raise ScenarioError(f"{label}: holds no triangle mesh")
    mesh.apply_scale(scale)
    return mesh


def mesh_shape(cfg: ParcelConfig, where: str) -> ParcelShape:
    """A closed STL/OBJ mesh of uniform density; trimesh gives its volume, centre of mass and inertia."""
    path = Path(cfg.mesh)
    label = f"{where}.mesh = {cfg.mesh!r}"
    if not path.is_file():
        raise ScenarioError(f"{label}: file not found")
    mesh = _load_mesh(str(path), path.stat().st_mtime_ns, cfg.mesh_scale, label).copy()
    extent = np.ptp(np.asarray(mesh.vertices), axis=0)
    if not np.all(np.isfinite(extent)) or extent.min() < MIN_EXTENT or extent.max() > MAX_EXTENT:
        raise ScenarioError(
            f"{where}.mesh_scale = {cfg.mesh_scale:g}: makes the mesh {extent.min():.3g} to {extent.max():.3g} m; "
            f"allowed: extents from {MIN_EXTENT:g} to {MAX_EXTENT:g} m"
        )
    if not mesh.is_watertight or mesh.volume <= 0.0:
        raise ScenarioError(
            f"{label}: mesh is not closed (watertight with positive volume), so its mass properties are undefined"
        )
    mesh.density = cfg.mass / mesh.volume
    com = mesh.center_mass
    vertices = np.asarray(mesh.vertices) - com
    return ParcelShape(
        footprint=_convex_hull_2d(vertices[:, :2]),
        bottom=float(-vertices[:, 2].min()),
        mass=cfg.mass,
        inertia=np.asarray(mesh.moment_inertia),
        friction=cfg.friction,
        half_size=None,
        vertices=vertices,
        faces=np.asarray(mesh.faces),
    )


def parcel_shape(cfg: ParcelConfig, where: str = "parcel") -> ParcelShape:
    """The shape a parcel table describes: its mesh when given, else its box."""
    return mesh_shape(cfg, where) if cfg.mesh else box_shape(cfg)
