//! The `mjcb_control` callback and its process-wide configuration.
//!
//! [`install`] publishes a [`Registry`] (the configured closed loops, one
//! per "slot") under a new generation number; [`control_callback`] reads
//! only that number on its hot path and keeps, per thread, its own clones of
//! the closed loops it has run. A simulation's controller state lives in its
//! `userdata`, restored before and saved after each step, so simulations
//! never share mutable state and threads take no lock.
//!
//! A model or data the registry was not configured for (too small
//! `nuserdata`, another joint count, RK4, userdata without the magic number)
//! is left untouched and counted in [`refused_calls`]; the Python side checks
//! that count after every run and raises.

use std::cell::RefCell;
use std::ffi::c_void;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use super::layout::{self, Table};
use super::online::{self, MetricSettings};
use super::userdata::{slot, status, Layout, MAGIC};
use crate::closed_loop::ClosedLoop;
use crate::control::Controller;
use crate::error::Error;
use crate::performance::{PerformanceFunction, PsiValue};

/// One configured closed loop and the envelope its metrics are taken against.
#[derive(Debug, Clone)]
pub struct Slot {
    /// The loop (its controller's current state is the initial state).
    pub closed_loop: ClosedLoop,
    /// psi per joint for the envelope margin.
    pub psi: Vec<PerformanceFunction>,
    /// Settling band per joint (psi_inf).
    pub band: Vec<f64>,
}

/// Everything the callback runs.
#[derive(Debug)]
pub struct Registry {
    /// Joints.
    pub n: usize,
    /// Userdata layout.
    pub layout: Layout,
    /// The configured loops.
    pub slots: Vec<Slot>,
    /// Whether each step writes the controller's signals into userdata
    /// (logging); the state, torque and metrics are written regardless.
    pub signals: bool,
    /// Metric settings.
    pub settings: MetricSettings,
    /// The running MuJoCo's struct offsets, for [`control_callback`]; `None`
    /// when the Python-driven loop calls [`step_arrays`] instead (a release
    /// without a compiled table): the callback then refuses every call.
    pub table: Option<&'static Table>,
}

/// What one control call reads and writes, wherever it was found: through a
/// release's offsets (the callback) or numpy's views ([`step_arrays`]).
#[derive(Debug, Clone, Copy)]
pub struct StepIo {
    /// Model nq, nv, nu, nuserdata.
    pub nq: i64,
    /// nv.
    pub nv: i64,
    /// nu.
    pub nu: i64,
    /// nuserdata.
    pub nuserdata: i64,
    /// opt.integrator, and that release's mjINT_RK4.
    pub integrator: i32,
    /// mjINT_RK4.
    pub rk4: i32,
    /// d->time.
    pub time: f64,
    /// d->qpos (nq).
    pub qpos: *const f64,
    /// d->qvel (nv).
    pub qvel: *const f64,
    /// d->ctrl (nu).
    pub ctrl: *mut f64,
    /// d->qfrc_applied (nv).
    pub qfrc_applied: *mut f64,
    /// d->userdata (nuserdata).
    pub userdata: *mut f64,
}

static GENERATION: AtomicU64 = AtomicU64::new(0);
static NEXT_GENERATION: AtomicU64 = AtomicU64::new(1);
static REFUSED: AtomicU64 = AtomicU64::new(0);
static UNINITIALISED: AtomicU64 = AtomicU64::new(0);
static REGISTRY: Mutex<Option<Arc<Registry>>> = Mutex::new(None);

