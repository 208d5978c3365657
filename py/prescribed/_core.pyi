"""Type stub of the compiled extension ``prescribed._core`` (src/python/).

Hand-written; ``make stubcheck`` (mypy.stubtest) checks it against the
built module. Vector inputs are arrays of integers or floats (any width,
any strides) or sequences of numbers; outputs (``out``, ``tau_out``, ``applied_out``) must be
writeable, C-contiguous float64 arrays of the right length.
"""

import os
from collections.abc import Callable, Mapping, Sequence
from typing import Any, Literal, Protocol, TypeAlias, TypedDict, final

from typing_extensions import disjoint_base

import numpy as np
import numpy.typing as npt

_F64Array: TypeAlias = npt.NDArray[np.float64]
_Vector: TypeAlias = npt.NDArray[np.floating[Any]] | npt.NDArray[np.integer[Any]] | Sequence[float]
_Matrix: TypeAlias = npt.NDArray[np.floating[Any]] | npt.NDArray[np.integer[Any]] | Sequence[Sequence[float]]
_Path: TypeAlias = str | os.PathLike[str]
_Triple: TypeAlias = tuple[_F64Array, _F64Array, _F64Array]

class _GainCondition(TypedDict):
    lhs: float
    rhs: float
    holds: bool
    message: str

__version__: str
#: The controller table whose envelope group (delta_l, delta_u, mu, psi0, psi_inf) is an experiment's
#: prescribed performance psi(t), by which every run is judged whatever its controller ("pp_itsmc": Table I).
ENVELOPE_TABLE: str
#: A widened envelope counts as back at psi below this widening, W <= WIDEN_RETURNED psi_inf (1e-3):
#: pp_itsmc_robust's return threshold, and the threshold of the true error's return (online `t_outside`).
WIDEN_RETURNED: float
#: The MuJoCo releases whose struct layout is compiled in (vendored headers), e.g. ("4.0.0", ..., "4.2.0"):
#: the in-step path runs natively on these; on any other the commands run the Python-driven loop.
MUJOCO_LAYOUTS: tuple[str, ...]

__all__ = [
    "__version__",
    "ENVELOPE_TABLE",
    "WIDEN_RETURNED",
    "MUJOCO_LAYOUTS",
    "PrescribedError",
    "ParameterError",
    "InputError",
    "EnvelopeExitError",
    "TimeOrderError",
    "TrajectoryError",
    "ConfigError",
    "Arm",
    "Controller",
    "controller_names",
    "controller_summaries",
    "controller_state_names",
    "controller_declared",
    "Itsmc",
    "PpItsmc",
    "PpItsmcRobust",
    "locate_key",
    "IkTrajectory",
    "Reference",
    "PlantEffects",
    "ExperimentConfig",
    "ClosedLoop",
    "InStepDriver",
    "instep_check_version",
    "instep_verify_layout",
    "instep_callback_address",
    "instep_layout",
    "instep_install",
    "instep_uninstall",
    "instep_installed",
    "instep_refused_calls",
    "instep_uninitialised_calls",
    "instep_initial_userdata",
    "instep_metrics",
    "instep_signal_names",
    "locate_key",
]

class PrescribedError(ValueError):
    """Base of every prescribed error (a ValueError)."""

class ParameterError(PrescribedError):
    """An invalid parameter, refused when the object is built."""

class InputError(PrescribedError):
    """A bad array or value passed to a call (shape, dtype, NaN, ...)."""

class EnvelopeExitError(PrescribedError):
    """A tracking error reached the edge of psi(t)."""

    joint: int
    """1-based joint index."""
    t: float
    e: float
    psi: float
    v: float

class TimeOrderError(PrescribedError):
    """A controller was called at a time not after its previous call."""

class TrajectoryError(PrescribedError):
    """An unreachable or singular point of a reference trajectory."""

class ConfigError(PrescribedError):
    """A configuration or model file that cannot be read."""

