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
//! ## Recording
//! One row right after initialisation (t = start) and one after every
//! communication step (t_{k+1}): every output connector the .ssd declares, in
//! .ssd order, read with one fmi2GetReal per component. The row at t_{k+1}
//! holds the plant's state at t_{k+1}, the controller's outputs after its step
//! to t_{k+1} (its reference xi_d(t_{k+1})), and tau_thr/tau_q as they were
//! applied over [t_k, t_{k+1}]. All rows stay in memory (preallocated, so the
//! loop does not allocate); a failed run keeps the rows it reached.
//!
//! Time is t_k = start + k h (no accumulated sum), so the last communication
//! point is the stop time to within one rounding.

use std::collections::HashMap;
use std::io::{IsTerminal, Read as _};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use fmi2_export::Model as _;

use crate::error::MasterError;
use crate::fmu::{Causality, Fmu, Slave, SlaveTiming, VarType, install_logger};
use crate::ssd::parse_ssd;
use crate::system::{
    CONTROLLER_ID, ConnectorKind, PLANT_ID, ParamValue, SystemDescription, source_file_name,
};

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
    /// How outputs reach inputs within a step.
    pub ordering: Ordering,
}

/// The master's stepping order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Ordering {
    /// Each component's inputs set from the current outputs right before it
    /// steps, in the .ssd's order (controller, then plant).
    #[default]
    GaussSeidel,
    /// Every input set from the outputs at t before any component steps.
    Jacobi,
}

impl Ordering {
    pub fn parse(s: &str) -> Option<Ordering> {
        match s {
            "gauss-seidel" => Some(Ordering::GaussSeidel),
            "jacobi" => Some(Ordering::Jacobi),
            _ => None,
        }
    }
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
            ordering: Ordering::GaussSeidel,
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
    /// Row-major samples, `columns.len()` values per row.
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
    /// Why the run stopped early, if it did (the data up to there is kept).
    pub failure: Option<MasterError>,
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

/// The .ssd text and, per component, the FMU archive bytes.
pub struct SystemFiles {
    pub ssd_label: String,
    pub ssd: String,
    /// component source -> (label for messages, bytes)
    pub fmus: HashMap<String, (String, Vec<u8>)>,
}

fn io_err(path: &Path) -> impl Fn(std::io::Error) -> MasterError + '_ {
    move |error| MasterError::Io {
        path: path.to_path_buf(),
        error,
    }
}

/// Reads one FMU archive by its component source; `None` if it is absent.
type FmuReader = Box<dyn FnMut(&str) -> Result<Option<Vec<u8>>, MasterError>>;

/// Reads the .ssd and the FMU archives it names, from an .ssp or beside an .ssd.
pub fn read_system_files(path: &Path) -> Result<(SystemDescription, SystemFiles), MasterError> {
    if !path.exists() {
        return Err(MasterError::Missing {
            path: path.to_path_buf(),
            what: "the system file".into(),
        });
    }
    let is_ssp = path.extension().is_some_and(|e| e == "ssp");
    let label = path.display().to_string();
    let (ssd, mut reader): (String, FmuReader) = if is_ssp {
        let bytes = std::fs::read(path).map_err(io_err(path))?;
        let mut zip = zip::ZipArchive::new(std::io::Cursor::new(bytes)).map_err(|e| {
            MasterError::Other(format!(
                "{label} is not a readable SSP archive ({e}); {}",
                crate::error::PACKAGE_HINT
            ))
        })?;
        let mut ssd = String::new();
        zip.by_name("SystemStructure.ssd")
            .map_err(|_| {
                MasterError::Other(format!(
                    "{label} has no SystemStructure.ssd; {}",
                    crate::error::PACKAGE_HINT
                ))
            })?
            .read_to_string(&mut ssd)
            .map_err(io_err(path))?;
        let p = path.to_path_buf();
        (
            ssd,
            Box::new(move |source: &str| {
                let mut f = match zip.by_name(source) {
                    Ok(f) => f,
                    Err(_) => return Ok(None),
                };
                let mut v = Vec::new();
                f.read_to_end(&mut v).map_err(|error| MasterError::Io {
                    path: p.clone(),
                    error,
                })?;
                Ok(Some(v))
            }),
        )
    } else {
        let ssd = std::fs::read_to_string(path).map_err(io_err(path))?;
        let dir = path.parent().unwrap_or(Path::new(".")).to_path_buf();
        (
            ssd,
            Box::new(move |source: &str| {
                let p = dir.join(source);
                if !p.is_file() {
                    return Ok(None);
                }
                std::fs::read(&p)
                    .map(Some)
                    .map_err(|error| MasterError::Io {
                        path: p.clone(),
                        error,
                    })
            }),
        )
    };
    let sys = parse_ssd(&ssd).map_err(|error| MasterError::Ssd {
        file: format!("{label} (SystemStructure.ssd)"),
        error,
    })?;
    let mut fmus = HashMap::new();
    for c in &sys.components {
        let Some(bytes) = reader(&c.source)? else {
            return Err(MasterError::Missing {
                path: if is_ssp {
                    PathBuf::from(format!("{label}!/{}", c.source))
                } else {
                    path.with_file_name(&c.source)
                },
                what: format!("the FMU of component '{}'", c.name),
            });
        };
        fmus.insert(
            c.source.clone(),
            (source_file_name(&c.source).to_string(), bytes),
        );
    }
    // An .ssp carries copies of the FMUs: if the packaged FMU beside it
    // differs, the .ssp was not rewritten after the FMUs were.
    if is_ssp && let Some(dir) = path.parent() {
        for (label_fmu, bytes) in fmus.values() {
            let beside = dir.join(label_fmu);
            if let Ok(current) = std::fs::read(&beside)
                && current != *bytes
            {
                return Err(MasterError::Other(format!(
                    "{label} is stale: its copy of {label_fmu} differs from {} beside it; {}",
                    beside.display(),
                    crate::error::PACKAGE_HINT
                )));
            }
        }
    }
    Ok((
        sys,
        SystemFiles {
            ssd_label: label,
            ssd,
            fmus,
        },
    ))
}