/// Publishes `registry`; refuses if one is installed already.
pub fn install(registry: Registry) -> Result<u64, String> {
    let mut guard = REGISTRY
        .lock()
        .map_err(|_| "registry lock poisoned".to_string())?;
    if guard.is_some() {
        return Err(
            "the in-step controller is already installed: uninstall it first \
                    (mjcb_control is process-wide)"
                .into(),
        );
    }
    if registry.slots.is_empty() {
        return Err("no closed loops to install".into());
    }
    let gen = NEXT_GENERATION.fetch_add(1, Ordering::Relaxed);
    *guard = Some(Arc::new(registry));
    REFUSED.store(0, Ordering::Relaxed);
    UNINITIALISED.store(0, Ordering::Relaxed);
    GENERATION.store(gen, Ordering::Release);
    Ok(gen)
}

/// Withdraws the registry; `false` if none was installed.
pub fn uninstall() -> bool {
    let mut guard = REGISTRY.lock().unwrap_or_else(|e| e.into_inner());
    GENERATION.store(0, Ordering::Release);
    guard.take().is_some()
}

/// The installed registry, if any.
pub fn installed() -> Option<Arc<Registry>> {
    REGISTRY.lock().ok().and_then(|g| g.clone())
}

/// Callback calls refused since the last install: a model it was not
/// configured for (joints, nuserdata, RK4), or no configuration installed.
pub fn refused_calls() -> u64 {
    REFUSED.load(Ordering::Relaxed)
}

/// Callback calls on a data whose userdata was not initialised (no magic
/// number or a slot out of range): a simulation never set up, or one that
/// MuJoCo reset.
pub fn uninitialised_calls() -> u64 {
    UNINITIALISED.load(Ordering::Relaxed)
}

/// How one call went.
enum Call {
    Done,
    Refused,
    Uninitialised,
}

/// A thread's clone of one slot's loop and the flat state it holds.
#[derive(Clone)]
struct HeldLoop {
    closed_loop: ClosedLoop,
    /// The loop's state as `state_into` writes it, or empty when unknown:
    /// a userdata state equal to it bit for bit needs no restore.
    held: Vec<f64>,
    /// `closed_loop.state_len()`, fixed at construction (asked once).
    state_len: usize,
}

/// The bits of `x`, for a comparison bit for bit in one `memcmp`.
fn bits(x: &[f64]) -> &[u64] {
    // SAFETY: f64 and u64 have the same size and alignment, and every bit
    // pattern is a valid u64.
    unsafe { std::slice::from_raw_parts(x.as_ptr().cast::<u64>(), x.len()) }
}

impl HeldLoop {
    /// The thread's loop of `slot`, cloned from its configuration on first use.
    fn of<'a>(held: &'a mut Option<HeldLoop>, slot: &Slot) -> &'a mut HeldLoop {
        held.get_or_insert_with(|| HeldLoop {
            closed_loop: slot.closed_loop.clone(),
            held: Vec::new(),
            state_len: slot.closed_loop.state_len(),
        })
    }

    /// Makes the loop hold `state`; skips the (validating) restore when it
    /// already does, which is every step of a simulation stepped in a row.
    fn restore(&mut self, state: &[f64]) -> crate::error::Result<()> {
        if bits(&self.held) == bits(state) {
            return Ok(());
        }
        self.held.clear();
        self.closed_loop.set_state(state)?;
        self.held.extend_from_slice(state);
        Ok(())
    }
}

struct Cache {
    generation: u64,
    #[cfg(feature = "instep-floor")]
    floor: Option<super::floor::Floor>,
    registry: Option<Arc<Registry>>,
    loops: Vec<Option<HeldLoop>>,
    tau: Vec<f64>,
    applied: Vec<f64>,
    q: Vec<f64>,
    qd: Vec<f64>,
    e: Vec<f64>,
    psi: Vec<PsiValue>,
    widen: Vec<f64>,
}

thread_local! {
    static CACHE: RefCell<Cache> = const { RefCell::new(Cache {
        generation: 0,
        #[cfg(feature = "instep-floor")]
        floor: None,
        registry: None,
        loops: Vec::new(),
        tau: Vec::new(),
        applied: Vec::new(),
        q: Vec::new(),
        qd: Vec::new(),
        e: Vec::new(),
        psi: Vec::new(),
        widen: Vec::new(),
    }) };
}

