"""The platform in the FE model: rigid (``rigidLink``), an elastic plate (shells) or a beam frame.

Each builder adds the platform's nodes and elements, and returns the node of every
limb's platform joint centre. The reference node P (where the wrench acts and the
deflection is read) exists before the builder runs.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from ..errors import InvalidInputError
from .builder import DomainBuilder
from .geometry import FEGeometry, perpendicular
from .options import FramePlatform, Platform, ShellPlatform

COINCIDENT = 1e-9
"""Relative distance (to the mechanism size) below which two points are one node."""


def build_platform(builder: DomainBuilder, geometry: FEGeometry, platform: Platform, reference_node: int) -> list[int]:
    """Add the platform; return the platform joint node of each limb, in limb order."""
    if isinstance(platform, ShellPlatform):
        return _shell(builder, geometry, platform, reference_node)
    if isinstance(platform, FramePlatform):
        return _frame(builder, geometry, platform, reference_node)
    return _rigid(builder, geometry, reference_node)


def _rigid(builder: DomainBuilder, geometry: FEGeometry, reference_node: int) -> list[int]:
    """One node per limb at B_i, a ``rigidLink('beam')`` slave of P (P itself when B_i = P)."""
    tol = COINCIDENT * geometry.size
    nodes = []
    for limb in geometry.limbs:
        if np.linalg.norm(limb.platform_point - geometry.reference_point) <= tol:
            nodes.append(reference_node)
            continue
        node = builder.node(limb.platform_point)
        builder.ops.rigidLink("beam", reference_node, node)
        nodes.append(node)
    return nodes


def _vertices(geometry: FEGeometry, what: str) -> tuple[NDArray[np.float64], list[int], float]:
    """The distinct platform joint centres in the platform frame, sorted by angle about P.

    Returns:
        (vertices v x 3 [m, platform frame about P], vertex index of each limb, plane height z0 [m]).

    """
    tol = COINCIDENT * geometry.size
    local = [geometry.rotation.T @ (limb.platform_point - geometry.reference_point) for limb in geometry.limbs]
    z0 = float(np.mean([p[2] for p in local]))
    if max(abs(p[2] - z0) for p in local) > max(tol, 1e-9):
        raise InvalidInputError(f"a {what} platform needs the platform joint centres in one plane normal to the platform z axis")
    distinct: list[NDArray[np.float64]] = []
    owner = []
    for p in local:
        for k, q in enumerate(distinct):
            if np.linalg.norm(p - q) <= tol:
                owner.append(k)
                break
        else:
            owner.append(len(distinct))
            distinct.append(p)
    if len(distinct) < 3:
        raise InvalidInputError(f"a {what} platform needs at least three distinct platform joint centres, got {len(distinct)}")
    angles = [math.atan2(p[1], p[0]) for p in distinct]
    order = sorted(range(len(distinct)), key=lambda k: angles[k])
    rank = {k: r for r, k in enumerate(order)}
    return np.array([distinct[k] for k in order]), [rank[k] for k in owner], z0


def _inradius(vertices: NDArray[np.float64]) -> float:
    """Smallest distance [m] from the plate centre (local z axis) to a polygon side."""
    out = math.inf
    for k, v in enumerate(vertices):
        side = vertices[(k + 1) % len(vertices)][:2] - v[:2]
        out = min(out, abs(side[0] * v[1] - side[1] * v[0]) / float(np.hypot(*side)))
    return out


def _to_base(geometry: FEGeometry, local: NDArray[np.float64]) -> NDArray[np.float64]:
    return geometry.reference_point + geometry.rotation @ local


def _shell(builder: DomainBuilder, geometry: FEGeometry, plate: ShellPlatform, reference_node: int) -> list[int]:
    """A polygonal plate through the joint centres, ShellMITC4 quads, loaded through a rigid hub."""
    ops = builder.ops
    vertices, owner, z0 = _vertices(geometry, "shell")
    inradius = _inradius(vertices)
    if plate.hub_radius >= 0.8 * inradius:
        raise InvalidInputError(f"shell platform hub radius {plate.hub_radius} m must be well inside the plate (inradius {inradius:.4g} m)")
    d = plate.divisions
    rim = [vertices[k] + (j / d) * (vertices[(k + 1) % len(vertices)] - vertices[k]) for k in range(len(vertices)) for j in range(d)]
    columns = len(rim)
    grid: list[list[int]] = []
    for ring in range(plate.rings + 1):
        row = []
        for point in rim:
            theta = math.atan2(point[1], point[0])
            hub = np.array([plate.hub_radius * math.cos(theta), plate.hub_radius * math.sin(theta), z0])
            row.append(builder.node(_to_base(geometry, hub + (ring / plate.rings) * (point - hub))))
        grid.append(row)
    for node in grid[0]:
        ops.rigidLink("beam", reference_node, node)
    section = builder.plate_section(plate.young, plate.poisson, plate.thickness)
    for ring in range(plate.rings):
        for j in range(columns):
            n1, n2 = grid[ring][j], grid[ring + 1][j]
            n3, n4 = grid[ring + 1][(j + 1) % columns], grid[ring][(j + 1) % columns]
            ops.element("ShellMITC4", builder.element_tag(), n1, n2, n3, n4, section)
    joints = []
    plate_nodes = [(node, np.array(builder.ops.nodeCoord(node))) for row in grid[1:] for node in row]
    for k in range(len(vertices)):
        centre = _to_base(geometry, vertices[k])
        joint = builder.node(centre)
        for node, xyz in plate_nodes:
            if np.linalg.norm(xyz - centre) <= plate.pad_radius + COINCIDENT * geometry.size:
                ops.rigidLink("beam", joint, node)
        joints.append(joint)
    return [joints[k] for k in owner]


def _frame(builder: DomainBuilder, geometry: FEGeometry, frame: FramePlatform, reference_node: int) -> list[int]:
    """Spokes from P to every distinct joint centre and a rim between consecutive ones, rigidly connected."""
    ops = builder.ops
    vertices, owner, _ = _vertices(geometry, "frame")
    tol = COINCIDENT * geometry.size
    if min(float(np.linalg.norm(v)) for v in vertices) <= tol:
        raise InvalidInputError("a frame platform needs every platform joint centre away from the reference point")
    nodes = [builder.node(_to_base(geometry, v)) for v in vertices]
    area = math.pi * frame.diameter**2 / 4
    inertia = math.pi * frame.diameter**4 / 64
    normal = geometry.rotation[:, 2]
    points = [geometry.reference_point] + [_to_base(geometry, v) for v in vertices]
    tags = [reference_node] + nodes
    members = [(0, k + 1) for k in range(len(nodes))] + [(k + 1, (k + 1) % len(nodes) + 1) for k in range(len(nodes))]
    for i, j in members:
        axis = (points[j] - points[i]) / np.linalg.norm(points[j] - points[i])
        vecxz = normal if abs(axis @ normal) < 0.9 else perpendicular(axis)
        transform = builder.linear_transform(vecxz)
        ops.element(
            "elasticBeamColumn", builder.element_tag(), tags[i], tags[j],
            area, frame.young, frame.shear, 2 * inertia, inertia, inertia, transform,
        )  # fmt: skip
    return [nodes[k] for k in owner]
