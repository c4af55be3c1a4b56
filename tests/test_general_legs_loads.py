"""Offset Cardans and cranks under load: the exact equilibrium with the actuators locked, and K_T there.

The oracles are the test's own: every leg's joint lines from Pinocchio at the commanded q,
its own forward kinematics of the chain (rotations about those lines, a slide along its
axis), its own statics (the ball force of a locked slide from the inverse of the chain's
3 x 3 Jacobian; a crank's torque balance against its servo), and Newton's method on a Jacobian of central
differences for the platform's equilibrium. parastiff solves the same physics with its
closed forms, an energy formulation at the ball and Newton with its analytic K_T.
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import parastiff

THIRD = Path(__file__).parent / "data" / "third_party"
ROTARY = THIRD / "rotary_drone_sdf" / "models" / "rotary_stewart" / "model.sdf"

DEFLECTION_RELATIVE = 1e-8
"""|D - D_oracle| / |D| for offset Cardans: both sides solve their equilibrium to ~1e-12 of the
load; through K_T^-1 (condition number 550 here) that leaves ~1e-11 of D; measured 5.3e-12."""

CRANK_DEFLECTION_RELATIVE = 1e-7
"""The same for cranks: soft servos (50 N m/rad) behind stiff rods (1e8 N/m) give K a condition
number of 1.9e4 and a rounding floor of ~1e-9 N on the rods' forces; measured 2.0e-9."""

NONLINEAR_RELATIVE = 1e-4
"""|D - D_oracle| / |D_oracle - D_lin|: against the nonlinear part of the response, 1.3e-4 to
7.7e-2 of D under these loads (the linearity error), so the gaps above are at most ~1e-6 of
it; measured 9.7e-9 to 7.9e-8."""

TANGENT_RELATIVE = 1e-5
"""|K_T - dr/dx| / |K_T| with the oracle's residual differenced centrally (step 1e-6 m, rad):
truncation ~1e-12, rounding of the residual (~1e-9 N of forces of ~1e3 N) over 2e-6: ~1e-6."""


def load_quietly(path: Path | str) -> parastiff.Mechanism:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return parastiff.load(path)


def rotate(axis: np.ndarray, angle: float, v: np.ndarray) -> np.ndarray:
    return pin.exp3(axis * angle) @ v


def joint_lines(model: pin.Model, q: np.ndarray, ids: tuple[int, ...]) -> tuple[np.ndarray, np.ndarray]:
    """Unit axes and origins (k x 3) of 1-DOF joints at q, base frame."""
    data = model.createData()
    pin.forwardKinematics(model, data, q)
    directions, origins = [], []
    for j in ids:
        short = model.joints[j].shortname()
        local = np.asarray(model.joints[j].extract().axis) if "Unaligned" in short else np.eye(3)["XYZ".index(short[-1])]
        directions.append(data.oMi[j].rotation @ local)
        origins.append(data.oMi[j].translation.copy())
    return np.array(directions), np.array(origins)


def least_squares_point(directions: np.ndarray, points: np.ndarray) -> np.ndarray:
    """The point nearest (least squares) to the lines through ``points`` along unit ``directions`` (k x 3)."""
    projectors = np.eye(3)[None] - directions[:, :, None] * directions[:, None, :]
    return np.linalg.solve(projectors.sum(axis=0), np.einsum("kij,kj->i", projectors, points))