/// The C-ABI control callback (`mjfGeneric`): `void cb(const mjModel*, mjData*)`.
///
/// # Safety
/// Called by MuJoCo with live model and data pointers of the release of the
/// installed registry's table (the installer picks it from `mj_version()`).
pub unsafe extern "C" fn control_callback(m: *const c_void, d: *mut c_void) {
    if m.is_null() || d.is_null() {
        REFUSED.fetch_add(1, Ordering::Relaxed);
        return;
    }
    // SAFETY: forwarded from the caller's contract.
    unsafe {
        call(|reg| {
            let t = reg.table?;
            let mv = layout::model_view(t, m as *const u8);
            let dv = layout::data_view(t, d as *mut u8);
            Some(StepIo {
                nq: mv.nq,
                nv: mv.nv,
                nu: mv.nu,
                nuserdata: mv.nuserdata,
                integrator: mv.integrator,
                rk4: t.int_rk4,
                time: *dv.time,
                qpos: dv.qpos,
                qvel: dv.qvel,
                ctrl: dv.ctrl,
                qfrc_applied: dv.qfrc_applied,
                userdata: dv.userdata,
            })
        })
    }
}

/// The callback's work on buffers the caller located (the Python-driven
/// loop of a MuJoCo release without a compiled table: numpy's views of one
/// `MjData`, then `mj_step` without a callback). The same code, counters and
/// userdata as [`control_callback`], so the results are the same bit for bit.
///
/// # Safety
/// The pointers must be valid for the lengths `io` gives (qpos nq, qvel and
/// qfrc_applied nv, ctrl nu, userdata nuserdata), with nothing else reading
/// or writing them during the call.
pub unsafe fn step_arrays(io: StepIo) {
    // SAFETY: forwarded from the caller's contract.
    unsafe { call(|_| Some(io)) }
}

/// One call with the installed registry: `io_of` locates the buffers
/// (`None`: refused).
unsafe fn call(io_of: impl FnOnce(&Registry) -> Option<StepIo>) {
    let gen = GENERATION.load(Ordering::Acquire);
    if gen == 0 {
        REFUSED.fetch_add(1, Ordering::Relaxed);
        return;
    }
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        CACHE.with(|cell| {
            let mut cache = cell.borrow_mut();
            if cache.generation != gen {
                refill(&mut cache, gen);
            }
            let io = match cache.registry.as_deref() {
                Some(reg) => io_of(reg),
                None => None,
            };
            match io {
                // SAFETY: forwarded from the callers' contracts.
                Some(io) => unsafe { step_one(&mut cache, &io) },
                None => Call::Refused,
            }
        })
    }));
    match outcome {
        Ok(Call::Done) => {}
        Ok(Call::Uninitialised) => {
            UNINITIALISED.fetch_add(1, Ordering::Relaxed);
        }
        Ok(Call::Refused) | Err(_) => {
            REFUSED.fetch_add(1, Ordering::Relaxed);
        }
    }
}

fn refill(cache: &mut Cache, gen: u64) {
    let reg = installed();
    let n = reg.as_ref().map_or(0, |r| r.n);
    cache.loops = reg
        .as_ref()
        .map_or_else(Vec::new, |r| vec![None; r.slots.len()]);
    cache.registry = reg;
    cache.generation = gen;
    #[cfg(feature = "instep-floor")]
    {
        cache.floor = super::floor::Floor::installed();
    }
    cache.tau = vec![0.0; n];
    cache.applied = vec![0.0; n];
    cache.q = vec![0.0; n];
    cache.qd = vec![0.0; n];
    cache.e = vec![0.0; n];
    cache.widen = vec![0.0; n];
    cache.psi = vec![
        PsiValue {
            psi: 1.0,
            dpsi: 0.0,
            ddpsi: 0.0
        };
        n
    ];
}