@final
class Arm:
    """A serial arm of revolute joints: the controllers' nominal model."""

    @staticmethod
    def default() -> Arm:
        """The built-in nominal arm, read from its MJCF (models/arm3dof) by `from_mjcf`."""
    @staticmethod
    def from_mjcf(
        source: _Path | Any,
        *,
        joints: Sequence[str] | None = None,
        end_effector: str | None = None,
        armature: bool = True,
        damping: bool = False,
        frictionloss: bool = False,
    ) -> Arm:
        """The nominal model of the serial arm in an MJCF file or a `mujoco.MjModel`.

        Rules in `prescribed.nominal`: hinges on the chain from the world to the
        end effector (a site or a body; default the site `end_effector`), other
        joints locked at qpos0 and lumped into their link, armature on M's
        diagonal when `armature`. Joint limits are plant effects and stay out
        of the nominal model; so are the file's joint damping and friction
        loss unless `damping` / `frictionloss` (then RNEA adds
        `d qd + f sign(qd)`).
        """
    @staticmethod
    def from_links(
        links: Sequence[Mapping[str, Any]],
        end_effector: _Vector,
        gravity: _Vector | None = None,
        name: str = "",
    ) -> Arm:
        """An arm from its links (dicts with the keys of a TOML `[[links]]` table)."""
    @staticmethod
    def from_toml(path: _Path) -> Arm:
        """An arm described in a TOML file."""
    @staticmethod
    def from_toml_str(text: str) -> Arm:
        """An arm described in TOML text."""
    def to_toml(self) -> str:
        """The description as TOML text."""
    def __reduce__(self) -> tuple[Callable[[str], Arm], tuple[str]]:
        """Pickling (deepcopy, processes, Dask): rebuilt from its TOML, exactly."""
    def scaled(self, scale: float) -> Arm:
        """The same arm with every link's mass and inertia times `scale`."""
    @property
    def dof(self) -> int:
        """Number of joints."""
    @property
    def link_names(self) -> list[str]:
        """Link names."""
    def mass_matrix(self, q: _Vector) -> _F64Array:
        """M(q), (n, n)."""
    def bias(self, q: _Vector, qd: _Vector) -> _F64Array:
        """C(q, qd) qd + g(q), (n,)."""
    def coriolis(self, q: _Vector, qd: _Vector) -> _F64Array:
        """C(q, qd) qd, (n,)."""
    def gravity(self, q: _Vector) -> _F64Array:
        """g(q), (n,)."""
    def inverse_dynamics(self, q: _Vector, qd: _Vector, qdd: _Vector) -> _F64Array:
        """M(q) qdd + C(q, qd) qd + g(q), (n,)."""
    def end_effector(self, q: _Vector) -> _F64Array:
        """End-effector position, (3,), metres."""
    def end_effector_many(self, qs: _Matrix) -> _F64Array:
        """End-effector positions, (N, n) -> (N, 3)."""
    def jacobian(self, q: _Vector) -> _F64Array:
        """Position Jacobian of the end effector, (3, n)."""
    def jdot_qdot(self, q: _Vector, qd: _Vector) -> _F64Array:
        """J'(q, qd) qd, (3,)."""

class _PythonController(Protocol):
    """A controller written in Python: any object with these two methods
    (optionally ``state()``/``set_state(array)`` and ``signals()``, a dict of
    n-vectors). It runs in the Python-driven loop only."""

    def torque(
        self, t: float, q: _F64Array, qd: _F64Array, q_ref: _F64Array, qd_ref: _F64Array, qdd_ref: _F64Array
    ) -> _Vector: ...
    def reset(self) -> None: ...

