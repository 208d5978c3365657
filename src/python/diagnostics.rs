//! Checks a user sees before a run, on `PpItsmc` and `PpItsmcRobust`:
//! the gain condition, the sampled-data stability limit of the
//! super-twisting loop, the noise level that reaches the dead band, and the
//! feasibility of the envelope under a torque limit
//! ([`crate::control::sampled_data`], [`crate::control::feasibility`]).

use numpy::PyArray2;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::arrays::{read_vec, rows_to_py, vec_to_py};
use super::controller::{PyController, PyPpItsmc, PyPpItsmcRobust};
use super::errors::input_error;
use super::errors::{BuildErr, IntoPy};
use super::trajectory::trajectory_arg;
use crate::control::sampled_data as sd;
use crate::control::surface_loop::{continuous_gain_limit, SurfaceLoop};
use crate::control::{feasibility, AnyController, Controller, GainCondition, PpItsmcParams};
use crate::error::rule;
use crate::model::SerialChain;
use crate::performance::PerformanceFunction;

/// The gain condition as a dict: lhs, rhs, holds, message.
fn gain_condition_dict(py: Python<'_>, g: GainCondition) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("lhs", g.lhs)?;
    d.set_item("rhs", g.rhs)?;
    d.set_item("holds", g.holds())?;
    d.set_item("message", g.message())?;
    Ok(d)
}

/// What the checks need from a PP-ITSMC controller.
struct Envelope<'a> {
    paper: PpItsmcParams,
    chain: &'a SerialChain,
    psi: Vec<PerformanceFunction>,
    /// pp_itsmc_robust's delay predictor (periods, low-pass 1/s) and phi cap
    /// (the fraction and the x* it applies to); the paper's controller has none.
    prediction: (usize, f64),
    cap: Option<(f64, f64)>,
}

impl<'a> Envelope<'a> {
    fn of(c: &'a PyController) -> PyResult<Self> {
        let n = c.inner.dof();
        match &c.inner {
            AnyController::PpItsmc(p) => Ok(Envelope {
                paper: p.params().clone(),
                chain: p.model(),
                psi: (0..n).map(|i| *p.performance(i)).collect(),
                prediction: (0, 0.0),
                cap: None,
            }),
            AnyController::PpItsmcRobust(p) => Ok(Envelope {
                paper: p.params().paper(),
                chain: p.model(),
                psi: (0..n).map(|i| *p.performance(i)).collect(),
                prediction: (p.params().delay_prediction, p.params().prediction_bandwidth),
                cap: (p.params().phi_cap > 0.0).then(|| (p.params().phi_cap, p.critical_x())),
            }),
            other => Err(input_error(format!(
                "this check needs a pp_itsmc or pp_itsmc_robust controller, got `{}`",
                other.kind()
            ))),
        }
    }

    fn paper_params(&self) -> PpItsmcParams {
        self.paper.clone()
    }

    fn chain(&self) -> &SerialChain {
        self.chain
    }

    fn psi_functions(&self) -> Vec<PerformanceFunction> {
        self.psi.clone()
    }
}

fn sampled_data<'py>(
    py: Python<'py>,
    c: &Envelope<'_>,
    dt: f64,
    delay: usize,
) -> PyResult<Bound<'py, PyDict>> {
    rule::positive("dt", dt).param_err(py)?;
    let p = c.paper_params();
    let x = sd::critical_x(p.alpha20, p.alpha40, delay);
    let d = PyDict::new(py);
    d.set_item("phi_critical", x / dt)?;
    d.set_item("x_critical", x)?;
    d.set_item(
        "phi_critical_no_delay",
        sd::critical_x_closed_form(p.alpha20, p.alpha40) / dt,
    )?;
    d.set_item("dt", dt)?;
    d.set_item("delay", delay)?;
    d.set_item(
        "message",
        format!(
            "the sampled super-twisting loop (forward Euler, period {dt} s, delay {delay}) loses \
             stability at phi = {:.4} (alpha2 = {:.4}, alpha4 = {:.4}); phi0 = {:?}",
            x / dt,
            p.alpha20 * x / dt,
            p.alpha40 * (x / dt).powi(2),
            p.phi0
        ),
    )?;
    Ok(d)
}

