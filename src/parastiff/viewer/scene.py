"""The scene as data: every object, its shape, colour and placement, without Meshcat.

:func:`build_scene` turns a configuration and its analysis into a :class:`Scene`;
:mod:`parastiff.viewer.send` is the thin layer that hands it to Meshcat. Keeping
the two apart lets the tests read the scene that would be drawn.

Paths (Meshcat scene-tree names) under ``/parastiff``::

    model/<geometry>          the URDF's visuals, and primitives where they are missing
                              (model/parastiff_<...>); limb parts coloured by force
    limb_forces/<limb>/...    one arrow per limb at its platform joint B
    wrench/force/...          the external force at the platform reference point
    wrench/moment/...         the external moment (double head)
    ghost/<geometry>          the deflected platform, displacement magnified
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..errors import InvalidInputError
from ..spatial import rotation_vector_to_matrix
from .arrows import Arrow, ArrowStyle
from .colors import EXTERNAL_FORCE, EXTERNAL_MOMENT, GHOST, RGB, EnergyColormap, ForceColormap
from .visual_model import UNIT_CONE, UNIT_CYLINDER, Shape, VisualModel

if TYPE_CHECKING:
    from ..kinematics import Configuration
    from ..stiffness import StiffnessResult

Matrix = NDArray[np.float64]
ROOT = "/parastiff"

COLOR_BY = ("force", "energy")
"""What the limbs' colour shows: their axial force (sign and size) or their share of the strain energy."""


@dataclass(frozen=True)
class SceneOptions:
    """What to draw and at which scales.

    Attributes:
        force_scale: arrow length per newton [m/N]; None chooses it so that the
            largest limb force is drawn ``target_length`` long.
        moment_scale: arrow length per newton-metre [m/(N m)]; None uses
            force_scale / characteristic length (a moment M drawn like the force
            M / L that gives it at the platform's radius).
        target_length: drawn length of the largest limb force when force_scale is
            None [m]; None uses half the mean limb length.
        deflection_scale: magnification of the deflection for the ghost
            (dimensionless); None chooses it so that the platform moves by 30 % of
            its characteristic length; 0 draws no ghost.
        ghost: whether to draw the deflected platform.
        colormap: force-to-colour map of the limbs and their arrows.
        ghost_opacity: opacity of the ghost (0..1).
        keep_empty: keep zero-length arrows in the scene (collapsed to a point),
            so that every frame of an animation has the same objects.
        color_by: "force" (the sign and size of each limb's axial force) or "energy"
            (each limb's share of the strain energy, the weak link amber); arrows keep
            the force colours.

    """

    force_scale: float | None = None
    moment_scale: float | None = None
    target_length: float | None = None
    deflection_scale: float | None = None
    ghost: bool = True
    colormap: ForceColormap = field(default_factory=ForceColormap)
    ghost_opacity: float = 0.35
    keep_empty: bool = False
    color_by: str = "force"

    def __post_init__(self) -> None:
        if self.color_by not in COLOR_BY:
            raise InvalidInputError(f"color_by must be one of {', '.join(COLOR_BY)}, got {self.color_by!r}")
        for name in ("force_scale", "moment_scale", "target_length", "deflection_scale"):
            value = getattr(self, name)
            if value is not None and (not np.isfinite(value) or value < 0):
                raise InvalidInputError(f"{name} must be a finite number >= 0, got {value!r}")


@dataclass(frozen=True)
class SceneObject:
    """One object of the scene.

    Attributes:
        path: scene-tree path, e.g. ``/parastiff/limb_forces/leg1/shaft``.
        shape: what to draw, in the object's own frame [m].
        color: (r, g, b) in 0..1.
        opacity: 0..1.
        transform: 4x4 placement in the base frame (may scale the shape).
        kind: "model", "limb_force", "external_force", "external_moment" or "ghost".
        limb: the limb it belongs to, if any.

    """

    path: str
    shape: Shape
    color: RGB
    opacity: float
    transform: Matrix
    kind: str
    limb: str | None = None