class OffsetOracle:
    """Offset-Cardan legs (R, R, P, then a ball) locked at their commanded slides: the test's own statics."""

    def __init__(self, mech: parastiff.Mechanism, cfg: parastiff.Configuration) -> None:
        q = np.asarray(cfg.q)
        self.legs = []
        for limb, lk, compliance in zip(mech.limbs, cfg.limbs, leg_compliances(cfg), strict=True):
            directions, origins = joint_lines(mech.model, q, limb.joint_ids[:3])
            ball = np.asarray(lk.platform_point)
            sign = 1.0 if directions[2] @ (ball - np.asarray(lk.base_point)) > 0 else -1.0
            self.legs.append((directions, origins, ball, 1.0 / compliance, sign))
        self.rotation, self.position = cfg.pose.rotation, np.asarray(cfg.reference_point)
        self.local = [(leg[2] - self.position) @ self.rotation for leg in self.legs]

    @staticmethod
    def chain(leg: tuple, alpha: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The ball's position and the 3 x 3 Jacobian d(ball)/d(alpha) of the chain at joint values ``alpha``."""
        (w1, w2, u), (p1, p2, _), ball, _, _ = leg[0], leg[1], leg[2], leg[3], leg[4]
        inner = p2 + rotate(w2, alpha[1], ball + alpha[2] * u - p2)
        b = p1 + rotate(w1, alpha[0], inner - p1)
        w2_now, p2_now = rotate(w1, alpha[0], w2), p1 + rotate(w1, alpha[0], p2 - p1)
        u_now = rotate(w1, alpha[0], rotate(w2, alpha[1], u))
        return b, np.column_stack([np.cross(w1, b - p1), np.cross(w2_now, b - p2_now), u_now])

    def forces(self, rotation: np.ndarray, position: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Slide forces t (tension positive) [N], ball forces g (n x 3) [N] and balls (n x 3) [m]."""
        tensions, gradients, balls = [], [], []
        for leg, local in zip(self.legs, self.local, strict=True):
            target = position + rotation @ local
            alpha = solve_alpha(leg, target)
            _, jac = self.chain(leg, alpha)
            grad = np.linalg.inv(jac)[2]  # d(slide)/d(ball)
            stiffness, sign = leg[3], leg[4]
            tensions.append(sign * stiffness * alpha[2])
            gradients.append(stiffness * alpha[2] * grad)
            balls.append(target)
        return np.array(tensions), np.array(gradients), np.array(balls)


class CrankOracle:
    """R-S-S legs: a crank on a torsional servo, a rod of axial stiffness E A / l0 between two balls."""

    def __init__(self, mech: parastiff.Mechanism, cfg: parastiff.Configuration, young: float, d: float, servo: float) -> None:
        q = np.asarray(cfg.q)
        self.legs = []
        for limb, lk in zip(mech.limbs, cfg.limbs, strict=True):
            directions, origins = joint_lines(mech.model, q, limb.joint_ids[:4])
            start, ball = least_squares_point(directions[1:], origins[1:]), np.asarray(lk.platform_point)  # the crank's ball
            length = float(np.linalg.norm(ball - start))
            self.legs.append((directions[0], origins[0], start, length, young * math.pi * d**2 / 4 / length))
        self.servo = servo
        self.rotation, self.position = cfg.pose.rotation, np.asarray(cfg.reference_point)
        self.local = [(np.asarray(lk.platform_point) - self.position) @ self.rotation for lk in cfg.limbs]


def leg_compliances(cfg: parastiff.Configuration) -> list[float]:
    """Every leg's slide compliance [m/N] (its components at |A B|: the leg's own data, checked by test_general_legs)."""
    out = np.zeros(len(cfg.limbs))
    for limb_set in cfg.limb_sets:
        out[list(limb_set.indices)] = limb_set.compliances[:, 0, 0]
    return list(out)


def pose_of(x: np.ndarray, rotation: np.ndarray, position: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return pin.exp3(x[3:]) @ rotation, position + x[:3]


def offset_residual(oracle: OffsetOracle, x: np.ndarray, wrench: np.ndarray) -> np.ndarray:
    rotation, position = pose_of(x, oracle.rotation, oracle.position)
    _, g, balls = oracle.forces(rotation, position)
    return np.concatenate([g.sum(axis=0), np.cross(balls - position, g).sum(axis=0)]) - wrench


def crank_residual(oracle: CrankOracle, unknowns: np.ndarray, wrench: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(the platform's and the cranks' residuals [N, N m], the rods' forces [N]) at x = unknowns[:6], cranks turned by unknowns[6:]."""
    rotation, position = pose_of(unknowns[:6], oracle.rotation, oracle.position)
    total, torques, tensions = np.zeros(6), [], []
    for leg, local, angle in zip(oracle.legs, oracle.local, unknowns[6:], strict=True):
        axis, centre, start, rest, k_rod = leg
        s = centre + rotate(axis, angle, start - centre)
        ball = position + rotation @ local
        length = float(np.linalg.norm(ball - s))
        n = (ball - s) / length
        t = k_rod * (length - rest)
        total += np.concatenate([t * n, np.cross(ball - position, t * n)])
        torques.append(oracle.servo * angle - t * n @ np.cross(axis, s - centre))
        tensions.append(t)
    return np.concatenate([total - wrench, torques]), np.array(tensions)


def solve(function, start: np.ndarray, scale: float) -> np.ndarray:  # type: ignore[no-untyped-def]
    """A root of ``function`` near ``start`` by Newton's method on a Jacobian of central differences (step 1e-8).

    The stiff rods behind soft servos make the system ill-conditioned (K spans 2.5 N m/rad to
    5e4 N/m), which MINPACK's forward differences do not resolve; central ones are good to
    ~1e-8, so each step gains eight digits. The residual is checked against 1e-9 of the load
    and rounding: a rod's force is k_r (l - l0) with k_r ~1e8 N/m and l known to ~1e-17 m,
    ~1e-9 N a rod, so 1e-7 N is a floor with a margin.
    """
    floor = 1e-9 * scale + 1e-7
    x = np.array(start, dtype=np.float64)
    polish = 2  # steps taken past the floor: Newton keeps gaining until rounding stops it
    for _ in range(30):
        r = function(x)
        if np.linalg.norm(r) < floor:
            polish -= 1
            if polish < 0:
                break
        jac = np.zeros((r.size, x.size))
        for j in range(x.size):
            step = np.zeros(x.size)
            step[j] = 1e-8
            jac[:, j] = (function(x + step) - function(x - step)) / 2e-8
        x = x - np.linalg.solve(jac, r)
    assert np.linalg.norm(function(x)) < floor
    return x


def assert_tangent_is_the_oracle_derivative(k_t: np.ndarray, residual, h: float = 1e-6) -> None:  # type: ignore[no-untyped-def]
    """K_T against central differences of the oracle's residual at the equilibrium (x = 0 there)."""
    numeric = np.zeros((6, 6))
    for j in range(6):
        step = np.zeros(6)
        step[j] = h
        numeric[:, j] = (residual(step) - residual(-step)) / (2 * h)
    assert np.linalg.norm(k_t - numeric) < TANGENT_RELATIVE * np.linalg.norm(k_t)


@pytest.mark.parametrize("scale", [2e4, 1e5])
def test_offset_cardans_under_load_reach_the_oracle_equilibrium(scale):
    mech = parastiff.load("offset_cardan_hexapod")
    cfg = mech.at(mech.home_pose.as_vector() + [0.01, -0.01, 0.02, 0.03, -0.02, 0.05])
    wrench = scale * np.array([0.2, -0.3, -1.0, 0.05, 0.02, -0.04])
    result = cfg.analyze_loaded(wrench)
    oracle = OffsetOracle(mech, cfg)
    x = solve(lambda x: offset_residual(oracle, x, wrench), np.zeros(6), float(np.linalg.norm(wrench)))
    nonlinear, linear = result.nonlinear_deflection, result.linear_deflection
    assert np.linalg.norm(nonlinear - x) < DEFLECTION_RELATIVE * np.linalg.norm(x)
    assert np.linalg.norm(nonlinear - x) < NONLINEAR_RELATIVE * np.linalg.norm(x - linear)
    assert 1e-4 < result.linearity_error < 1e-1  # a load that shows the nonlinear part
    rotation, position = pose_of(x, oracle.rotation, oracle.position)
    tensions = oracle.forces(rotation, position)[0]
    assert np.abs(result.equilibrium.tensions - tensions).max() < DEFLECTION_RELATIVE * np.abs(tensions).max()
    at_equilibrium = OffsetOracle.__new__(OffsetOracle)
    at_equilibrium.legs, at_equilibrium.local = oracle.legs, oracle.local
    at_equilibrium.rotation, at_equilibrium.position = rotation, position
    assert_tangent_is_the_oracle_derivative(result.tangent_stiffness, lambda d: offset_residual(at_equilibrium, d, wrench))


@pytest.mark.parametrize("scale", [0.1, 0.3])
def test_cranks_under_load_reach_the_oracle_equilibrium(scale):
    """The 6-RSS after ArchiRob's model: servos of 50 N m/rad turn under the rods' pull."""
    mech = load_quietly(ROTARY)
    cfg = mech.at(mech.home_pose.as_vector() + [0.003, 0.002, -0.002, 0.0, -0.02, 0.03])
    wrench = scale * np.array([1.0, -2.0, -10.0, 0.01, 0.005, -0.01])
    result = cfg.analyze_loaded(wrench)
    oracle = CrankOracle(mech, cfg, 2.1e11, 0.008, 50.0)
    start = np.concatenate([result.linear_deflection, np.zeros(6)])  # the linear answer, to start MINPACK near the root
    unknowns = solve(lambda u: crank_residual(oracle, u, wrench)[0], start, float(np.linalg.norm(wrench)))
    x = unknowns[:6]
    nonlinear, linear = result.nonlinear_deflection, result.linear_deflection
    assert np.linalg.norm(nonlinear - x) < CRANK_DEFLECTION_RELATIVE * np.linalg.norm(x)
    assert np.linalg.norm(nonlinear - x) < NONLINEAR_RELATIVE * np.linalg.norm(x - linear)
    assert 1e-3 < result.linearity_error < 1e-1
    tensions = crank_residual(oracle, unknowns, wrench)[1]
    assert np.abs(result.equilibrium.tensions - tensions).max() < CRANK_DEFLECTION_RELATIVE * np.abs(tensions).max()

    def platform_residual(d: np.ndarray) -> np.ndarray:
        """The platform's residual moved by d from the equilibrium, the cranks at their own balance."""
        rotation, position = pose_of(d, *pose_of(x, oracle.rotation, oracle.position))
        moved = pin.log3(rotation @ oracle.rotation.T)
        full = np.concatenate([position - oracle.position, moved])
        cranks = solve(
            lambda c: crank_residual(oracle, np.concatenate([full, c]), wrench)[0][6:], unknowns[6:], float(np.linalg.norm(wrench))
        )
        return crank_residual(oracle, np.concatenate([full, cranks]), wrench)[0][:6]

    assert_tangent_is_the_oracle_derivative(result.tangent_stiffness, platform_residual)


@pytest.mark.parametrize("name", ["offset_cardan_hexapod", "rotary"])
def test_the_tangent_stiffness_tends_to_k_linearly_as_the_load_vanishes(name):
    mech = load_quietly(ROTARY) if name == "rotary" else parastiff.load(name)
    cfg = mech.at(mech.home_pose.as_vector() + [0.003, 0.002, -0.002, 0.0, -0.02, 0.03])
    k = cfg.stiffness_matrix
    unit = np.array([1.0, -2.0, -10.0, 0.01, 0.005, -0.01]) * (1e3 if name != "rotary" else 0.1)
    gaps = [np.linalg.norm(cfg.analyze_loaded(s * unit).tangent_stiffness - k) / np.linalg.norm(k) for s in (0.01, 0.1)]
    assert gaps[0] > 0.0
    assert gaps[1] / gaps[0] == pytest.approx(10.0, rel=1e-2)  # first order in the load: the geometric part


def test_the_commanded_tangent_of_offset_cardans_is_k_plus_the_oracle_geometric_part():
    """K_T at the commanded pose with the linear forces t: K + sum t_i d(rho_i)/dx, rho_i the wrench of a
    unit slide force, by central differences of the oracle's own ball forces with t held."""
    mech = parastiff.load("offset_cardan_hexapod")
    cfg = mech.at(mech.home_pose.as_vector() + [0.01, -0.01, 0.02, 0.03, -0.02, 0.05])
    result = cfg.analyze_loaded(np.array([0.2, -0.3, -1.0, 0.05, 0.02, -0.04]) * 1e4)
    oracle = OffsetOracle(mech, cfg)
    tensions = result.forces_total

    def unit_wrenches(d: np.ndarray) -> np.ndarray:
        rotation, position = pose_of(d, oracle.rotation, oracle.position)
        t, g, balls = oracle.forces(rotation, position)
        # g = k alpha grad(alpha), t = sign k alpha: the unit force's direction is g / t, undefined at t = 0,
        # so the gradient of the slide is taken at a nearby stretched state of the same geometry
        per_force = np.array(
            [leg[4] * np.linalg.inv(OffsetOracle.chain(leg, solve_alpha(leg, b))[1])[2] for leg, b in zip(oracle.legs, balls, strict=True)]
        )
        return np.concatenate([per_force.T @ tensions, np.cross(balls - position, per_force).T @ tensions])

    numeric = np.zeros((6, 6))
    for j in range(6):
        step = np.zeros(6)
        step[j] = 1e-6
        numeric[:, j] = (unit_wrenches(step) - unit_wrenches(-step)) / 2e-6
    geometric = result.tangent_stiffness_commanded - cfg.stiffness_matrix
    assert np.linalg.norm(geometric - numeric) < TANGENT_RELATIVE * np.linalg.norm(geometric)


def solve_alpha(leg: tuple, target: np.ndarray) -> np.ndarray:
    """The chain's joint values (two angles [rad], the slide [m]) that put its ball at ``target``."""
    alpha = np.zeros(3)
    for _ in range(50):
        b, jac = OffsetOracle.chain(leg, alpha)
        step = np.linalg.solve(jac, target - b)
        alpha += step
        if np.abs(step).max() < 1e-15:
            break
    return alpha


def test_general_legs_refuse_gravity_and_other_general_legs_by_name():
    mech = parastiff.load("offset_cardan_hexapod")
    with pytest.raises(parastiff.InvalidInputError, match=r"gravity on general legs \(leg1, leg2, leg3 and 3 more\) is not modelled"):
        mech.home().analyze_loaded([0, 0, -100, 0, 0, 0], gravity=True)
    hadiyd = load_quietly(THIRD / "hadiyd_stewart_sdf" / "stewart_sdf.sdf")
    with pytest.raises(
        parastiff.InvalidInputError,
        match=r"the loaded and nonlinear analyses take legs whose joint axes meet .* limb leg1 is 3R-P-3R: its linear stiffness is",
    ):
        hadiyd.at(hadiyd.home_pose.as_vector() + [0, 0, 0.3, 0, 0, 0]).analyze_loaded([0, 0, -100, 0, 0, 0])


def test_a_load_path_of_cranks_stops_where_a_crank_leaves_its_range():
    mech = load_quietly(ROTARY)
    cfg = mech.home()
    curve = cfg.load_deflection_curve([0, 0, -10.0, 0, 0, 0], np.linspace(0.0, 40.0, 9))
    finite = np.isfinite(curve.nonlinear[:, 2])
    assert finite[0] and finite[1]
    if curve.limit is not None:
        assert curve.limit_kind == "equilibrium" and not finite[-1]
    assert np.all(np.diff(curve.nonlinear[finite, 2]) < 0.0)  # pressed down, further with the load