/// One control step of one simulation.
unsafe fn step_one(cache: &mut Cache, io: &StepIo) -> Call {
    // Borrow, never clone, the registry here: an Arc clone per call would
    // bounce its reference count between the batch's threads.
    #[cfg(feature = "instep-floor")]
    let floor = cache.floor;
    let Cache {
        registry,
        loops,
        tau,
        applied,
        q,
        qd,
        e,
        psi,
        widen,
        ..
    } = cache;
    let Some(reg) = registry.as_deref() else {
        return Call::Refused;
    };
    let n = reg.n;
    let lay = reg.layout;
    if io.nq != n as i64
        || io.nv != n as i64
        || io.nu != n as i64
        || io.nuserdata < lay.total as i64
        || io.integrator == io.rk4
    {
        return Call::Refused;
    }
    let ud = std::slice::from_raw_parts_mut(io.userdata, io.nuserdata as usize);
    if ud[slot::MAGIC] != MAGIC {
        return Call::Uninitialised;
    }
    let k = ud[slot::SLOT];
    if !(k >= 0.0 && (k as usize) < reg.slots.len() && k.fract() == 0.0) {
        return Call::Uninitialised;
    }
    let k = k as usize;
    let ctrl = std::slice::from_raw_parts_mut(io.ctrl, n);
    let applied_out = std::slice::from_raw_parts_mut(io.qfrc_applied, n);
    if ud[slot::STATUS] != status::RUNNING {
        ctrl.fill(0.0);
        applied_out.fill(0.0);
        return Call::Done;
    }
    let t = io.time;
    let calls = ud[slot::CALLS];
    let repeat = calls > 0.0 && t == ud[slot::T_LAST];
    if calls > 0.0 && t < ud[slot::T_LAST] {
        ud[slot::STATUS] = status::TIME_BACKWARDS;
        ud[slot::EXIT_T] = t;
        ctrl.fill(0.0);
        applied_out.fill(0.0);
        return Call::Done;
    }
    #[cfg(feature = "instep-floor")]
    if let Some(mode) = floor.filter(|f| f.is_layer()) {
        let lp = &mut HeldLoop::of(&mut loops[k], &reg.slots[k]).closed_loop;
        q.copy_from_slice(std::slice::from_raw_parts(io.qpos, n));
        qd.copy_from_slice(std::slice::from_raw_parts(io.qvel, n));
        if mode.step(lp, t, q, qd, tau, applied) {
            ctrl.copy_from_slice(tau);
            applied_out.copy_from_slice(applied);
        } else {
            ud[slot::STATUS] = status::ERROR;
        }
        ud[slot::CALLS] = calls + 1.0;
        ud[slot::T_LAST] = t;
        return Call::Done;
    }
    let held = HeldLoop::of(&mut loops[k], &reg.slots[k]);
    let s_len = held.state_len;
    if s_len > lay.state_len {
        ud[slot::STATUS] = status::ERROR;
        ud[slot::EXIT_T] = t;
        return Call::Done;
    }
    // The state before this call: the saved previous one on a repeat at the
    // same t. Only the running loop's state is copied (the block is sized
    // for the largest registered controller; the rest is never read).
    let from = if repeat { lay.previous } else { lay.state };
    if !repeat {
        ud.copy_within(lay.state..lay.state + s_len, lay.previous);
    }
    if held.restore(&ud[from..from + s_len]).is_err() {
        ud[slot::STATUS] = status::ERROR;
        ud[slot::EXIT_T] = t;
        return Call::Done;
    }
    // Whatever happens next changes the loop's state or fails: known again
    // only once written below.
    held.held.clear();
    let loop_ = &mut held.closed_loop;
    q.copy_from_slice(std::slice::from_raw_parts(io.qpos, n));
    qd.copy_from_slice(std::slice::from_raw_parts(io.qvel, n));
    match loop_.step(t, q, qd, tau, applied) {
        Ok(()) => {
            ctrl.copy_from_slice(tau);
            applied_out.copy_from_slice(applied);
            loop_.state_into(&mut ud[lay.state..lay.state + s_len]);
            held.held
                .extend_from_slice(&ud[lay.state..lay.state + s_len]);
            if reg.signals {
                let c = loop_.controller();
                let g = c.signal_blocks().len() * n;
                c.signals_into(&mut ud[lay.signals..lay.signals + g]);
            }
            ud[lay.tau..lay.tau + n].copy_from_slice(tau);
            #[cfg(feature = "instep-floor")]
            if !repeat && floor == Some(super::floor::Floor::State) {
                ud[slot::CALLS] = calls + 1.0;
                ud[slot::T_LAST] = t;
                return Call::Done;
            }
            if !repeat {
                let slot_cfg = &reg.slots[k];
                let (q_ref, _, _) = loop_.reference();
                // Every joint's psi of one envelope shares mu: one exp per step
                // (eval_decay is eval, bit for bit).
                let decay = PerformanceFunction::decay(slot_cfg.psi[0].mu(), t);
                for i in 0..n {
                    e[i] = q[i] - q_ref[i];
                    psi[i] = slot_cfg.psi[i].eval_decay(decay);
                }
                // The widened envelope the controller states at this call
                // (none: W = 0), judged on the true error.
                if !loop_.controller().widening_into(widen) {
                    widen.fill(0.0);
                }
                online::record(
                    &mut ud[lay.metrics..lay.total],
                    &reg.settings,
                    t,
                    e,
                    psi,
                    &slot_cfg.band,
                    widen,
                    tau,
                );
                ud[slot::CALLS] = calls + 1.0;
            }
            ud[slot::T_LAST] = t;
        }
        Err(Error::EnvelopeExit {
            joint,
            t: te,
            e,
            psi,
            v,
            ..
        }) => {
            ud[slot::STATUS] = status::ENVELOPE_EXIT;
            ud[slot::EXIT_T] = te;
            ud[slot::EXIT_JOINT] = joint as f64;
            ud[slot::EXIT_E] = e;
            ud[slot::EXIT_PSI] = psi;
            ud[slot::EXIT_V] = v;
            ctrl.fill(0.0);
            applied_out.fill(0.0);
        }
        Err(_) => {
            ud[slot::STATUS] = status::ERROR;
            ud[slot::EXIT_T] = t;
            ctrl.fill(0.0);
            applied_out.fill(0.0);
        }
    }
    Call::Done
}