/// GUID the current sources give to one of the project's FMUs.
pub fn source_guid(model_identifier: &str) -> Option<String> {
    let info = match model_identifier {
        PLANT_ID => aiauv_plant::PlantModel::info(),
        CONTROLLER_ID => aiauv_controller::ControllerModel::info(),
        _ => return None,
    };
    fmi2_export::guid::guid(info).ok()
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

/// A component-to-component transfer: one get on the source, one set on the target.
struct Transfer {
    from: usize,
    to: usize,
    src: Vec<u32>,
    dst: Vec<u32>,
    buf: Vec<f64>,
}

/// What the loop reads into each row: per component, the value references
/// and the column where they start.
struct Recording {
    per_slave: Vec<(usize, Vec<u32>, usize)>,
    ncols: usize,
}

/// Runs the system; a failure before the loop is an `Err`, a failure during
/// the loop is an `Ok` outcome with `failure` set and the rows reached.
pub fn run(opts: &RunOptions) -> Result<RunOutcome, MasterError> {
    install_logger(opts.fmu_logging);
    let t_load = Instant::now();
    let (sys, files) = read_system_files(&opts.system)?;
    let start = sys.start_time;
    let stop = opts.stop.unwrap_or(sys.stop_time);
    let h = opts.step.unwrap_or(sys.step_size);
    if h.is_nan() {
        return Err(MasterError::BadStep {
            message: format!(
                "{} gives no step size (no osp:FixedStepAlgorithm baseStepSize): pass --step",
                files.ssd_label
            ),
        });
    }
    if stop.is_nan() {
        return Err(MasterError::BadStep {
            message: format!("{} gives no stopTime: pass --stop", files.ssd_label),
        });
    }
    let n_steps = steps_for(start, stop, h)?;

    // Load and check every FMU, and resolve every name the .ssd uses.
    let mut fmus = Vec::new();
    for c in &sys.components {
        let (label, bytes) = &files.fmus[&c.source];
        let fmu = Fmu::load(&c.name, label, bytes)?;
        if opts.check_fresh
            && let Some(expected) = source_guid(&fmu.model_identifier)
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
    let index: HashMap<&str, usize> = sys
        .components
        .iter()
        .enumerate()
        .map(|(i, c)| (c.name.as_str(), i))
        .collect();

    // Transfers, grouped per (source, target) pair in connection order.
    let mut transfers: Vec<Transfer> = Vec::new();
    for conn in &sys.connections {
        let (from, to) = (
            index[conn.start_element.as_str()],
            index[conn.end_element.as_str()],
        );
        let out = fmus[from].var(
            &conn.start_connector,
            "connection source",
            &[Causality::Output],
        )?;
        let inp = fmus[to].var(
            &conn.end_connector,
            "connection target",
            &[Causality::Input],
        )?;
        for (v, f) in [(out, &fmus[from]), (inp, &fmus[to])] {
            if v.ty != VarType::Real {
                return Err(MasterError::Other(format!(
                    "{}.{} is not a Real: this master connects Real variables only",
                    f.component,
                    if std::ptr::eq(f, &fmus[from]) {
                        &conn.start_connector
                    } else {
                        &conn.end_connector
                    }
                )));
            }
        }
        match transfers.iter_mut().find(|t| t.from == from && t.to == to) {
            Some(t) => {
                t.src.push(out.vr);
                t.dst.push(inp.vr);
                t.buf.push(0.0);
            }
            None => transfers.push(Transfer {
                from,
                to,
                src: vec![out.vr],
                dst: vec![inp.vr],
                buf: vec![0.0],
            }),
        }
    }

    // Recorded columns: every output connector, in .ssd order.
    let mut columns = vec!["time".to_string()];
    let mut per_slave = Vec::new();
    let mut names: Vec<(usize, String)> = Vec::new();
    for (i, c) in sys.components.iter().enumerate() {
        let mut vrs = Vec::new();
        let first = columns.len();
        for k in c
            .connectors
            .iter()
            .filter(|k| k.kind == ConnectorKind::Output)
        {
            let v = fmus[i].var(&k.name, "recorded output", &[Causality::Output])?;
            if v.ty != VarType::Real {
                continue;
            }
            vrs.push(v.vr);
            names.push((i, k.name.clone()));
            columns.push(k.name.clone());
        }
        per_slave.push((i, vrs, first));
    }
    // Prefix a name that two components record with its component.
    for j in 0..names.len() {
        let clash = names.iter().filter(|(_, n)| *n == names[j].1).count() > 1;
        if clash {
            columns[1 + j] = format!("{}.{}", sys.components[names[j].0].name, names[j].1);
        }
    }
    let recording = Recording {
        per_slave,
        ncols: columns.len(),
    };

    // Start values: the .ssd's, then the overrides.
    let mut start_values: HashMap<String, Vec<(String, ParamValue)>> = HashMap::new();
    for c in &sys.components {
        start_values.insert(c.name.clone(), c.parameters.clone());
    }
    for (comp, var, v) in &opts.overrides {
        let Some(list) = start_values.get_mut(comp) else {
            return Err(MasterError::Usage(format!(
                "--set {comp}.{var}: the system has no component '{comp}'"
            )));
        };
        list.retain(|(n, _)| n != var);
        list.push((var.clone(), *v));
    }
    let mut settable = Vec::new();
    for (i, c) in sys.components.iter().enumerate() {
        let mut reals = (Vec::new(), Vec::new());
        let mut ints = (Vec::new(), Vec::new());
        let mut bools = (Vec::new(), Vec::new());
        for (name, v) in &start_values[&c.name] {
            let info = fmus[i].var(
                name,
                "start value",
                &[Causality::Parameter, Causality::Input],
            )?;
            match (info.ty, v) {
                (VarType::Real, ParamValue::Real(x)) => {
                    reals.0.push(info.vr);
                    reals.1.push(*x);
                }
                (VarType::Real, ParamValue::Integer(x)) => {
                    reals.0.push(info.vr);
                    reals.1.push(*x as f64);
                }
                (VarType::Integer | VarType::Enumeration, ParamValue::Integer(x)) => {
                    ints.0.push(info.vr);
                    ints.1.push(*x);
                }
                (VarType::Boolean, ParamValue::Boolean(b)) => {
                    bools.0.push(info.vr);
                    bools.1.push(*b as i32);
                }
                (ty, v) => {
                    return Err(MasterError::UnknownVariable {
                        component: c.name.clone(),
                        fmu: fmus[i].file.clone(),
                        variable: name.clone(),
                        role: "start value".into(),
                        reason: format!("declares it as {ty:?}, but the system gives {v:?}"),
                    });
                }
            }
        }
        settable.push((reals, ints, bools));
    }
    let load = t_load.elapsed();

    // Instantiate, set start values, initialise.
    let t_init = Instant::now();
    let mut slaves: Vec<Slave> = Vec::new();
    for fmu in fmus {
        slaves.push(fmu.instantiate(opts.fmu_logging)?);
    }
    for (s, (reals, ints, bools)) in slaves.iter_mut().zip(&settable) {
        if !reals.0.is_empty() {
            s.set_real(&reals.0, &reals.1, start)?;
        }
        if !ints.0.is_empty() {
            s.set_integer(&ints.0, &ints.1, start)?;
        }
        if !bools.0.is_empty() {
            s.set_boolean(&bools.0, &bools.1, start)?;
        }
    }
    for s in slaves.iter_mut() {
        s.enter_initialization(start, stop)?;
    }
    // Propagate once in initialisation mode, in stepping order, so that each
    // component leaves initialisation with its connected inputs consistent.
    for i in 0..slaves.len() {
        apply_transfers_into(i, &mut transfers, &mut slaves, start)?;
    }
    for s in slaves.iter_mut() {
        s.exit_initialization(start)?;
    }
    let init = t_init.elapsed();
    for s in slaves.iter_mut() {
        s.timing = SlaveTiming::default();
    }

    let rows = n_steps as usize + 1;
    let mut data: Vec<f64> = Vec::with_capacity(rows * recording.ncols);
    record(&recording, &mut slaves, &mut data, start)?;

    let mut failure = None;
    let mut steps_done = 0u64;
    let mut progress = Progress::new(opts.progress, start, stop);
    let t_loop = Instant::now();
    for k in 0..n_steps {
        let t = start + k as f64 * h;
        let step = (|| -> Result<(), MasterError> {
            match opts.ordering {
                Ordering::GaussSeidel => {
                    for i in 0..slaves.len() {
                        apply_transfers_into(i, &mut transfers, &mut slaves, t)?;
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
            record(
                &recording,
                &mut slaves,
                &mut data,
                start + (k + 1) as f64 * h,
            )
        })();
        if let Err(e) = step {
            failure = Some(e);
            break;
        }
        steps_done = k + 1;
        if k & 255 == 255 {
            progress.update(start + (k + 1) as f64 * h, t_loop.elapsed());
        }
    }
    let lp = t_loop.elapsed();
    progress.finish(start + steps_done as f64 * h, lp, failure.is_none());
    crate::fmu::report_repeats();
    if failure.is_none() {
        for s in slaves.iter_mut() {
            if let Err(e) = s.terminate(stop) {
                failure = Some(e);
                break;
            }
        }
    }
    // A row may be half written if a get failed inside `record`.
    data.truncate((data.len() / recording.ncols) * recording.ncols);

    let timing = Timing {
        load,
        init,
        lp,
        slaves: slaves
            .iter()
            .map(|s| (s.name().to_string(), s.timing))
            .collect(),
    };
    drop(slaves);
    Ok(RunOutcome {
        system: sys,
        columns,
        data,
        step: h,
        start,
        stop,
        steps_done,
        steps_total: n_steps,
        ordering: opts.ordering,
        timing,
        start_values,
        failure,
    })
}

fn apply_transfers_into(
    to: usize,
    transfers: &mut [Transfer],
    slaves: &mut [Slave],
    t: f64,
) -> Result<(), MasterError> {
    for tr in transfers.iter_mut().filter(|tr| tr.to == to) {
        slaves[tr.from].get_real(&tr.src, &mut tr.buf, t)?;
        slaves[tr.to].set_real(&tr.dst, &tr.buf, t)?;
    }
    Ok(())
}

fn record(
    rec: &Recording,
    slaves: &mut [Slave],
    data: &mut Vec<f64>,
    t: f64,
) -> Result<(), MasterError> {
    let base = data.len();
    // Within the preallocated capacity: no reallocation in the loop.
    data.resize(base + rec.ncols, 0.0);
    data[base] = t;
    for (i, vrs, first) in &rec.per_slave {
        if vrs.is_empty() {
            continue;
        }
        let row = &mut data[base + first..base + first + vrs.len()];
        slaves[*i].get_real(vrs, row, t)?;
    }
    Ok(())
}

/// Progress on stderr: a carriage-return line on a terminal, a line per 10 %
/// otherwise.
struct Progress {
    on: bool,
    tty: bool,
    start: f64,
    stop: f64,
    last_print: Duration,
    last_decile: i64,
}

impl Progress {
    fn new(on: bool, start: f64, stop: f64) -> Progress {
        Progress {
            on,
            tty: std::io::stderr().is_terminal(),
            start,
            stop,
            last_print: Duration::ZERO,
            last_decile: 0,
        }
    }

    fn line(&self, t: f64, wall: Duration) -> String {
        let frac = (t - self.start) / (self.stop - self.start);
        let rtf = (t - self.start) / wall.as_secs_f64().max(1e-9);
        format!(
            "  t = {t:8.3} s of {} s ({:3.0} %), {rtf:.0}x real time",
            self.stop,
            100.0 * frac
        )
    }

    fn update(&mut self, t: f64, wall: Duration) {
        if !self.on {
            return;
        }
        if self.tty {
            if wall - self.last_print >= Duration::from_millis(200) {
                self.last_print = wall;
                eprint!("\r{}", self.line(t, wall));
            }
        } else {
            let decile = (10.0 * (t - self.start) / (self.stop - self.start)).floor() as i64;
            if decile > self.last_decile {
                self.last_decile = decile;
                eprintln!("{}", self.line(t, wall));
            }
        }
    }

    fn finish(&mut self, t: f64, wall: Duration, ok: bool) {
        if !self.on {
            return;
        }
        let end = if ok { "" } else { "  <- stopped" };
        if self.tty {
            eprintln!("\r{}{end}", self.line(t, wall));
        } else if !ok || self.last_decile < 10 {
            eprintln!("{}{end}", self.line(t, wall));
        }
    }
}
