//! The fixed-step co-simulation master: load the system file, instantiate the
//! FMUs, apply the start values, initialise, and step.
//!
//! ## Ordering (Gauss-Seidel by default)
//! Components are stepped in the order the .ssd lists them (the generated one
//! lists the controller first). Before a component steps from t to t + h, each
//! of its inputs is set from the current value of the output driving it, so
//! with the order controller, plant one communication step is:
//!
//! 1. plant.xi(t) -> controller.xi;
//! 2. controller.doStep(t, h): it samples xi(t), integrates its observer and
//!    reference over the step and sets tau_thr, tau_q;
//! 3. controller.tau_thr, tau_q -> plant inputs;
//! 4. plant.doStep(t, h) with those forces held over [t, t + h].
//!
//! The plant is therefore driven over [t, t + h] by the command computed from
//! the sample xi(t): a sampled-data controller without computation delay. A
//! Jacobi master (libcosim, fmpy's `simulate_ssp`) hands the plant the
//! controller's output of the previous step instead, one step later; the two
//! differ at O(h).
//!
//! ## Ordering (Jacobi, `--ordering jacobi`)
//! As libcosim and fmpy's `simulate_ssp` do: at t, every connected output is
//! read first, then every input set, then every component steps from t to
//! t + h. The plant is driven over [t, t + h] by the controller's output of
//! the step before, computed from xi(t - h).
//!
//! ## Timed changes (`--set-at`)
//! A change due at a communication point t_k (the first t_k >= T - h/2) is
//! applied at the top of the step from t_k, before the exchange of either
//! ordering, so both apply it at the same point; the row at t_k is the last
//! one without it ([`crate::schedule`]).
//!
//! ## Recording
//! One row right after initialisation (t = start) and one after every
//! communication step (t_{k+1}): every output connector the .ssd declares, in
//! .ssd order, read with one fmi2GetReal per component. The row at t_{k+1}
//! holds the plant's state at t_{k+1}, the controller's outputs after its step
//! to t_{k+1} (its reference xi_d(t_{k+1})), and tau_thr/tau_q as they were
//! applied over [t_k, t_{k+1}]. Each row goes to the run's [`Observer`]s as
//! it is read (the CSV writer, the online analysis, the figures' decimated
//! record), so a run of any length needs the same memory; [`run`] keeps
//! every row in memory instead (preallocated, so the loop does not allocate).
//! A failed run delivers the rows it reached.
//!
//! Time is t_k = start + k h (no accumulated sum), so the last communication
//! point is the stop time to within one rounding.

use std::collections::HashMap;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use aiauv_controller_model::presets::{ParameterValue, Preset};
use aiauv_plant_model::presets::Preset as PlantPreset;
use fmi2_export::Model as _;

use aiauv_system::{CONTROLLER_ID, PLANT_ID, ParamValue, SystemDescription};

use crate::error::MasterError;
pub use crate::files::{SystemFiles, read_system_files};
use crate::fmu::{Causality, Fmu, Slave, SlaveTiming, install_logger};
use crate::progress::Progress;
use crate::schedule::{AppliedChange, Schedule, TimedSet};
use crate::wiring::{self, Recording, StartValues, Transfer, apply_transfers_into, record};

/// The FMU parameters of a controller settings preset
/// ([`aiauv_controller_model::presets::Preset`]) as start-value overrides of
/// the system's `controller` component, to go before any other override.
pub fn preset_overrides(preset: Preset) -> Vec<(String, String, ParamValue)> {
    overrides_of(aiauv_system::CONTROLLER, preset.parameters())
}

/// The FMU parameters of a plant sensor preset
/// ([`aiauv_plant_model::presets::Preset`]: `navigation-grade`, `mems`) as
/// start-value overrides of the system's `plant` component.
pub fn plant_preset_overrides(preset: PlantPreset) -> Vec<(String, String, ParamValue)> {
    overrides_of(aiauv_system::PLANT, preset.parameters())
}