/// The linear sampled surface loop of `c` ([`SurfaceLoop`]) for period
/// `dt`, plant gain `plant_gain` and `delay` periods, predicted if `c`
/// predicts it (whole or not at all).
fn loop_of(
    py: Python<'_>,
    c: &Envelope<'_>,
    dt: f64,
    plant_gain: f64,
    delay: usize,
) -> PyResult<SurfaceLoop> {
    rule::positive("dt", dt).param_err(py)?;
    rule::positive("plant_gain", plant_gain).param_err(py)?;
    rule::finite("plant_gain", plant_gain).param_err(py)?;
    if delay > 1000 {
        return Err(input_error(format!(
            "delay must be <= 1000 control periods, got {delay}"
        )));
    }
    let p = c.paper_params();
    let (told, bandwidth) = c.prediction;
    let predicted = told.min(delay);
    if predicted > 0 && predicted < delay {
        return Err(input_error(format!(
            "the controller predicts {predicted} of the {delay} periods of delay; this check \
             models a delay predicted whole or not at all"
        )));
    }
    Ok(SurfaceLoop {
        kp: p.kp,
        alpha20: p.alpha20,
        alpha40: p.alpha40,
        h: dt,
        plant_gain,
        delay,
        predicted: predicted > 0,
        bandwidth,
    })
}

/// The matrix of one control period of [`loop_of`]'s loop at adaptive gain
/// `phi` ([`SurfaceLoop::matrix`]), row-major.
fn surface_loop_matrix<'py>(
    py: Python<'py>,
    c: &Envelope<'_>,
    dt: f64,
    plant_gain: f64,
    delay: usize,
    phi: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let lp = loop_of(py, c, dt, plant_gain, delay)?;
    rule::positive("phi", phi).param_err(py)?;
    rule::finite("phi", phi).param_err(py)?;
    let m = lp.matrix(phi);
    let n = m.nrows();
    // nalgebra stores columns: the transpose's storage is the rows.
    rows_to_py(py, m.transpose().as_slice().to_vec(), n, n)
}

/// The surface loop with a plant of gain `plant_gain` (fix 6,
/// [`crate::control::surface_loop`]): the stable phi intervals between phi0
/// and the largest phi the controller reaches (its cap, or the fast loop's
/// limit for this delay).
fn surface_loop<'py>(
    py: Python<'py>,
    c: &Envelope<'_>,
    dt: f64,
    plant_gain: f64,
    delay: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let lp = loop_of(py, c, dt, plant_gain, delay)?;
    let predicted = lp.predicted;
    let p = c.paper_params();
    let lo = p.phi0.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = match c.cap {
        Some((frac, x)) => frac * x / dt,
        None => sd::critical_x(p.alpha20, p.alpha40, delay) / dt,
    };
    let hi = hi.max(lo * (1.0 + 1e-9));
    let bands = lp.stable_phi(lo, hi, 200);
    let how = if predicted { " (predicted)" } else { "" };
    let d = PyDict::new(py);
    d.set_item("stable_phi", bands.clone())?;
    d.set_item("phi_range", (lo, hi))?;
    d.set_item("holds", !bands.is_empty())?;
    d.set_item("spectral_radius_phi0", lp.spectral_radius(lo))?;
    d.set_item(
        "continuous_gain_limit_phi0",
        continuous_gain_limit(p.kp, p.alpha20, p.alpha40, lo),
    )?;
    d.set_item("plant_gain", plant_gain)?;
    d.set_item("delay", delay)?;
    d.set_item("predicted", predicted)?;
    let message = if bands.is_empty() {
        format!(
            "no phi in [{lo:.4}, {hi:.4}] keeps the sampled surface loop stable for a plant gain \
             {plant_gain} (model inertia / plant inertia) and a delay of {delay} periods{how}: \
             psi will be lost"
        )
    } else {
        format!(
            "the sampled surface loop is stable for a plant gain {plant_gain} and a delay of \
             {delay} periods{how} at phi in {bands:.4?} (of [{lo:.4}, {hi:.4}])"
        )
    };
    d.set_item("message", message)?;
    Ok(d)
}