@disjoint_base
class Controller:
    """Any registered controller on a nominal arm, by name (`controller_names()`)."""

    def __new__(cls, name: str, arm: Arm, **kwargs: Any) -> Controller:
        """Controller `name` on the nominal `arm`; keywords are the keys of its
        TOML table and override its defaults."""
    @staticmethod
    def from_toml(name: str, path: _Path, arm: Arm | None = None) -> Controller:
        """Controller `name` from its `[name]` table of a TOML file (or the
        file's top-level keys)."""
    def torque(
        self, t: float, q: _Vector, qd: _Vector, q_ref: _Vector, qd_ref: _Vector, qdd_ref: _Vector
    ) -> _F64Array:
        """One control step: the torque at time `t`, (n,)."""
    def torque_into(
        self,
        t: float,
        q: _Vector,
        qd: _Vector,
        q_ref: _Vector,
        qd_ref: _Vector,
        qdd_ref: _Vector,
        out: _F64Array,
    ) -> None:
        """One control step written into `out` (e.g. MuJoCo's `d.ctrl`)."""
    def reset(self) -> None:
        """Back to the initial state."""
    def state(self) -> _F64Array:
        """The internal state as a flat array."""
    def set_state(self, state: _Vector) -> None:
        """Restores a state returned by `state()`."""
    def signals(self) -> dict[str, _F64Array]:
        """The latest internal signals, a dict of (n,) arrays; before the first call
        (and after reset) the initial state (PP-ITSMC: psi = psi0, phi = phi0, alpha
        from phi0 by eq. 23; s, pi1, v, xi = 0)."""
    def state_names(self) -> list[tuple[str, str]]:
        """(name, unit) of each value of `state()`: has_prev, t_prev, then each
        declared field per joint (`phi_2`: phi of joint 2)."""
    @property
    def signal_names(self) -> list[str]:
        """Flat signal names (CSV column names)."""
    def params(self) -> dict[str, Any]:
        """The parameters, as a dict of the TOML keys."""
    def params_toml(self) -> str:
        """The parameters as TOML text."""
    @property
    def dof(self) -> int:
        """Number of joints."""
    @property
    def kind(self) -> str:
        """The registered name: `itsmc`, `pp_itsmc`, ..."""

@final
class Itsmc(Controller):
    """The ITSMC baseline (eq. 5, 9): `Controller("itsmc", arm, **kw)`."""

    def __new__(  # type: ignore[misc]
        cls,
        arm: Arm,
        *,
        kp: float = ...,
        ki1: float = ...,
        ki2: float = ...,
        w: float = ...,
        delta: float = ...,
        gamma: float = ...,
    ) -> Itsmc:
        """ITSMC on the nominal `arm`; keywords override Table I."""
    @staticmethod
    def from_toml(path: _Path, arm: Arm | None = None) -> Itsmc:  # type: ignore[override]
        """From the `[itsmc]` table of a TOML file (or its top-level keys)."""

@final
class PpItsmc(Controller):
    """PP-ITSMC with the adaptive super-twisting reaching law (eq. 20-24)."""

    def __new__(  # type: ignore[misc]
        cls,
        arm: Arm,
        *,
        kp: float = ...,
        ki1: float = ...,
        ki2: float = ...,
        w: float = ...,
        delta_l: float = ...,
        delta_u: float = ...,
        mu: float = ...,
        psi0: _Vector = ...,
        psi_inf: _Vector = ...,
        eta: float = ...,
        delta_s: float = ...,
        alpha10: float = ...,
        alpha20: float = ...,
        alpha30: float = ...,
        alpha40: float = ...,
        phi0: _Vector = ...,
        reaching_discretisation: Literal["explicit", "implicit"] = ...,
    ) -> PpItsmc:
        """PP-ITSMC on the nominal `arm`; keywords override Table I."""
    @staticmethod
    def from_toml(path: _Path, arm: Arm | None = None) -> PpItsmc:  # type: ignore[override]
        """From the `[pp_itsmc]` table of a TOML file (or its top-level keys)."""
    def gain_condition(self) -> _GainCondition:
        """The super-twisting gain condition: lhs, rhs, holds, message."""
    def psi(self, times: _Vector) -> _F64Array:
        """psi_i(t) for every time in `times`, (N, n) (eq. 13)."""
    def sampled_data(self, dt: float, delay: int = 0) -> dict[str, Any]:
        """The phi at which the sampled super-twisting loop (period dt, delay
        in control periods) loses stability: phi_critical, x_critical,
        phi_critical_no_delay, dt, delay, message."""
    def surface_loop(self, dt: float, plant_gain: float, delay: int = 0) -> dict[str, Any]:
        """The linear sampled surface loop on a plant of gain plant_gain (model
        inertia / plant inertia) with a delay of `delay` control periods
        (predicted if the controller predicts it): stable_phi (intervals),
        phi_range, holds, spectral_radius_phi0, continuous_gain_limit_phi0,
        plant_gain, delay, predicted, message."""
    def surface_loop_matrix(self, dt: float, plant_gain: float, delay: int, phi: float) -> _F64Array:
        """The matrix of one control period of that loop at adaptive gain
        phi, (m, m) with m = 3 delay + 4: state [p_k .. p_{k-d}, v_k ..
        v_{k-d}, zeta_k, a_{k-1} .. a_{k-d}, abar_k]."""
    def noise_check(self, sigma_q: float, sigma_qd: float, z: float = 1.0) -> dict[str, Any]:
        """sigma_s per joint for these sensor figures, delta_s, the noise on q
        or q' alone at which z sigma_s reaches it, reached, message."""
    def feasibility(
        self,
        reference: IkTrajectory | Reference,
        q0: _Vector,
        qd0: _Vector,
        torque_limit: float,
        horizon: float = 0.5,
        dt: float = 1e-4,
    ) -> dict[str, Any]:
        """Whether the envelope can be met under |tau| <= torque_limit from
        (q0, qd0): feasible, reference_peak, reference_peak_t,
        reference_exceeds, initial_exit, torque_limit, message."""