@dataclass(frozen=True)
class Scene:
    """Everything the viewer draws for one configuration and load.

    Attributes:
        objects: the objects, in drawing order.
        limb_arrows: the arrow of each limb, by limb name (the force the platform
            exerts on the limb at B: pointing away from the limb for tension,
            into it for compression).
        force_arrow: the external force F, tip at the reference point (None if F = 0).
        moment_arrow: the external moment M, tail at the reference point (None if M = 0).
        limb_forces: axial force of each limb [N], tension positive.
        force_scale: [m/N] of every force arrow.
        moment_scale: [m/(N m)] of the moment arrow.
        deflection_scale: magnification of the ghost's displacement (0: no ghost).
        color_by: what the limbs' colour shows ("force" or "energy").
        weak_link: with "energy": the component holding the largest share, e.g. "leg3 ball_screw 9.1 %".

    """

    objects: tuple[SceneObject, ...]
    limb_arrows: dict[str, Arrow]
    force_arrow: Arrow | None
    moment_arrow: Arrow | None
    limb_forces: dict[str, float]
    force_scale: float
    moment_scale: float
    deflection_scale: float
    color_by: str = "force"
    weak_link: str = ""

    def object(self, path: str) -> SceneObject:
        """The object at ``path``."""
        for obj in self.objects:
            if obj.path == path:
                return obj
        raise KeyError(f"no object {path!r} in the scene")

    def paths(self) -> list[str]:
        """Every object's path, in drawing order."""
        return [obj.path for obj in self.objects]

    def legend(self) -> str:
        """One line naming the colours and scales (what the CLI prints and the static page shows)."""
        limbs = (
            f"limbs: amber = largest share of the strain energy ({self.weak_link}), grey = none (intensity by share); "
            "arrows: red = tension, blue = compression"
            if self.color_by == "energy"
            else "limbs: red = tension, blue = compression, grey = unloaded (intensity by |f|)"
        )
        parts = [
            limbs,
            f"force arrows {1000 * self.force_scale:.4g} mm/N",
            f"moment arrow (double head) {1000 * self.moment_scale:.4g} mm/(N m)",
        ]
        if self.deflection_scale > 0:
            parts.append(f"ghost platform: deflection x {self.deflection_scale:.4g}")
        return "; ".join(parts)


@dataclass(frozen=True)
class Scales:
    """The scales of one drawing.

    Attributes:
        force: arrow length per newton [m/N].
        moment: arrow length per newton-metre [m/(N m)].
        deflection: magnification of the ghost's displacement (0: no ghost).
        color_reference: |f| [N] drawn with the full tension or compression colour.

    """

    force: float
    moment: float
    deflection: float
    color_reference: float


def scales(cfg: Configuration, result: StiffnessResult, options: SceneOptions) -> Scales:
    """The scales for one load case under ``options`` (see :class:`SceneOptions`)."""
    lengths = [limb.length for limb in result.limbs]
    target = options.target_length if options.target_length is not None else 0.5 * float(np.mean(lengths))
    f_max = max((abs(limb.force) for limb in result.limbs), default=0.0)
    char = cfg.mechanism.characteristic_length
    if options.force_scale is not None:
        force_scale = options.force_scale
    else:
        force_scale = target / f_max if f_max > 0 else 0.0
    moment_scale = options.moment_scale if options.moment_scale is not None else force_scale / char
    if not options.ghost:
        deflection_scale = 0.0
    elif options.deflection_scale is not None:
        deflection_scale = options.deflection_scale
    else:
        dp, dtheta = result.deflection[:3], result.deflection[3:]
        motion = float(np.linalg.norm(dp) + np.linalg.norm(dtheta) * char)
        deflection_scale = 0.3 * char / motion if motion > 0 else 0.0
    return Scales(force_scale, moment_scale, deflection_scale, f_max)