fn noise_check<'py>(
    py: Python<'py>,
    c: &Envelope<'_>,
    sigma_q: f64,
    sigma_qd: f64,
    z: f64,
) -> PyResult<Bound<'py, PyDict>> {
    for (name, x) in [("sigma_q", sigma_q), ("sigma_qd", sigma_qd)] {
        rule::non_negative(name, x).param_err(py)?;
        rule::finite(name, x).param_err(py)?;
    }
    rule::positive("z", z).param_err(py)?;
    let p = c.paper_params();
    let r0 = sd::r0(p.delta_l, p.delta_u);
    let sig: Vec<f64> = p
        .psi_inf
        .iter()
        .map(|&pi| sd::sigma_s(p.kp, r0, pi, sigma_q, sigma_qd))
        .collect();
    let (nq, nqd): (Vec<f64>, Vec<f64>) = p
        .psi_inf
        .iter()
        .map(|&pi| sd::dead_band_noise(p.kp, r0, pi, p.delta_s, z))
        .unzip();
    let reached = sig.iter().any(|&s| z * s >= p.delta_s);
    let d = PyDict::new(py);
    d.set_item("sigma_s", vec_to_py(py, &sig))?;
    d.set_item("delta_s", p.delta_s)?;
    d.set_item("noise_q_limit", vec_to_py(py, &nq))?;
    d.set_item("noise_qd_limit", vec_to_py(py, &nqd))?;
    d.set_item("reached", reached)?;
    d.set_item(
        "message",
        format!(
            "sigma_s = {sig:?} per joint ({z} sigma_s {} the dead band delta_s = {}); \
             alone, noise on q reaches it at {nq:?} rad, on q' at {nqd:?} rad/s",
            if reached { "REACHES" } else { "stays below" },
            p.delta_s
        ),
    )?;
    Ok(d)
}

#[allow(clippy::too_many_arguments)]
fn feasibility_dict<'py>(
    py: Python<'py>,
    c: &Envelope<'_>,
    reference: &Bound<'py, PyAny>,
    q0: &Bound<'py, PyAny>,
    qd0: &Bound<'py, PyAny>,
    torque_limit: f64,
    horizon: f64,
    dt: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let (trajectory, _) = trajectory_arg(reference)?;
    let q0 = read_vec("q0", q0)?;
    let qd0 = read_vec("qd0", qd0)?;
    let p = c.paper_params();
    let f = feasibility::check(
        c.chain(),
        trajectory.as_ref(),
        &c.psi_functions(),
        p.delta_l,
        p.delta_u,
        &q0,
        &qd0,
        torque_limit,
        horizon,
        dt,
    )
    .py_err(py)?;
    let d = PyDict::new(py);
    d.set_item("feasible", f.feasible())?;
    d.set_item("reference_peak", vec_to_py(py, &f.reference_peak))?;
    d.set_item("reference_peak_t", vec_to_py(py, &f.reference_peak_t))?;
    d.set_item("reference_exceeds", f.reference_exceeds())?;
    d.set_item("initial_exit", f.initial_exit.map(|(i, t)| (i + 1, t)))?;
    d.set_item("torque_limit", torque_limit)?;
    d.set_item("message", f.message())?;
    Ok(d)
}