@final
class PpItsmcRobust(Controller):
    """PP-ITSMC with the robust fixes (docs/pp_itsmc_robust.md)."""

    def __new__(  # type: ignore[misc]
        cls,
        arm: Arm,
        *,
        kp: float = ...,
        ki1: float = ...,
        ki2: float = ...,
        w: float = ...,
        delta_l: float = ...,
        delta_u: float = ...,
        mu: float = ...,
        psi0: _Vector = ...,
        psi_inf: _Vector = ...,
        eta: float = ...,
        delta_s: float = ...,
        alpha10: float = ...,
        alpha20: float = ...,
        alpha30: float = ...,
        alpha40: float = ...,
        phi0: _Vector = ...,
        reaching_discretisation: Literal["explicit", "implicit"] = ...,
        leakage: float = ...,
        phi_cap: float = ...,
        cap_delay: int = ...,
        plant_gain_min: float = ...,
        design_period: float = ...,
        dead_band_z: float = ...,
        sensor_sigma_q: float = ...,
        sensor_sigma_qd: float = ...,
        anti_windup: bool = ...,
        torque_limit: float | None = ...,
        zero_initial_surface: bool = ...,
        surface_offset_decay: float = ...,
        widen_recovery: float = ...,
        compensator_delay: int = ...,
        delay_prediction: int = ...,
        prediction_bandwidth: float = ...,
    ) -> PpItsmcRobust:
        """Robust PP-ITSMC on the nominal `arm`; keywords: PpItsmc's and the fixes'."""
    @staticmethod
    def from_toml(path: _Path, arm: Arm | None = None) -> PpItsmcRobust:  # type: ignore[override]
        """From the `[pp_itsmc_robust]` table of a TOML file (or its top-level keys)."""
    def gain_condition(self) -> _GainCondition:
        """The paper's super-twisting gain condition: lhs, rhs, holds, message."""
    @property
    def dead_band(self) -> _F64Array:
        """The dead band delta_s of each joint (fix 2)."""
    @property
    def phi_low(self) -> _F64Array:
        """phi's lower bound per joint (fix 1c): phi0, raised to the floor of
        plant_gain_min."""
    def widening(self) -> list[dict[str, Any]]:
        """Per joint: peak, last_saturated, last_widened (s or None), returned,
        return_bound (the stated return time, s after last_saturated)."""
    def sampled_data(self, dt: float, delay: int = 0) -> dict[str, Any]:
        """The phi at which the sampled super-twisting loop (period dt, delay
        in control periods) loses stability: phi_critical, x_critical,
        phi_critical_no_delay, dt, delay, message."""
    def surface_loop(self, dt: float, plant_gain: float, delay: int = 0) -> dict[str, Any]:
        """The linear sampled surface loop on a plant of gain plant_gain (model
        inertia / plant inertia) with a delay of `delay` control periods
        (predicted if the controller predicts it): stable_phi (intervals),
        phi_range, holds, spectral_radius_phi0, continuous_gain_limit_phi0,
        plant_gain, delay, predicted, message."""
    def surface_loop_matrix(self, dt: float, plant_gain: float, delay: int, phi: float) -> _F64Array:
        """The matrix of one control period of that loop at adaptive gain
        phi, (m, m) with m = 3 delay + 4: state [p_k .. p_{k-d}, v_k ..
        v_{k-d}, zeta_k, a_{k-1} .. a_{k-d}, abar_k]."""
    def noise_check(self, sigma_q: float, sigma_qd: float, z: float = 1.0) -> dict[str, Any]:
        """sigma_s per joint for these sensor figures, delta_s, the noise on q
        or q' alone at which z sigma_s reaches it, reached, message."""
    def feasibility(
        self,
        reference: IkTrajectory | Reference,
        q0: _Vector,
        qd0: _Vector,
        torque_limit: float,
        horizon: float = 0.5,
        dt: float = 1e-4,
    ) -> dict[str, Any]:
        """Whether the envelope can be met under |tau| <= torque_limit from
        (q0, qd0): feasible, reference_peak, reference_peak_t,
        reference_exceeds, initial_exit, torque_limit, message."""