/// A preset's parameters as start-value overrides of `component`.
fn overrides_of(
    component: &str,
    parameters: Vec<(&'static str, ParameterValue)>,
) -> Vec<(String, String, ParamValue)> {
    parameters
        .into_iter()
        .map(|(name, value)| {
            let v = match value {
                ParameterValue::Real(x) => ParamValue::Real(x),
                ParameterValue::Integer(x) => ParamValue::Integer(x),
                ParameterValue::Boolean(x) => ParamValue::Boolean(x),
            };
            (component.to_string(), name.to_string(), v)
        })
        .collect()
}

/// A named preset of either FMU: the controller's settings or the plant's sensor grade
/// (`--preset`, `aiauv-master presets`; the names differ, so one flag takes both).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NamedPreset {
    Controller(Preset),
    Plant(PlantPreset),
}

impl NamedPreset {
    /// Every preset: the controller's, then the plant's.
    pub fn all() -> impl Iterator<Item = NamedPreset> {
        let controller = Preset::ALL.into_iter().map(NamedPreset::Controller);
        controller.chain(PlantPreset::ALL.into_iter().map(NamedPreset::Plant))
    }

    pub fn name(self) -> &'static str {
        match self {
            NamedPreset::Controller(p) => p.name(),
            NamedPreset::Plant(p) => p.name(),
        }
    }

    pub fn from_name(name: &str) -> Option<NamedPreset> {
        Self::all().find(|p| p.name() == name)
    }

    pub fn description(self) -> &'static str {
        match self {
            NamedPreset::Controller(p) => p.description(),
            NamedPreset::Plant(p) => p.description(),
        }
    }

    /// The preset's start-value overrides, of its component.
    pub fn overrides(self) -> Vec<(String, String, ParamValue)> {
        match self {
            NamedPreset::Controller(p) => preset_overrides(p),
            NamedPreset::Plant(p) => plant_preset_overrides(p),
        }
    }
}

/// What to run.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// The system: an `.ssp` archive (FMUs taken from its `resources/`) or a
    /// `.ssd` file (FMU sources resolved relative to its folder).
    pub system: PathBuf,
    /// Communication step; `None` = the .ssd's baseStepSize.
    pub step: Option<f64>,
    /// Stop time; `None` = the .ssd's stopTime.
    pub stop: Option<f64>,
    /// Print progress on stderr.
    pub progress: bool,
    /// Instantiate the FMUs with logging on and echo their info messages.
    pub fmu_logging: bool,
    /// Refuse the project's FMUs when their GUID differs from the sources'.
    pub check_fresh: bool,
    /// Extra start values, applied after the .ssd's: (component, variable, value).
    pub overrides: Vec<(String, String, ParamValue)>,
    /// Changes of inputs during the run (`--set-at`, [`crate::schedule`]).
    pub set_at: Vec<TimedSet>,
    /// How outputs reach inputs within a step.
    pub ordering: Ordering,
    /// The controller's end-effector set-point as an offset (dx, dy, dz [m],
    /// droll, dpitch, dyaw [rad]) from the plant's end-effector pose after
    /// initialisation: `ee_setpoint_position` = `ee_position`(t0) + (dx, dy, dz),
    /// `ee_setpoint_euler` = `ee_euler`(t0) + (droll, dpitch, dyaw), set before
    /// the first step (it replaces any set-point start value).
    pub ee_offset: Option<[f64; 6]>,
    /// Print the set-up warnings on stderr (they are in the outcome either way).
    pub print_warnings: bool,
    /// Keep the wall time of every doStep ([`Timing::latencies`]).
    pub record_latencies: bool,
    /// Run the FMI 3.0 FMUs (`3.0/<file>` beside the system file, as `cargo
    /// xtask package-fmu` writes them) instead of the FMUs the system file
    /// names; the connections, parameters and outputs stay the .ssd's (FMI
    /// 2.0 names, mapped onto the FMI 3.0 arrays, see [`crate::fmu`]). An
    /// FMI 3.0 archive named by the system file itself runs as 3.0 either way.
    pub fmi3: bool,
}

