"""Tag bookkeeping over the OpenSees domain: one builder per model, fresh tags for every object."""

from __future__ import annotations

from types import ModuleType

import numpy as np
from numpy.typing import ArrayLike


class DomainBuilder:
    """Creates nodes, transformations, materials and sections with consecutive tags.

    OpenSees keeps one global domain per process; the builder wipes it first, so a
    model never inherits objects of the previous one.

    Attributes:
        ops: the ``openseespy.opensees`` module.
        node_count, element_count: objects created so far.

    """

    def __init__(self, ops: ModuleType) -> None:
        self.ops = ops
        ops.wipe()
        ops.model("basic", "-ndm", 3, "-ndf", 6)
        self.node_count = 0
        self.element_count = 0
        self._transforms = 0
        self._materials = 0
        self._sections = 0

    def node(self, xyz: ArrayLike) -> int:
        """A 6-DOF node at ``xyz`` [m]; returns its tag."""
        self.node_count += 1
        self.ops.node(self.node_count, *(float(v) for v in np.asarray(xyz, dtype=float)))
        return self.node_count

    def element_tag(self) -> int:
        """A fresh element tag."""
        self.element_count += 1
        return self.element_count

    def linear_transform(self, vecxz: ArrayLike) -> int:
        """A ``Linear`` geometric transformation with local x-z plane through ``vecxz``; returns its tag."""
        self._transforms += 1
        self.ops.geomTransf("Linear", self._transforms, *(float(v) for v in np.asarray(vecxz, dtype=float)))
        return self._transforms

    def elastic_material(self, modulus: float) -> int:
        """A uniaxial ``Elastic`` material of ``modulus`` [Pa, or N/m for a spring]; returns its tag."""
        self._materials += 1
        self.ops.uniaxialMaterial("Elastic", self._materials, float(modulus))
        return self._materials

    def plate_section(self, young: float, poisson: float, thickness: float) -> int:
        """An ``ElasticMembranePlateSection`` [Pa, -, m]; returns its tag."""
        self._sections += 1
        self.ops.section("ElasticMembranePlateSection", self._sections, float(young), float(poisson), float(thickness), 0.0)
        return self._sections