def controller_names() -> list[str]:
    """Names of the registered controllers, in registration order."""

def controller_summaries() -> list[tuple[str, str]]:
    """(name, one-line summary) of every registered controller."""

def controller_state_names(name: str, n: int) -> list[tuple[str, str]]:
    """(name, unit) of each value of controller `name`'s flat state for `n`
    joints (as `Controller.state_names()`)."""

class _Declared(TypedDict):
    tuning: list[tuple[str, Literal["bandwidth", "robustness"], float]]
    ablations: list[tuple[str, str, str]]
    told: list[str]

def controller_declared(name: str) -> _Declared:
    """What controller `name` declares for generic code: its tuning rule's
    scales (key, "bandwidth" | "robustness", power), its named ablations
    (name, TOML keys, doc) and the keys of its table a [design] tells."""

@final
class IkTrajectory:
    """Joint-space reference from the Cartesian path of eq. 27."""

    def __new__(
        cls,
        arm: Arm,
        *,
        x0: float = ...,
        vx: float = ...,
        y0: float = ...,
        ay: float = ...,
        wy: float = ...,
        z0: float = ...,
        az: float = ...,
        wz: float = ...,
    ) -> IkTrajectory:
        """The paper's path through the elbow arm's IK; keywords override eq. 27.
        Raises TrajectoryError if its start is out of reach or singular (the
        smallest singular value of J below 1 % of the reach l2 + l3); later
        points raise it when evaluated."""
    def tabulated(self, dt: float, steps: int) -> IkTrajectory:
        """The same trajectory tabulated on the grid t_0 = 0, t_{k+1} = t_k + dt
        (MuJoCo's accumulated d.time), steps + 1 times; bit-identical values."""
    @property
    def is_tabulated(self) -> bool:
        """Whether this trajectory is tabulated."""
    @property
    def dof(self) -> int:
        """Number of joints."""
    def reference(self, t: float) -> _Triple:
        """(q_d, q_d', q_d'') at time `t`, each (n,)."""
    def sample(self, times: _Vector) -> _Triple:
        """(q_d, q_d', q_d'') at every time of `times`, each (N, n)."""
    def cartesian(self, times: _Vector) -> _F64Array:
        """Desired end-effector positions p(t), (N, 3)."""