def arrow_styles(cfg: Configuration) -> tuple[ArrowStyle, ArrowStyle]:
    """(force style, moment style), sized on the mechanism's characteristic length [m]."""
    char = cfg.mechanism.characteristic_length
    force = ArrowStyle(shaft_radius=0.05 * char, head_radius=0.11 * char, head_length=0.25 * char, heads=1)
    moment = ArrowStyle(shaft_radius=0.05 * char, head_radius=0.11 * char, head_length=0.2 * char, heads=2)
    return force, moment


def build_scene(
    cfg: Configuration,
    result: StiffnessResult,
    options: SceneOptions | None = None,
    visuals: VisualModel | None = None,
    fixed_scales: Scales | None = None,
    package_dirs: Iterable[str | os.PathLike[str]] = (),
) -> Scene:
    """The scene of ``cfg`` under the analysed load ``result`` (see the module docstring).

    Args:
        cfg: the closed-loop configuration.
        result: ``cfg.analyze(wrench)``.
        options: scales and switches (default :class:`SceneOptions`).
        visuals: the mechanism's visual model (built from the URDF when None;
            pass one to reuse it over many configurations).
        fixed_scales: scales to use instead of choosing them from this load case
            (an animation keeps one set for all its frames).
        package_dirs: folders searched first for the packages of ``package://``
            meshes when ``visuals`` is None (see :class:`VisualModel`).

    """
    options = options or SceneOptions()
    visuals = visuals or VisualModel(cfg.mechanism, package_dirs)
    if len(result.limbs) != len(cfg.limbs):
        raise InvalidInputError(f"the result has {len(result.limbs)} limbs, the configuration {len(cfg.limbs)}")
    chosen = fixed_scales or scales(cfg, result, options)
    force_scale, moment_scale, deflection_scale = chosen.force, chosen.moment, chosen.deflection
    forces = {limb.name: float(limb.force) for limb in result.limbs}
    colors = {name: options.colormap.color(f, chosen.color_reference) for name, f in forces.items()}
    body_colors = colors
    if options.color_by == "energy":
        shares = result.limb_shares()
        largest = max((v for v in shares.values() if v == v), default=float("nan"))
        body_colors = {name: EnergyColormap().color(shares[name], largest) for name in forces}
    objects: list[SceneObject] = []

    placements = visuals.placements(cfg)
    for part in visuals.parts:
        owner = part.owner if part.owner in forces else None
        color = body_colors[owner] if owner is not None else part.color[:3]
        objects.append(SceneObject(f"{ROOT}/model/{part.name}", part.shape, color, part.color[3], placements[part.name], "model", owner))

    force_style, moment_style = arrow_styles(cfg)
    limb_arrows: dict[str, Arrow] = {}
    general = {limb.name: i for i, limb in enumerate(cfg.mechanism.limbs) if limb.general}
    for limb in result.limbs:
        a, b = np.asarray(limb.base_point), np.asarray(limb.platform_point)
        if limb.name in general:  # the force the leg transmits, J_i f_i: along the line that meets its axes, not A B
            transmitted = cfg.limbs[general[limb.name]].wrench_system @ np.asarray(limb.wrench_magnitudes)
            vector = force_scale * transmitted[:3]  # sum_i J_i f_i = W, so these arrows still add up to the load
        else:
            axis = (b - a) / np.linalg.norm(b - a)
            vector = limb.force * force_scale * axis  # the platform's force on the limb at B, f s
        # Tension: tail at B, pointing away from the limb; compression: tip at B, pointing into it.
        start = b if limb.force >= 0 else b - vector
        arrow = Arrow(start.copy(), vector, force_style)
        limb_arrows[limb.name] = arrow
        objects += _arrow_objects(f"{ROOT}/limb_forces/{limb.name}", arrow, colors[limb.name], "limb_force", limb.name, options.keep_empty)

    p = cfg.reference_point
    force, moment = np.asarray(result.wrench[:3], dtype=float), np.asarray(result.wrench[3:], dtype=float)
    # The external force pushes on the platform: tip at the reference point, drawn from outside.
    force_arrow = Arrow(p - force * force_scale, force * force_scale, force_style)
    moment_arrow = Arrow(p.copy(), moment * moment_scale, moment_style)
    objects += _arrow_objects(f"{ROOT}/wrench/force", force_arrow, EXTERNAL_FORCE, "external_force", None, options.keep_empty)
    objects += _arrow_objects(f"{ROOT}/wrench/moment", moment_arrow, EXTERNAL_MOMENT, "external_moment", None, options.keep_empty)

    if deflection_scale > 0 or (options.ghost and options.keep_empty):
        motion = ghost_motion(p, result.deflection, deflection_scale)
        for part in visuals.parts:
            if part.owner == "platform":
                placement = motion @ placements[part.name]
                objects.append(SceneObject(f"{ROOT}/ghost/{part.name}", part.shape, GHOST, options.ghost_opacity, placement, "ghost"))

    return Scene(
        objects=tuple(objects),
        limb_arrows=limb_arrows,
        force_arrow=force_arrow if force_arrow.length > 0 else None,
        moment_arrow=moment_arrow if moment_arrow.length > 0 else None,
        limb_forces=forces,
        force_scale=force_scale,
        moment_scale=moment_scale,
        deflection_scale=deflection_scale,
        color_by=options.color_by,
        weak_link=_weak_link(result) if options.color_by == "energy" else "",
    )


