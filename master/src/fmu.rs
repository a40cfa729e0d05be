//! Loading the packaged FMUs with the `fmi` crate (FMI 2.0 Co-Simulation
//! import), checking them before any call into their code, and the instance
//! wrapper the master loop drives, which times every call into the FMU.
//!
//! Checks, each with a message that says what to do:
//! - the archive unpacks and its modelDescription.xml parses as FMI 2.0 with a
//!   CoSimulation element;
//! - `binaries/linux64/<modelIdentifier>.so` exists and exports every FMI 2.0
//!   Co-Simulation function (the `fmi` crate would otherwise panic on the first
//!   call of a missing one);
//! - for the project's own FMUs, the GUID equals the one the current sources
//!   give (the GUID is a hash of the modelDescription, see
//!   `fmi2_export::guid`), so an FMU packaged from an older variable table is
//!   reported as stale instead of being run with wrong value references.

use std::collections::HashMap;
use std::io::Cursor;
use std::sync::{Mutex, OnceLock};
use std::time::{Duration, Instant};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::{Fmi2Error, schema};
use fmi::traits::{FmiImport, FmiInstance};

use crate::error::MasterError;
pub use fmi2_export::{Causality, Variability};

/// Every function an FMI 2.0 Co-Simulation FMU must export (FMI 2.0 standard, chapters 2 and 4).
pub use fmi2_export::FMI2_CS_FUNCTIONS;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

/// One scalar variable of an FMU's modelDescription.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VarInfo {
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
}

/// An unpacked, checked FMU (not yet instantiated).
pub struct Fmu {
    /// Instance name in the system (`plant`).
    pub component: String,
    /// File name for messages (`aiauv_plant.fmu`).
    pub file: String,
    pub model_identifier: String,
    pub guid: String,
    pub variables: HashMap<String, VarInfo>,
    import: Fmi2Import,
}

fn bad(file: &str, reason: impl Into<String>) -> MasterError {
    MasterError::BadFmu {
        fmu: file.to_string(),
        reason: reason.into(),
    }
}

impl Fmu {
    /// Unpacks and checks the FMU archive `bytes` (named `file` in messages).
    pub fn load(component: &str, file: &str, bytes: &[u8]) -> Result<Fmu, MasterError> {
        let import: Fmi2Import = fmi::import::new(Cursor::new(bytes))
            .map_err(|e| bad(file, format!("not a readable FMI 2.0 FMU ({e})")))?;
        let md = import.model_description();
        if !md.fmi_version.starts_with("2.") {
            return Err(bad(
                file,
                format!("fmiVersion is {}, expected 2.0", md.fmi_version),
            ));
        }
        let Some(cs) = md.co_simulation.as_ref() else {
            return Err(bad(file, "it has no CoSimulation interface"));
        };
        let model_identifier = cs.model_identifier.clone();
        let lib_rel = import
            .shared_lib_path(&model_identifier)
            .map_err(|e| bad(file, format!("no binary for this platform ({e})")))?;
        let lib_path = import.archive_path().join(&lib_rel);
        if !lib_path.is_file() {
            return Err(bad(file, format!("it contains no {}", lib_rel.display())));
        }
        check_symbols(file, &lib_path)?;

        let mut variables = HashMap::new();
        for sv in md.model_variables.variables.iter() {
            let ty = match sv.elem {
                schema::ScalarVariableElement::Real(_) => VarType::Real,
                schema::ScalarVariableElement::Integer(_) => VarType::Integer,
                schema::ScalarVariableElement::Boolean(_) => VarType::Boolean,
                schema::ScalarVariableElement::String => VarType::String,
                schema::ScalarVariableElement::Enumeration => VarType::Enumeration,
            };
            let causality = match sv.causality {
                schema::Causality::Parameter => Causality::Parameter,
                schema::Causality::CalculatedParameter => Causality::CalculatedParameter,
                schema::Causality::Input => Causality::Input,
                schema::Causality::Output => Causality::Output,
                schema::Causality::Local => Causality::Local,
                schema::Causality::Independent => Causality::Independent,
            };
            // FMI 2.0: continuous when the attribute is absent.
            let variability = match sv.variability {
                Some(schema::Variability::Constant) => Variability::Constant,
                Some(schema::Variability::Fixed) => Variability::Fixed,
                Some(schema::Variability::Tunable) => Variability::Tunable,
                Some(schema::Variability::Discrete) => Variability::Discrete,
                Some(schema::Variability::Continuous) | None => Variability::Continuous,
            };
            variables.insert(
                sv.name.clone(),
                VarInfo {
                    vr: sv.value_reference,
                    ty,
                    causality,
                    variability,
                },
            );
        }
        Ok(Fmu {
            component: component.to_string(),
            file: file.to_string(),
            model_identifier,
            guid: md.guid.clone(),
            variables,
            import,
        })
    }