/// The initial userdata row of a simulation running slot `k`.
pub fn initial_userdata(reg: &Registry, k: usize) -> Result<Vec<f64>, String> {
    let lay = reg.layout;
    let slot_cfg = reg
        .slots
        .get(k)
        .ok_or_else(|| format!("slot {k} out of range (0..{})", reg.slots.len()))?;
    let mut row = vec![0.0; lay.total];
    row[slot::MAGIC] = MAGIC;
    row[slot::SLOT] = k as f64;
    let mut c = slot_cfg.closed_loop.clone();
    c.reset();
    let s = c.state();
    if s.len() > lay.state_len {
        return Err(format!(
            "slot {k}: loop state of {} values does not fit the layout's {}",
            s.len(),
            lay.state_len
        ));
    }
    row[lay.state..lay.state + s.len()].copy_from_slice(&s);
    row[lay.previous..lay.previous + s.len()].copy_from_slice(&s);
    // The signals before the first step: the controller's initial state,
    // as `signals()` shows it.
    let g = c.controller().signal_names().len();
    if g > lay.signals_len {
        return Err(format!(
            "slot {k}: {g} signals do not fit the layout's {}",
            lay.signals_len
        ));
    }
    c.controller()
        .signals_into(&mut row[lay.signals..lay.signals + g]);
    Ok(row)
}
