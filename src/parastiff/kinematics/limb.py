"""A limb of a loaded mechanism: its joints, their roles, its type and its elastic data."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import LimbTypeError
from ..stiffness.compliance import RodElasticity, rod_of
from ..stiffness.legs import LegModel
from .joints import JointGroup

SUPPORTED_TYPES = ("US", "UPS", "SS", "SPS")
"""The ideal limb types: a universal or spherical base joint, an optional actuated
prismatic joint, and a spherical platform joint (closure or in the tree), whose axes
meet: two-force members. Any other serial chain of revolute and prismatic joints is
a general leg (:attr:`Limb.general`), named by its joint groups ("2R-P-S", "3R-P-3R")."""


@dataclass(frozen=True)
class Limb:
    """One limb, from the base to the platform.

    Attributes:
        name: limb name from the model.
        type: "US", "UPS", "SS" or "SPS", inferred from the joints.
        groups: the limb's joints from base to tip, grouped into U, S and P joints.
        closure_index: index of its loop closure among the mechanism's closures, or
            None for the limb that carries the platform in the tree.
        end_frame_id: Pinocchio frame at the platform joint centre on the limb's last
            link (the closure point, or the platform reference for the carrier).
        base_point: A, the base joint centre in the base frame [m] (fixed).
        platform_point_local: B in the platform reference frame [m].
        home_length: |B - A| in the model's zero configuration [m].
        leg: the leg's components in series, base end first (a uniform rod, a
            direct stiffness, or segments, springs and joint compliances).
        fixed_closure: whether its closure is a weld (``fixed``): its platform S
            joint is then in the tree, like the carrier's.
        base_cone, platform_cone: the joints' angular ranges [rad], or None.
        actuator: Pinocchio index of the actuated joint (:func:`actuated_joint`), or None.
        actuator_stiffness: a revolute actuator's stiffness [N m/rad], or None.
        damping: the leg's axial viscous damping [N s/m] along its actuator, or None (undamped).
        rod_start_frame_id: for a leg driven by a revolute, the Pinocchio frame at the
            centre of the joint before its platform joint: its rod runs from there to B.

    """

    name: str
    type: str
    groups: tuple[JointGroup, ...]
    closure_index: int | None
    end_frame_id: int
    base_point: NDArray[np.float64]
    platform_point_local: NDArray[np.float64]
    home_length: float
    leg: LegModel
    fixed_closure: bool = False
    base_cone: float | None = None
    platform_cone: float | None = None
    actuator: int | None = None
    actuator_stiffness: float | None = None
    rod_start_frame_id: int | None = None
    damping: float | None = None

    @property
    def general(self) -> bool:
        """Whether the limb is a general serial leg (not US, UPS, SS or SPS): its wrench system comes from its joint twists alone."""
        return self.type not in SUPPORTED_TYPES

    @property
    def flexure(self) -> bool:
        """Whether a joint of the limb has rotational stiffness (the limb then carries moments)."""
        return self.leg.has_flexure

    @property
    def rod(self) -> RodElasticity | None:
        """The elastic data of a leg that is one segment spanning the whole leg (the paper's rod), else None."""
        return rod_of(self.leg)

    @property
    def joint_ids(self) -> tuple[int, ...]:
        """Pinocchio joint indices of the limb's tree joints, base to tip."""
        return tuple(j for g in self.groups for j in g.joint_ids)

    @property
    def actuated_joint_id(self) -> int | None:
        """The actuated joint (:func:`actuated_joint`), or None for a limb without one."""
        return self.actuator

    @property
    def revolute_actuator(self) -> bool:
        """Whether the actuated joint is a revolute (a crank) rather than a slide."""
        return any(j.joint_id == self.actuator and j.kind == "R" for g in self.groups for j in g.joints)

    @property
    def actuated(self) -> bool:
        """Whether the limb has an actuated joint."""
        return self.actuated_joint_id is not None

    @property
    def carries_platform(self) -> bool:
        """Whether the platform hangs from this limb in the URDF tree."""
        return self.closure_index is None

    @property
    def spherical_closure(self) -> bool:
        """Whether a spherical loop closure ends the limb (its platform S joint is the closure)."""
        return self.closure_index is not None and not self.fixed_closure

    @property
    def tip_in_tree(self) -> bool:
        """Whether the limb's platform S joint is in the tree (the carrier, or a limb welded to the platform)."""
        return not self.spherical_closure


def infer_limb_type(name: str, groups: list[JointGroup], closed_by_sphere: bool) -> str:
    """Name the limb type from its joint groups, or raise :class:`LimbTypeError`.

    US, UPS, SS and SPS (ideal joints) are named by their letters; any other chain is a
    general leg named by its groups joined with "-" ("2R-P-S": two revolutes whose axes
    miss each other, a slide, a spherical closure). A leg takes at most one prismatic
    joint, its actuator.

    Args:
        name: limb name for the message.
        groups: the limb's tree joints, grouped, base to tip.
        closed_by_sphere: whether a spherical loop closure ends the limb.

    """
    letters = [g.kind for g in groups] + (["S"] if closed_by_sphere else [])
    found = "".join(letters) if all(len(k) == 1 for k in letters) else "-".join(letters)
    if found in SUPPORTED_TYPES:
        return found
    slides = [j.name[:40] for g in groups for j in g.joints if j.kind == "P"]
    if len(slides) > 1:
        raise LimbTypeError(
            f"limb {name[:40]}: its joints form {'-'.join(letters)} with {len(slides)} prismatic joints ({', '.join(slides[:4])}); "
            "a leg takes one prismatic joint, its actuator"
        )
    return "-".join(letters)


def actuated_joint(name: str, groups: list[JointGroup], named: str | None, general: bool) -> int | None:
    """The Pinocchio index of a limb's actuated joint.

    The joint ``named`` in the model; else its one prismatic joint; else, for a general leg
    whose first joint is a lone revolute (a crank), that revolute; else None.

    Raises:
        LimbTypeError: ``named`` is not one of the limb's revolute or prismatic joints.

    """
    joints = [j for g in groups for j in g.joints]
    if named is not None:
        for joint in joints:
            if joint.name == named:
                return joint.joint_id
        listed = ", ".join(j.name[:40] for j in joints[:8]) + (f", ... ({len(joints)} joints)" if len(joints) > 8 else "")
        raise LimbTypeError(f"limb {name[:40]}: actuated = {named[:40]!r} is not one of its joints ({listed})")
    for group in groups:
        if group.kind == "P":
            return group.joint_ids[0]
    if general and groups[0].kind == "R":
        return groups[0].joint_ids[0]
    return None