/// The master's stepping order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum Ordering {
    /// Each component's inputs set from the current outputs right before it
    /// steps, in the .ssd's order (controller, then plant).
    #[default]
    GaussSeidel,
    /// Every input set from the outputs at t before any component steps.
    Jacobi,
}

impl RunOptions {
    pub fn new(system: impl Into<PathBuf>) -> RunOptions {
        RunOptions {
            system: system.into(),
            step: None,
            stop: None,
            progress: false,
            fmu_logging: false,
            check_fresh: true,
            overrides: Vec::new(),
            set_at: Vec::new(),
            ordering: Ordering::GaussSeidel,
            ee_offset: None,
            print_warnings: true,
            record_latencies: false,
            fmi3: false,
        }
    }
}

/// Wall time of a run, split between the FMUs and the master.
#[derive(Clone, Debug, Default)]
pub struct Timing {
    /// Loading, unpacking and checking the FMUs and the .ssd.
    pub load: Duration,
    /// Instantiate, start values, initialisation.
    pub init: Duration,
    /// The stepping loop (including recording and progress).
    pub lp: Duration,
    /// Per component: time inside its doStep/get/set calls during the loop.
    pub slaves: Vec<(String, SlaveTiming)>,
    /// Per component, with [`RunOptions::record_latencies`]: the wall time
    /// of each doStep [ns].
    pub latencies: Vec<(String, Vec<u32>)>,
}

impl Timing {
    /// Time inside FMU calls during the loop.
    pub fn in_fmus(&self) -> Duration {
        self.slaves.iter().map(|(_, t)| t.total()).sum()
    }

    /// Loop time outside the FMUs: the master's own work.
    pub fn in_master(&self) -> Duration {
        self.lp.saturating_sub(self.in_fmus())
    }
}

/// The recorded time series and how the run went.
#[derive(Debug)]
pub struct RunOutcome {
    pub system: SystemDescription,
    /// Column names: `time`, then the recorded outputs.
    pub columns: Vec<String>,
    /// Row-major samples, `columns.len()` values per row (empty when the
    /// rows went to observers only, [`run_observed`]).
    pub data: Vec<f64>,
    pub step: f64,
    pub start: f64,
    pub stop: f64,
    /// Communication steps completed.
    pub steps_done: u64,
    pub steps_total: u64,
    pub ordering: Ordering,
    pub timing: Timing,
    /// Start values of every component as finally set: component -> (variable, value).
    pub start_values: HashMap<String, Vec<(String, ParamValue)>>,
    /// The timed changes in time order, with the communication point each
    /// was applied at.
    pub changes: Vec<AppliedChange>,
    /// Why the run stopped early, if it did (the data up to there is kept).
    pub failure: Option<MasterError>,
    /// What the user should know about the run's set-up (printed and reported).
    pub warnings: Vec<String>,
    /// With [`RunOptions::ee_offset`]: the plant's end-effector pose after
    /// initialisation (position, Euler angles) the offset was added to.
    pub ee_start: Option<[f64; 6]>,
}

impl RunOutcome {
    pub fn rows(&self) -> usize {
        self.data.len() / self.columns.len().max(1)
    }

    pub fn column(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    pub fn row(&self, i: usize) -> &[f64] {
        let n = self.columns.len();
        &self.data[i * n..(i + 1) * n]
    }

    /// Simulated time over loop wall time.
    pub fn real_time_factor(&self) -> f64 {
        let simulated = self.steps_done as f64 * self.step;
        simulated / self.timing.lp.as_secs_f64().max(1e-12)
    }
}

/// What an [`Observer`] learns before the first row.
#[derive(Clone, Copy, Debug)]
pub struct RunStart<'a> {
    /// Column names: `time`, then the recorded outputs.
    pub columns: &'a [String],
    /// Start values of every component as finally set.
    pub start_values: &'a HashMap<String, Vec<(String, ParamValue)>>,
    /// The timed changes in time order, none applied yet.
    pub changes: &'a [AppliedChange],
    pub start: f64,
    pub stop: f64,
    pub step: f64,
}