@final
class Reference:
    """A joint-space reference of any kind, built by one static method per kind."""

    @staticmethod
    def waypoints(times: _Vector, points: npt.ArrayLike) -> Reference:
        """Minimum-jerk segments through joint waypoints `points` (m, n) at
        `times` (m,), at rest at each; held before the first and after the last."""
    @staticmethod
    def sines(
        offset: _Vector,
        amplitude: Sequence[Sequence[float]],
        omega: Sequence[Sequence[float]],
        phase: Sequence[Sequence[float]] | None = None,
    ) -> Reference:
        """Sums of sines per joint: offset_i + sum_k a_ik sin(w_ik t + phi_ik)."""
    @staticmethod
    def cartesian(
        arm: Arm,
        duration: float,
        *,
        path: dict[str, Any],
        q_init: _Vector,
        posture: _Vector = ...,
        posture_gain: float = ...,
        step: float = ...,
        min_singular_value: float = ...,
        relative_to_start: bool = ...,
    ) -> Reference:
        """A Cartesian path (dict with `kind` = "paper", "waypoints" or "sines")
        through the resolved-rate IK with a null-space posture task, on `arm`,
        over [0, duration]; raises TrajectoryError where it is unreachable or singular."""
    @staticmethod
    def paper(
        arm: Arm,
        *,
        x0: float = ...,
        vx: float = ...,
        y0: float = ...,
        ay: float = ...,
        wy: float = ...,
        z0: float = ...,
        az: float = ...,
        wz: float = ...,
    ) -> Reference:
        """The path of eq. 27 through the elbow arm's analytic IK (TrajectoryError
        where it is out of reach or singular, as for IkTrajectory)."""
    @staticmethod
    def samples(dt: float, q: npt.ArrayLike, qd: npt.ArrayLike, qdd: npt.ArrayLike) -> Reference:
        """The user's (N + 1, n) samples at t_k = k dt; quintic Hermite in between."""
    @staticmethod
    def from_callable(function: Callable[[float], tuple[Any, Any, Any]], dof: int) -> Reference:
        """`function(t) -> (q_d, q_d', q_d'')`, for the Python-driven loop only."""
    def tabulated(self, dt: float, steps: int) -> Reference:
        """The same reference tabulated on MuJoCo's time grid; bit-identical values."""
    @property
    def is_tabulated(self) -> bool:
        """Whether this reference is tabulated."""
    @property
    def kind(self) -> str:
        """waypoints, sines, cartesian, paper, samples or callable."""
    @property
    def dof(self) -> int:
        """Number of joints."""
    def reference(self, t: float) -> _Triple:
        """(q_d, q_d', q_d'') at time `t`, each (n,)."""
    def sample(self, times: _Vector) -> _Triple:
        """(q_d, q_d', q_d'') at every time of `times`, each (N, n)."""
    def cartesian_path(self, times: _Vector, arm: Arm | None = None) -> _F64Array:
        """Desired end-effector positions (N, 3): the path, or fk(q_d(t)) on `arm`."""

@final
class PlantEffects:
    """The paper's friction and disturbance injected into the plant."""

    def __new__(
        cls,
        dof: int | None = None,
        *,
        friction: bool = ...,
        disturbance: bool = ...,
        friction_scale: float = ...,
        disturbance_scale: float = ...,
        frequency_scale: float = ...,
        friction_model: dict[str, Any] = ...,
        disturbance_model: dict[str, Any] = ...,
    ) -> PlantEffects:
        """`dof` joints (default 3); keywords: the `[plant]` TOML keys."""
    def tabulated(self, dt: float, steps: int) -> PlantEffects:
        """The same effects with the disturbance's time part tabulated on the
        grid t_0 = 0, t_{k+1} = t_k + dt (shared, bit-identical values)."""
    @property
    def is_tabulated(self) -> bool:
        """Whether the disturbance's time part is tabulated."""
    @property
    def dof(self) -> int:
        """Number of joints."""
    def applied(self, t: float, q: _Vector, qd: _Vector) -> _F64Array:
        """The applied generalised force -(f_r(qd) + tau_d(t, q)), (n,)."""
    def applied_into(self, t: float, q: _Vector, qd: _Vector, out: _F64Array) -> None:
        """The applied force written into `out` (e.g. `d.qfrc_applied`)."""
    def friction(self, qd: _Vector) -> _F64Array:
        """The friction torque f_r(qd), (n,)."""
    def disturbance(self, t: float, q: _Vector) -> _F64Array:
        """The disturbance tau_d(t, q), (n,)."""
    def to_toml(self) -> str:
        """The configuration as TOML text."""