    /// " (it has a[1], a[2], a[3])": up to three variables of the array `name`
    /// belongs to, for a message about a name the FMU lacks; "" if none.
    pub fn similar_names(&self, name: &str) -> String {
        let mut close: Vec<&str> = self
            .variables
            .keys()
            .filter(|k| k.split('[').next() == name.split('[').next())
            .map(String::as_str)
            .collect();
        close.sort();
        close.truncate(3);
        if close.is_empty() {
            String::new()
        } else {
            format!(" (it has {})", close.join(", "))
        }
    }

    /// The variable `name`, which plays `role` in the system ("connection
    /// source", "parameter", ...) and must have one of `causalities`.
    pub fn var(
        &self,
        name: &str,
        role: &str,
        causalities: &[Causality],
    ) -> Result<VarInfo, MasterError> {
        let unknown = |reason: String| MasterError::UnknownVariable {
            component: self.component.clone(),
            fmu: self.file.clone(),
            variable: name.to_string(),
            role: role.to_string(),
            reason,
        };
        let Some(v) = self.variables.get(name) else {
            return Err(unknown(format!(
                "has no variable of that name{}",
                self.similar_names(name)
            )));
        };
        if !causalities.contains(&v.causality) {
            let want: Vec<&str> = causalities.iter().map(|c| c.as_str()).collect();
            return Err(unknown(format!(
                "declares it with causality {}, expected {}",
                v.causality.as_str(),
                want.join(" or ")
            )));
        }
        Ok(*v)
    }

    /// fmi2Instantiate as a co-simulation slave.
    pub fn instantiate(self, logging_on: bool) -> Result<Slave, MasterError> {
        let instance = self
            .import
            .instantiate_cs(&self.component, false, logging_on)
            .map_err(|e| MasterError::FmiCall {
                component: self.component.clone(),
                call: "fmi2Instantiate".into(),
                time: 0.0,
                status: format!("an error ({e})"),
                messages: take_messages(&self.component),
            })?;
        Ok(Slave {
            instance,
            fmu: self,
            timing: SlaveTiming::default(),
            latencies: Vec::new(),
        })
    }
}

fn check_symbols(file: &str, lib_path: &std::path::Path) -> Result<(), MasterError> {
    // SAFETY: loading the FMU's own library runs its initialisers, exactly as
    // the import does a moment later; nothing is called here.
    let lib = unsafe { libloading::Library::new(lib_path) }
        .map_err(|e| bad(file, format!("its shared library does not load ({e})")))?;
    let missing: Vec<&str> = FMI2_CS_FUNCTIONS
        .iter()
        .copied()
        // SAFETY: only the symbol's address is looked up, never called.
        .filter(|name| unsafe { lib.get::<*const ()>(name.as_bytes()) }.is_err())
        .collect();
    if !missing.is_empty() {
        return Err(bad(
            file,
            format!("its shared library does not export {}", missing.join(", ")),
        ));
    }
    Ok(())
}

/// Time spent inside the FMU, by kind of call.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SlaveTiming {
    pub do_step: Duration,
    pub get: Duration,
    pub set: Duration,
    pub do_step_calls: u64,
    pub get_calls: u64,
    pub set_calls: u64,
}

impl SlaveTiming {
    pub fn total(&self) -> Duration {
        self.do_step + self.get + self.set
    }
}

/// An instantiated co-simulation slave. The instance is declared before the
/// FMU so that it is freed (fmi2FreeInstance) before the unpacked files go.
pub struct Slave {
    instance: InstanceCS,
    pub fmu: Fmu,
    pub timing: SlaveTiming,
    /// Wall time of each fmi2DoStep [ns], up to the capacity given by
    /// [`Slave::record_latencies`] (none by default).
    pub latencies: Vec<u32>,
}

fn status_text(e: &Fmi2Error) -> String {
    match e {
        Fmi2Error::Discard => "fmi2Discard".into(),
        Fmi2Error::Error => "fmi2Error".into(),
        Fmi2Error::Fatal => "fmi2Fatal".into(),
        other => other.to_string(),
    }
}

impl Slave {
    pub fn name(&self) -> &str {
        &self.fmu.component
    }

    fn fail(&self, call: &str, time: f64, e: Fmi2Error) -> MasterError {
        MasterError::FmiCall {
            component: self.fmu.component.clone(),
            call: call.to_string(),
            time,
            status: status_text(&e),
            messages: take_messages(&self.fmu.component),
        }
    }

    /// fmi2SetupExperiment + fmi2EnterInitializationMode.
    pub fn enter_initialization(&mut self, start: f64, stop: f64) -> Result<(), MasterError> {
        FmiInstance::enter_initialization_mode(&mut self.instance, None, start, Some(stop))
            .map(|_| ())
            .map_err(|e| self.fail("fmi2SetupExperiment/fmi2EnterInitializationMode", start, e))
    }

    pub fn exit_initialization(&mut self, t: f64) -> Result<(), MasterError> {
        FmiInstance::exit_initialization_mode(&mut self.instance)
            .map(|_| ())
            .map_err(|e| self.fail("fmi2ExitInitializationMode", t, e))
    }