impl RunStart<'_> {
    /// Rows of the complete run: one after initialisation, one per step.
    pub fn rows(&self) -> usize {
        ((self.stop - self.start) / self.step).round() as usize + 1
    }
}

/// Receives the run as it goes: rows are not kept unless an observer keeps them.
pub trait Observer {
    /// Once, before the first row.
    fn start(&mut self, run: &RunStart<'_>);
    /// A timed change, applied at its communication point: after the row
    /// there, which is the last without it.
    fn change(&mut self, _change: &AppliedChange) {}
    /// One recorded row: time, then the recorded outputs.
    fn row(&mut self, row: &[f64]);
}

/// Keeps every row (row-major), preallocated for the whole run.
#[derive(Debug, Default)]
pub struct KeepRows {
    pub data: Vec<f64>,
}

impl Observer for KeepRows {
    fn start(&mut self, run: &RunStart<'_>) {
        self.data.reserve(run.rows() * run.columns.len());
    }
    fn row(&mut self, row: &[f64]) {
        self.data.extend_from_slice(row);
    }
}

/// Feeds a recorded outcome to `observer` as the run fed it: each row, then
/// the timed changes applied at its communication point.
pub fn replay(o: &RunOutcome, observer: &mut dyn Observer) {
    observer.start(&RunStart {
        columns: &o.columns,
        start_values: &o.start_values,
        changes: &o.changes,
        start: o.start,
        stop: o.stop,
        step: o.step,
    });
    let mut next = 0;
    for r in 0..o.rows() {
        let row = o.row(r);
        observer.row(row);
        while let Some(c) = o.changes.get(next)
            && c.applied_at.is_some_and(|t| t <= row[0])
        {
            observer.change(c);
            next += 1;
        }
    }
}

/// GUID the current sources give to one of the project's FMUs.
pub fn source_guid(model_identifier: &str) -> Option<String> {
    let info = match model_identifier {
        PLANT_ID => aiauv_plant_model::PlantModel::info(),
        CONTROLLER_ID => aiauv_controller_model::ControllerModel::info(),
        _ => return None,
    };
    fmi2_export::guid::guid(info).ok()
}

/// instantiationToken the current sources give to one of the project's FMI
/// 3.0 FMUs.
pub fn source_token(model_identifier: &str) -> Option<String> {
    let info = match model_identifier {
        PLANT_ID => aiauv_plant_model::PlantModel::info(),
        CONTROLLER_ID => aiauv_controller_model::ControllerModel::info(),
        _ => return None,
    };
    fmi2_export::fmi3::xml::instantiation_token(info).ok()
}

/// Checks a step size against the run's span; returns the number of steps.
pub fn steps_for(start: f64, stop: f64, h: f64) -> Result<u64, MasterError> {
    if !(h.is_finite() && h > 0.0) {
        return Err(MasterError::BadStep {
            message: format!("the communication step must be > 0 s, got {h}"),
        });
    }
    if !(stop.is_finite() && stop > start) {
        return Err(MasterError::BadStep {
            message: format!("the stop time must be after the start time {start} s, got {stop}"),
        });
    }
    let n = ((stop - start) / h).round();
    // A relative tolerance of 1e-9 accepts the rounding of decimal steps
    // (0.001 is not exact in binary) and nothing coarser.
    if n < 1.0 || ((n * h) - (stop - start)).abs() > 1e-9 * (stop - start).abs().max(h) {
        let ratio = (stop - start) / h;
        return Err(MasterError::BadStep {
            message: format!(
                "the step {h} s does not divide the run from {start} s to {stop} s ({ratio:.6} steps): choose a \
                 step that divides the duration, e.g. {}",
                (stop - start) / ratio.ceil()
            ),
        });
    }
    Ok(n as u64)
}

/// The run's time grid: t_k = start + k h for k = 0..=steps.
#[derive(Clone, Copy, Debug)]
struct Span {
    start: f64,
    stop: f64,
    h: f64,
    steps: u64,
}

impl Span {
    fn of(sys: &SystemDescription, opts: &RunOptions, label: &str) -> Result<Span, MasterError> {
        let start = sys.start_time;
        let stop = opts.stop.unwrap_or(sys.stop_time);
        let h = opts.step.unwrap_or(sys.step_size);
        if h.is_nan() {
            return Err(MasterError::BadStep {
                message: format!(
                    "{label} gives no step size (no osp:FixedStepAlgorithm baseStepSize): pass --step"
                ),
            });
        }
        if stop.is_nan() {
            return Err(MasterError::BadStep {
                message: format!("{label} gives no stopTime: pass --stop"),
            });
        }
        let steps = steps_for(start, stop, h)?;
        Ok(Span {
            start,
            stop,
            h,
            steps,
        })
    }