@final
class ExperimentConfig:
    """A validated experiment configuration (`configs/paper.toml`)."""

    @staticmethod
    def default(dof: int = 3) -> ExperimentConfig:
        """The paper's set-up (Table I, eq. 27, section V)."""
    @staticmethod
    def from_toml(path: _Path, dof: int = 3) -> ExperimentConfig:
        """Reads and validates a TOML file."""
    @staticmethod
    def from_toml_str(text: str, dof: int = 3) -> ExperimentConfig:
        """Parses and validates TOML text."""
    def to_toml(self, resolved: bool = False, dof: int = 3) -> str:
        """The configuration as TOML (with `resolved`, every default spelled out)."""
    @property
    def steps(self) -> int:
        """Number of control steps, round(duration / dt)."""
    def itsmc(self, arm: Arm) -> Itsmc:
        """The ITSMC of this configuration on `arm`."""
    def pp_itsmc(self, arm: Arm) -> PpItsmc:
        """The PP-ITSMC of this configuration on `arm`."""
    def envelope(self, arm: Arm) -> PpItsmc:
        """The experiment's prescribed performance psi(t) on `arm`: the controller of its `ENVELOPE_TABLE`
        (its `psi`, `margins`), by which every run is judged whatever its controller."""
    def controller(self, name: str, arm: Arm) -> Controller:
        """Registered controller `name` of this configuration (its table or its defaults) on `arm`,
        told what `[design]` states."""
    def told_params(self, name: str, dof: int = 3) -> dict[str, Any]:
        """The parameters controller `name` is built with: its table (or defaults), told `[design]`."""
    def loop_options(self) -> dict[str, Any]:
        """`[loop]` as `ClosedLoop` keywords; refused while `torque_limit = "model"` is unresolved."""
    @property
    def needs_model_limits(self) -> bool:
        """Whether `[loop]` or `[design]` says `torque_limit = "model"`."""
    @property
    def design_is_loop(self) -> bool:
        """Whether the controllers are told the true loop (`design = "loop"`)."""
    def with_model_limits(self, limits: Sequence[float]) -> ExperimentConfig:
        """The same configuration with `torque_limit = "model"` replaced by the plant file's limits."""
    @property
    def controller_names(self) -> list[str]:
        """The paper's pair, then every other controller table the file gives."""
    def plant_effects(self, dof: int = 3) -> PlantEffects:
        """The plant effects of this configuration."""
    def trajectory(self, arm: Arm) -> IkTrajectory:
        """The reference trajectory of this configuration on `arm`."""
    def reference(self, arm: Arm) -> Reference:
        """The `[reference]` of this configuration on `arm` (default: eq. 27)."""
    @property
    def reference_kind(self) -> str:
        """The `kind` of the `[reference]` table."""
    def with_duration(self, duration: float, dof: int = 3) -> ExperimentConfig:
        """The same configuration with run.duration = `duration`, validated."""

@final
class ClosedLoop:
    """One simulation's control loop: controller + reference + plant effects."""

    def __new__(
        cls,
        controller: Controller | _PythonController,
        reference: IkTrajectory | Reference,
        effects: PlantEffects,
        *,
        dt: float | None = ...,
        noise_q: float = ...,
        noise_qd: float = ...,
        delay_steps: int = ...,
        torque_limit: float | Sequence[float] | None = ...,
        control_period: int = ...,
        seed: int = ...,
        encoder_counts: int | Sequence[int] | None = ...,
        qd_estimator: str = ...,
        qd_filter_hz: float = ...,
        levant_lipschitz: float = ...,
        levant_lambda0: float = ...,
        levant_lambda1: float = ...,
        torque_rate_limit: float | None = ...,
        actuator_lag: float = ...,
        noise_cutoff_hz: float = ...,
    ) -> ClosedLoop:
        """The controller is copied in with its current state. Keywords: the
        loop's sensing/actuation (noise std on q and q', delay in steps,
        torque limit, control period in steps with zero-order hold, noise seed,
        the actuator lag's time constant in s, the noise's low-pass cut-off in
        Hz). `dt`: the simulation step, which the actuator lag and coloured
        noise need (refused without it)."""
    def step(self, t: float, q: _Vector, qd: _Vector, tau_out: _F64Array, applied_out: _F64Array) -> None:
        """One step at `t`: torque into `tau_out`, -(f_r + tau_d) into `applied_out`."""
    def bind(self, data: Any) -> None:
        """Binds the loop to `data` (as many joints): `step_bound()` reads
        data.time, data.qpos, data.qvel and writes data.ctrl and
        data.qfrc_applied in place. Keeps `data` alive until unbind(). Like
        numpy views of `data`: not while another thread steps it."""
    def unbind(self) -> None:
        """Forgets the bound MjData."""
    @property
    def is_bound(self) -> bool:
        """Whether an MjData is bound."""
    def step_bound(self) -> None:
        """step(data.time, data.qpos, data.qvel, data.ctrl, data.qfrc_applied)
        on the bound MjData, bit for bit."""
    def reference(self) -> _Triple:
        """The reference of the latest step: (q_d, q_d', q_d'')."""
    def signals(self) -> dict[str, _F64Array]:
        """The latest controller signals."""
    @property
    def signal_names(self) -> list[str]:
        """Flat signal names."""
    def signals_flat(self) -> _F64Array:
        """The latest signals as a flat array, in `signal_names` order."""
    def state(self) -> _F64Array:
        """The loop's flat state: the controller's, then step index, last time,
        delay history and held torque, then the sensing state (estimator, rate
        limit, actuator lag, coloured noise: each only when on)."""
    def set_state(self, state: _Vector) -> None:
        """Restores a state returned by `state()`."""
    def reset(self) -> None:
        """Back to the initial state (controller reset, no history)."""
    @property
    def delay_steps(self) -> int:
        """Measurement delay in steps."""
    @property
    def dt(self) -> float | None:
        """The simulation step the loop was built for (`dt=`), or None."""
    def sensor_figures(self, dt: float) -> dict[str, _F64Array]:
        """sigma_q, sigma_qd per joint of what the controller sees, for simulation step dt."""
    def config_toml(self) -> str:
        """The sensing/actuation configuration as TOML text."""
    @property
    def kind(self) -> str:
        """`itsmc` or `pp_itsmc`."""
    @property
    def dof(self) -> int:
        """Number of joints."""