def _weak_link(result: StiffnessResult) -> str:
    """The component holding the largest share of the strain energy, e.g. "leg3 ball_screw 9.1 %" ("" without energy)."""
    rows = result.weakest_links()
    if not rows or not rows[0].share == rows[0].share:
        return "no energy stored"
    top = rows[0]
    return f"{top.limb} {top.component} {100 * top.share:.3g} %".replace("  ", " ")


def joint_points(cfg: Configuration) -> Matrix:
    """Every limb's two joint centres and the platform reference point (n x 3, base frame [m]): what the camera frames."""
    limbs = cfg.limbs
    return np.array([lk.base_point for lk in limbs] + [lk.platform_point for lk in limbs] + [cfg.reference_point])


def placement(obj: SceneObject) -> Matrix:
    """The 4x4 transform Meshcat is given for ``obj``: its own, with a mesh's scale applied per axis of the mesh frame."""
    if obj.shape.kind != "mesh":
        return obj.transform
    transform = obj.transform.copy()
    transform[:3, :3] = transform[:3, :3] * [obj.shape.size]
    return transform


def ghost_motion(reference_point: NDArray[np.float64], deflection: NDArray[np.float64], factor: float) -> Matrix:
    """4x4 rigid motion of the platform by the deflection D = (dp [m]; dtheta [rad]) times ``factor``.

    A point x moves to p + R(factor dtheta) (x - p) + factor dp, p the reference point.
    """
    p = np.asarray(reference_point, dtype=float)
    rotation = rotation_vector_to_matrix(factor * np.asarray(deflection[3:], dtype=float))
    out = np.eye(4)
    out[:3, :3] = rotation
    out[:3, 3] = p - rotation @ p + factor * np.asarray(deflection[:3], dtype=float)
    return out


def _arrow_objects(path: str, arrow: Arrow, color: RGB, kind: str, limb: str | None, keep_empty: bool) -> list[SceneObject]:
    if arrow.length == 0 and not keep_empty:
        return []
    shapes = {"cylinder": UNIT_CYLINDER, "cone": UNIT_CONE}
    return [
        SceneObject(f"{path}/{name}", shapes[primitive], color, 1.0, transform, kind, limb) for name, primitive, transform in arrow.parts()
    ]