    pub fn terminate(&mut self, t: f64) -> Result<(), MasterError> {
        FmiInstance::terminate(&mut self.instance)
            .map(|_| ())
            .map_err(|e| self.fail("fmi2Terminate", t, e))
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64], t: f64) -> Result<(), MasterError> {
        let t0 = Instant::now();
        let r = self.instance.set_real(vrs, values);
        self.timing.set += t0.elapsed();
        self.timing.set_calls += 1;
        r.map(|_| ()).map_err(|e| self.fail("fmi2SetReal", t, e))
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64], t: f64) -> Result<(), MasterError> {
        let t0 = Instant::now();
        let r = self.instance.get_real(vrs, values);
        self.timing.get += t0.elapsed();
        self.timing.get_calls += 1;
        r.map(|_| ()).map_err(|e| self.fail("fmi2GetReal", t, e))
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32], t: f64) -> Result<(), MasterError> {
        self.instance
            .set_integer(vrs, values)
            .map(|_| ())
            .map_err(|e| self.fail("fmi2SetInteger", t, e))
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32], t: f64) -> Result<(), MasterError> {
        self.instance
            .set_boolean(vrs, values)
            .map(|_| ())
            .map_err(|e| self.fail("fmi2SetBoolean", t, e))
    }

    /// fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true).
    /// Keeps the wall time of each of the next `calls` doSteps, preallocated
    /// so that the loop does not allocate.
    pub fn record_latencies(&mut self, calls: usize) {
        self.latencies = Vec::with_capacity(calls);
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), MasterError> {
        let t0 = Instant::now();
        let r = self.instance.do_step(t, h, true);
        let dt = t0.elapsed();
        self.timing.do_step += dt;
        self.timing.do_step_calls += 1;
        if self.latencies.len() < self.latencies.capacity() {
            self.latencies
                .push(dt.as_nanos().min(u32::MAX as u128) as u32);
        }
        r.map(|_| ()).map_err(|e| self.fail("fmi2DoStep", t, e))
    }
}

// ---------------------------------------------------------------------------
// The FMUs' log messages. The `fmi` crate forwards the FMU logger callback to
// the `log` facade with the instance name as target; this logger keeps the
// recent messages of each instance (to quote them when a call fails) and
// prints warnings and errors as they come.

struct FmuLogger {
    recent: Mutex<HashMap<String, Vec<String>>>,
    /// How often each printed message came; a repeated message is printed
    /// once and counted (a controller may warn at every step).
    printed: Mutex<Vec<(String, u64)>>,
    echo_info: std::sync::atomic::AtomicBool,
}

/// How many recent messages per instance are kept for an error report.
const KEEP_MESSAGES: usize = 8;

impl log::Log for FmuLogger {
    fn enabled(&self, metadata: &log::Metadata<'_>) -> bool {
        // Only the FMU callback (module "logger" of fmi-sys) is of interest;
        // the import's own debug/trace chatter is not.
        metadata.level() <= log::Level::Info
    }

    fn log(&self, record: &log::Record<'_>) {
        if record.module_path() != Some("logger") || !self.enabled(record.metadata()) {
            return;
        }
        let text = format!(
            "[{}] {}: {}",
            record.target(),
            record.level().as_str().to_lowercase(),
            record.args()
        );
        if record.level() <= log::Level::Warn
            || self.echo_info.load(std::sync::atomic::Ordering::Relaxed)
        {
            let mut printed = self.printed.lock().unwrap_or_else(|e| e.into_inner());
            match printed.iter_mut().find(|(t, _)| *t == text) {
                Some((_, n)) => *n += 1,
                None => {
                    eprintln!("{text}");
                    printed.push((text.clone(), 1));
                }
            }
        }
        if let Ok(mut map) = self.recent.lock() {
            let v = map.entry(record.target().to_string()).or_default();
            if v.len() == KEEP_MESSAGES {
                v.remove(0);
            }
            v.push(text);
        }
    }

    fn flush(&self) {}
}

fn logger() -> &'static FmuLogger {
    static LOGGER: OnceLock<FmuLogger> = OnceLock::new();
    LOGGER.get_or_init(|| FmuLogger {
        recent: Mutex::new(HashMap::new()),
        printed: Mutex::new(Vec::new()),
        echo_info: false.into(),
    })
}

/// Installs the logger (idempotent). With `echo_info`, info messages are
/// printed too (they are only sent when the FMU was instantiated with logging on).
pub fn install_logger(echo_info: bool) {
    let l = logger();
    l.echo_info
        .store(echo_info, std::sync::atomic::Ordering::Relaxed);
    if log::set_logger(l).is_ok() {
        log::set_max_level(log::LevelFilter::Info);
    }
}

/// The recent messages of an instance, removed from the buffer.
pub fn take_messages(instance: &str) -> Vec<String> {
    logger()
        .recent
        .lock()
        .map(|mut m| m.remove(instance).unwrap_or_default())
        .unwrap_or_default()
}

/// Prints how often each message printed once came again, and forgets them.
pub fn report_repeats() {
    let mut printed = logger().printed.lock().unwrap_or_else(|e| e.into_inner());
    for (text, n) in printed.drain(..) {
        if n > 1 {
            eprintln!("{text} (came {n} times in all)");
        }
    }
}