macro_rules! diagnostics_methods {
    ($ty:ident) => {
        #[pymethods]
        impl $ty {
            /// The sampled-data stability limit of the super-twisting loop
            /// for control period `dt` (s) and a measurement delay of
            /// `delay` control periods: dict with `phi_critical`,
            /// `x_critical` (= phi* dt), `phi_critical_no_delay` (closed
            /// form), `message`.
            #[pyo3(signature = (dt, delay = 0))]
            fn sampled_data<'py>(
                slf: PyRef<'py, Self>,
                py: Python<'py>,
                dt: f64,
                delay: usize,
            ) -> PyResult<Bound<'py, PyDict>> {
                sampled_data(py, &Envelope::of(slf.as_super())?, dt, delay)
            }

            /// The linear sampled loop of the sliding surface and the
            /// reaching law on a plant whose inertia is the model's over
            /// `plant_gain` (an eigenvalue of M^-1 M^: < 1 on a heavier
            /// plant), period `dt`, a measurement delay of `delay` control
            /// periods (predicted if the controller predicts it, fix 6):
            /// dict with `stable_phi` (intervals of phi between phi0 and the
            /// largest phi the controller reaches), `phi_range`, `holds`,
            /// `spectral_radius_phi0`, `continuous_gain_limit_phi0`, `message`.
            #[pyo3(signature = (dt, plant_gain, delay = 0))]
            fn surface_loop<'py>(
                slf: PyRef<'py, Self>,
                py: Python<'py>,
                dt: f64,
                plant_gain: f64,
                delay: usize,
            ) -> PyResult<Bound<'py, PyDict>> {
                surface_loop(py, &Envelope::of(slf.as_super())?, dt, plant_gain, delay)
            }

            /// The matrix of one control period of that loop at adaptive
            /// gain `phi`, (m, m) with m = 3 delay + 4: state `[p_k ..
            /// p_{k-d}, v_k .. v_{k-d}, zeta_k, a_{k-1} .. a_{k-d}, abar_k]`
            /// (`docs/pp_itsmc_robust.md`, "A heavier plant with a delay").
            #[pyo3(signature = (dt, plant_gain, delay, phi))]
            fn surface_loop_matrix<'py>(
                slf: PyRef<'py, Self>,
                py: Python<'py>,
                dt: f64,
                plant_gain: f64,
                delay: usize,
                phi: f64,
            ) -> PyResult<Bound<'py, PyArray2<f64>>> {
                surface_loop_matrix(
                    py,
                    &Envelope::of(slf.as_super())?,
                    dt,
                    plant_gain,
                    delay,
                    phi,
                )
            }

            /// The noise the sliding variable sees for sensor figures
            /// `sigma_q` (rad), `sigma_qd` (rad/s): dict with `sigma_s`
            /// (per joint), `delta_s`, the noise levels on q or q' alone at
            /// which `z sigma_s` reaches the dead band (`noise_q_limit`,
            /// `noise_qd_limit`), `reached`, `message`.
            #[pyo3(signature = (sigma_q, sigma_qd, z = 1.0))]
            fn noise_check<'py>(
                slf: PyRef<'py, Self>,
                py: Python<'py>,
                sigma_q: f64,
                sigma_qd: f64,
                z: f64,
            ) -> PyResult<Bound<'py, PyDict>> {
                noise_check(py, &Envelope::of(slf.as_super())?, sigma_q, sigma_qd, z)
            }

            /// Whether the envelope can be met under `|tau| <= torque_limit`
            /// from the initial state (q0, qd0) on `reference` (an IkTrajectory or a Reference; nominal
            /// model; two necessary conditions over `horizon` s on a grid of
            /// `dt`): dict with `feasible`, `reference_peak` (per joint),
            /// `reference_peak_t`, `reference_exceeds`, `initial_exit`
            /// ((joint, t) or None), `torque_limit`, `message`.
            #[pyo3(signature = (reference, q0, qd0, torque_limit, horizon = 0.5, dt = 1e-4))]
            #[allow(clippy::too_many_arguments)]
            fn feasibility<'py>(
                slf: PyRef<'py, Self>,
                py: Python<'py>,
                reference: &Bound<'py, PyAny>,
                q0: &Bound<'py, PyAny>,
                qd0: &Bound<'py, PyAny>,
                torque_limit: f64,
                horizon: f64,
                dt: f64,
            ) -> PyResult<Bound<'py, PyDict>> {
                let env = Envelope::of(slf.as_super())?;
                feasibility_dict(py, &env, reference, q0, qd0, torque_limit, horizon, dt)
            }
        }
    };
}

diagnostics_methods!(PyPpItsmc);
diagnostics_methods!(PyPpItsmcRobust);

#[pymethods]
impl PyPpItsmc {
    /// The super-twisting gain condition: dict with lhs, rhs, holds, message.
    fn gain_condition<'py>(slf: PyRef<'py, Self>, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        gain_condition_dict(py, slf.as_super().pp()?.gain_condition())
    }
}

#[pymethods]
impl PyPpItsmcRobust {
    /// The paper's super-twisting gain condition: dict with lhs, rhs, holds, message.
    fn gain_condition<'py>(slf: PyRef<'py, Self>, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let g = Envelope::of(slf.as_super())?
            .paper_params()
            .gain_condition();
        gain_condition_dict(py, g)
    }
}