    fn t(&self, k: u64) -> f64 {
        self.start + k as f64 * self.h
    }
}

/// Loads and checks every FMU of the system, in component order.
fn load_fmus(
    sys: &SystemDescription,
    files: &SystemFiles,
    check_fresh: bool,
) -> Result<Vec<Fmu>, MasterError> {
    let mut fmus = Vec::new();
    for c in &sys.components {
        let (label, bytes) = &files.fmus[&c.source];
        let fmu = Fmu::load(&c.name, label, bytes)?;
        let expected = match fmu.fmi_version {
            3 => source_token(&fmu.model_identifier),
            _ => source_guid(&fmu.model_identifier),
        };
        if check_fresh
            && let Some(expected) = expected
            && expected != fmu.guid
        {
            return Err(MasterError::StaleFmu {
                component: c.name.clone(),
                fmu: label.clone(),
                packaged_guid: fmu.guid.clone(),
                source_guid: expected,
            });
        }
        fmus.push(fmu);
    }
    Ok(fmus)
}

/// Instantiates the FMUs, sets the start values, initialises them, and
/// propagates the connections once in initialisation mode, in stepping order,
/// so that each component leaves initialisation with consistent inputs.
fn initialise(
    fmus: Vec<Fmu>,
    settable: &[StartValues],
    transfers: &mut [Transfer],
    span: Span,
    logging: bool,
) -> Result<Vec<Slave>, MasterError> {
    let mut slaves: Vec<Slave> = Vec::new();
    for fmu in fmus {
        slaves.push(fmu.instantiate(logging)?);
    }
    let start = span.start;
    for (s, v) in slaves.iter_mut().zip(settable) {
        if !v.reals.0.is_empty() {
            s.set_real(&v.reals.0, &v.reals.1, start)?;
        }
        if !v.ints.0.is_empty() {
            s.set_integer(&v.ints.0, &v.ints.1, start)?;
        }
        if !v.bools.0.is_empty() {
            s.set_boolean(&v.bools.0, &v.bools.1, start)?;
        }
    }
    for s in slaves.iter_mut() {
        s.enter_initialization(start, span.stop)?;
    }
    for i in 0..slaves.len() {
        apply_transfers_into(i, transfers, &mut slaves, start)?;
    }
    for s in slaves.iter_mut() {
        s.exit_initialization(start)?;
    }
    for s in slaves.iter_mut() {
        s.timing = SlaveTiming::default();
    }
    Ok(slaves)
}

/// One communication step from t to t + h in the chosen ordering.
fn step_once(
    ordering: Ordering,
    slaves: &mut [Slave],
    transfers: &mut [Transfer],
    t: f64,
    h: f64,
) -> Result<(), MasterError> {
    match ordering {
        Ordering::GaussSeidel => {
            for i in 0..slaves.len() {
                apply_transfers_into(i, transfers, slaves, t)?;
                slaves[i].do_step(t, h)?;
            }
        }
        Ordering::Jacobi => {
            // All reads before any write: setting the plant's inputs
            // changes outputs of its (thrust_applied, tau_q_applied).
            for tr in transfers.iter_mut() {
                slaves[tr.from].get_real(&tr.src, &mut tr.buf, t)?;
            }
            for tr in transfers.iter() {
                slaves[tr.to].set_real(&tr.dst, &tr.buf, t)?;
            }
            for s in slaves.iter_mut() {
                s.do_step(t, h)?;
            }
        }
    }
    Ok(())
}

/// What the stepping loop gives back.
struct Stepped {
    steps_done: u64,
    failure: Option<MasterError>,
    lp: Duration,
}

/// Reads the row at `t` and hands it to every observer.
fn observe_row(
    recording: &Recording,
    slaves: &mut [Slave],
    row: &mut [f64],
    t: f64,
    observers: &mut [&mut dyn Observer],
) -> Result<(), MasterError> {
    record(recording, slaves, row, t)?;
    for o in observers.iter_mut() {
        o.row(row);
    }
    Ok(())
}

/// Applies the timed changes due at `t` and tells every observer.
fn apply_changes(
    schedule: &mut Schedule,
    slaves: &mut [Slave],
    span: Span,
    k: u64,
    observers: &mut [&mut dyn Observer],
) -> Result<(), MasterError> {
    for c in schedule.apply_due(slaves, span.t(k), span.h)? {
        for o in observers.iter_mut() {
            o.change(c);
        }
    }
    Ok(())
}

/// Steps to the stop time, recording a row after initialisation and after
/// every step; a failed step ends the loop, the observers having had the
/// rows reached. The timed changes due at a communication point are applied
/// first, before the ordering's exchange, so both orderings apply them at
/// the same point.
fn step_all(
    slaves: &mut [Slave],
    transfers: &mut [Transfer],
    schedule: &mut Schedule,
    recording: &Recording,
    span: Span,
    opts: &RunOptions,
    observers: &mut [&mut dyn Observer],
) -> Result<Stepped, MasterError> {
    let mut row = vec![0.0; recording.ncols];
    observe_row(recording, slaves, &mut row, span.start, observers)?;

    let mut failure = None;
    let mut steps_done = 0u64;
    let progress = Progress::new(opts.progress, span.start, span.h, span.steps);
    let t_loop = Instant::now();
    for k in 0..span.steps {
        let step = apply_changes(schedule, slaves, span, k, observers)
            .and_then(|()| step_once(opts.ordering, slaves, transfers, span.t(k), span.h))
            .and_then(|()| observe_row(recording, slaves, &mut row, span.t(k + 1), observers));
        if let Err(e) = step {
            failure = Some(e);
            break;
        }
        steps_done = k + 1;
        if k & 255 == 255 {
            progress.update(steps_done, t_loop.elapsed());
        }
    }
    let lp = t_loop.elapsed();
    progress.finish(steps_done, lp, failure.is_none());
    Ok(Stepped {
        steps_done,
        failure,
        lp,
    })
}

/// Value references of an end-effector offset set-point: the plant's pose
/// outputs and the controller's set-point inputs.
struct OffsetSetpoint {
    plant: usize,
    controller: usize,
    pose: Vec<u32>,
    setpoint: Vec<u32>,
    offset: [f64; 6],
}

impl OffsetSetpoint {
    /// Resolves the names before any FMU code runs.
    fn resolve(fmus: &[Fmu], offset: [f64; 6]) -> Result<OffsetSetpoint, MasterError> {
        let find = |id: &str| {
            fmus.iter().position(|f| f.model_identifier == id).ok_or_else(|| {
                MasterError::Usage(format!(
                    "--ee-offset needs the components of {PLANT_ID} and {CONTROLLER_ID}; the system has no {id}"
                ))
            })
        };
        let (plant, controller) = (find(PLANT_ID)?, find(CONTROLLER_ID)?);
        let names = |a: &str, b: &str| -> Vec<String> {
            (1..=3)
                .map(|k| format!("{a}[{k}]"))
                .chain((1..=3).map(|k| format!("{b}[{k}]")))
                .collect()
        };
        let pose = names("ee_position", "ee_euler")
            .iter()
            .map(|n| {
                Ok(fmus[plant]
                    .var(n, "end-effector pose for --ee-offset", &[Causality::Output])?
                    .vr)
            })
            .collect::<Result<Vec<u32>, MasterError>>()?;
        let setpoint = names("ee_setpoint_position", "ee_setpoint_euler")
            .iter()
            .map(|n| {
                Ok(fmus[controller]
                    .var(
                        n,
                        "set-point for --ee-offset",
                        &[Causality::Input, Causality::Parameter],
                    )?
                    .vr)
            })
            .collect::<Result<Vec<u32>, MasterError>>()?;
        Ok(OffsetSetpoint {
            plant,
            controller,
            pose,
            setpoint,
            offset,
        })
    }