# In-step controller (src/python/instep.rs), wrapped by prescribed.instep.

def instep_check_version(running: int) -> None:
    """Raises ConfigError unless a struct layout for MuJoCo `running` (`mj_version()`) is compiled in."""

def instep_verify_layout(model: Any, data: Any) -> None:
    """Checks the running release's compiled layout against a `mujoco.MjModel`
    and an `MjData` of it (sizes, integrator, timestep, time, the buffers
    numpy views); raises ConfigError saying what differs."""

@final
class InStepDriver:
    """The in-step controller's work for one MjData, called from Python
    before each `mj_step` (the fallback without a compiled layout)."""

    def __new__(cls, model: Any, data: Any) -> InStepDriver: ...
    def control(self) -> None:
        """One control call on the data's current state."""
    @property
    def model(self) -> Any:
        """The model driven."""
    @property
    def data(self) -> Any:
        """The data driven."""

def instep_callback_address() -> int:
    """Address of the C control callback, for a ctypes function pointer."""

def instep_layout(n: int, max_delay: int = 0) -> dict[str, Any]:
    """The userdata layout for `n` joints: total, magic, blocks, header."""

def instep_install(
    loops: list[ClosedLoop],
    envelopes: list[PpItsmc],
    transient: float,
    signals: bool = True,
    native: bool = True,
) -> int:
    """Installs `loops` (one slot each); `signals`: log the controller's
    signals into userdata at every step; `native`: for the callback (raises
    ConfigError without a compiled layout), else for InStepDriver only.
    Raises if one is installed already."""

def instep_uninstall() -> bool:
    """Withdraws the configuration; False if none was installed."""

def instep_installed() -> bool:
    """Whether a configuration is installed."""

def instep_refused_calls() -> int:
    """Callback calls refused since the last install."""

def instep_uninitialised_calls() -> int:
    """Callback calls on uninitialised userdata since the last install."""

def instep_initial_userdata(slots: Sequence[int]) -> _F64Array:
    """Initial userdata rows, (len(slots), total)."""

def instep_metrics(userdata: _Matrix, n: int) -> dict[str, _F64Array]:
    """Finished online metrics of userdata rows: (nsim, n) arrays plus `samples`."""

def instep_signal_names(cl: ClosedLoop) -> list[str]:
    """The signal names of a loop's userdata signal block."""

# TOML key positions (src/python/toml_keys.rs), for the sweep file's errors.

def locate_key(text: str, key: str) -> int | None:
    """1-based line where the TOML `text` sets the dotted `key` (`a.b[1]`); None if unset."""