    /// Reads the plant's pose, sets the controller's set-point; returns the
    /// pose read and the set-point set.
    fn apply(&self, slaves: &mut [Slave], t: f64) -> Result<([f64; 6], [f64; 6]), MasterError> {
        let mut pose = [0.0; 6];
        slaves[self.plant].get_real(&self.pose, &mut pose, t)?;
        let sp: [f64; 6] = std::array::from_fn(|i| pose[i] + self.offset[i]);
        slaves[self.controller].set_real(&self.setpoint, &sp, t)?;
        Ok((pose, sp))
    }
}

/// Everything resolved before any FMU code runs.
struct Setup {
    sys: SystemDescription,
    span: Span,
    fmus: Vec<Fmu>,
    transfers: Vec<Transfer>,
    columns: Vec<String>,
    recording: Recording,
    start_values: HashMap<String, Vec<(String, ParamValue)>>,
    settable: Vec<StartValues>,
    schedule: Schedule,
    offset: Option<OffsetSetpoint>,
    warnings: Vec<String>,
}

/// Reads the files, loads the FMUs and resolves every name.
fn set_up(opts: &RunOptions) -> Result<Setup, MasterError> {
    let (sys, mut files) = read_system_files(&opts.system)?;
    if opts.fmi3 {
        files.use_fmi3_beside(&opts.system)?;
    }
    let span = Span::of(&sys, opts, &files.ssd_label)?;
    let fmus = load_fmus(&sys, &files, opts.check_fresh)?;
    let transfers = wiring::transfers(&sys, &fmus)?;
    let (columns, recording) = wiring::recording(&sys, &fmus)?;
    let (mut start_values, mut warnings) = wiring::merged_start_values(&sys, &opts.overrides)?;
    let settable = wiring::start_values(&sys, &fmus, &mut start_values)?;
    let schedule = Schedule::resolve(&sys, &fmus, &opts.set_at)?;
    for s in opts
        .set_at
        .iter()
        .filter(|s| s.time > span.stop + 0.5 * span.h)
    {
        warnings.push(format!(
            "--set-at {s}: the run stops at {} s, before the change is due",
            span.stop
        ));
    }
    let offset = opts
        .ee_offset
        .map(|o| OffsetSetpoint::resolve(&fmus, o))
        .transpose()?;
    if opts.print_warnings {
        for w in &warnings {
            eprintln!("aiauv-master: warning: {w}");
        }
    }
    Ok(Setup {
        sys,
        span,
        fmus,
        transfers,
        columns,
        recording,
        start_values,
        settable,
        schedule,
        offset,
        warnings,
    })
}

/// Replaces the controller's set-point start values by the offset set-point
/// as set, where the analysis and the report look for it.
fn record_offset_setpoint(
    start_values: &mut HashMap<String, Vec<(String, ParamValue)>>,
    controller: &str,
    sp: [f64; 6],
) {
    let list = start_values
        .get_mut(controller)
        .expect("every component has a list");
    list.retain(|(n, _)| !n.starts_with("ee_setpoint_"));
    for (i, x) in sp.iter().enumerate() {
        let name = if i < 3 {
            format!("ee_setpoint_position[{}]", i + 1)
        } else {
            format!("ee_setpoint_euler[{}]", i - 2)
        };
        list.push((name, ParamValue::Real(*x)));
    }
}

/// Runs the system keeping every row in `data`; a failure before the loop
/// is an `Err`, a failure during the loop is an `Ok` outcome with `failure`
/// set and the rows reached.
pub fn run(opts: &RunOptions) -> Result<RunOutcome, MasterError> {
    let mut keep = KeepRows::default();
    let mut o = run_observed(opts, &mut [&mut keep])?;
    o.data = keep.data;
    Ok(o)
}

/// Runs the system handing every row to `observers` as it is read; the
/// outcome's `data` is empty. Failures as in [`run`].
pub fn run_observed(
    opts: &RunOptions,
    observers: &mut [&mut dyn Observer],
) -> Result<RunOutcome, MasterError> {
    install_logger(opts.fmu_logging);
    let t_load = Instant::now();
    let Setup {
        sys,
        span,
        fmus,
        mut transfers,
        columns,
        recording,
        mut start_values,
        settable,
        mut schedule,
        offset,
        warnings,
    } = set_up(opts)?;
    let load = t_load.elapsed();

    let t_init = Instant::now();
    let mut slaves = initialise(fmus, &settable, &mut transfers, span, opts.fmu_logging)?;
    let mut ee_start = None;
    if let Some(off) = &offset {
        let (pose, sp) = off.apply(&mut slaves, span.start)?;
        ee_start = Some(pose);
        record_offset_setpoint(&mut start_values, &sys.components[off.controller].name, sp);
    }
    if opts.record_latencies {
        for s in slaves.iter_mut() {
            s.record_latencies(span.steps as usize);
        }
    }
    let init = t_init.elapsed();

    let start = RunStart {
        columns: &columns,
        start_values: &start_values,
        changes: schedule.record(),
        start: span.start,
        stop: span.stop,
        step: span.h,
    };
    for o in observers.iter_mut() {
        o.start(&start);
    }
    let mut stepped = step_all(
        &mut slaves,
        &mut transfers,
        &mut schedule,
        &recording,
        span,
        opts,
        observers,
    )?;
    crate::fmu::report_repeats();
    if stepped.failure.is_none() {
        for s in slaves.iter_mut() {
            if let Err(e) = s.terminate(span.stop) {
                stepped.failure = Some(e);
                break;
            }
        }
    }

    let timing = Timing {
        load,
        init,
        lp: stepped.lp,
        slaves: slaves
            .iter()
            .map(|s| (s.name().to_string(), s.timing))
            .collect(),
        latencies: slaves
            .iter_mut()
            .map(|s| (s.name().to_string(), std::mem::take(&mut s.latencies)))
            .collect(),
    };
    drop(slaves);
    Ok(RunOutcome {
        system: sys,
        columns,
        data: Vec::new(),
        step: span.h,
        start: span.start,
        stop: span.stop,
        steps_done: stepped.steps_done,
        steps_total: span.steps,
        ordering: opts.ordering,
        timing,
        start_values,
        changes: schedule.into_record(),
        failure: stepped.failure,
        warnings,
        ee_start,
    })
}
