//! Loading the packaged FMUs with the `fmi` crate (FMI 2.0 and FMI 3.0
//! Co-Simulation import), checking them before any call into their code, and
//! the instance wrapper the master loop drives, which times every call into
//! the FMU.
//!
//! The master speaks in FMI 2.0 scalars (`xi[4]`, its per-type value
//! references), whichever version an FMU is: an FMI 3.0 FMU of this project
//! is described to it by its model's variable table (the FMI 2.0 names and
//! value references), and its [`Slave`] maps every scalar onto the element
//! of the FMI 3.0 array the table's FMI 3.0 layout puts it in
//! (`fmi2_export::fmi3::layout`: `xi[4]` is `eta2[1]`). fmi3Get/SetFloat64
//! read and write whole arrays: a setter sets the arrays its scalars are in,
//! the other elements with the values they were last set to (their start
//! values at first), so that the FMU sees what an FMI 2.0 master would have
//! set. FMI 3.0 FMUs other than the project's two cannot be connected by
//! these names and are refused.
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
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS as InstanceCS3;
use fmi::fmi3::{
    CoSimulation as CoSimulation3, Common as Common3, Fmi3Error, Fmi3Model as _, GetSet as _,
};
use fmi::schema::traits::FmiInterfaceType as _;
use fmi::traits::{FmiImport, FmiInstance};

use crate::error::MasterError;
pub use fmi2_export::{Causality, Variability};

/// Every function an FMI 2.0 Co-Simulation FMU must export (FMI 2.0 standard, chapters 2 and 4).
pub use fmi2_export::FMI2_CS_FUNCTIONS;
/// Every function of `fmi3Functions.h`.
pub use fmi2_export::fmi3::FMI3_FUNCTIONS;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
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
    /// The GUID (FMI 2.0) or instantiationToken (FMI 3.0).
    pub guid: String,
    /// 2 or 3: the FMI version of the archive.
    pub fmi_version: u8,
    /// The FMI 2.0 scalars (for an FMI 3.0 FMU: its model table's).
    pub variables: HashMap<String, VarInfo>,
    import: Import,
}

enum Import {
    Fmi2(Box<Fmi2Import>),
    Fmi3(Box<Fmi3Import>, Box<Arrays>),
}

/// Where each FMI 2.0 scalar of an FMI 3.0 FMU is, and the values its
/// setters last set (an FMI 3.0 setter sets whole arrays).
#[derive(Clone, Default)]
struct Arrays {
    /// (type, FMI 2.0 value reference) -> (FMI 3.0 value reference, element).
    element: HashMap<(VarType, u32), (u32, usize)>,
    real: HashMap<u32, Vec<f64>>,
    integer: HashMap<u32, Vec<i32>>,
    boolean: HashMap<u32, Vec<bool>>,
}

impl Arrays {
    /// The arrays of a model from its table's FMI 3.0 layout.
    fn of(info: &fmi2_export::ModelInfo) -> Result<Arrays, String> {
        use fmi2_export::VarType as T;
        let layout = fmi2_export::fmi3::layout::layout(info)?;
        let mut a = Arrays::default();
        for var in &layout.vars {
            for (e, &row) in var.rows.iter().enumerate() {
                let v = &info.variables[row];
                let vr3 = var.value_reference;
                let ty = match v.var_type {
                    T::Real { start, .. } => a.push(vr3, start.unwrap_or(0.0)),
                    T::Integer { start, .. } => a.push(vr3, start.unwrap_or(0)),
                    T::Boolean { start } => a.push(vr3, start.unwrap_or(false)),
                };
                a.element.insert((ty, v.value_reference), (vr3, e));
            }
        }
        Ok(a)
    }

    /// Appends `start` to the array `vr` (its next element); says its type.
    fn push<T: Element>(&mut self, vr: u32, start: T) -> VarType {
        T::last(self).entry(vr).or_default().push(start);
        T::TYPE
    }

    /// Records `values` of the scalars `vrs` as their arrays' last-set values
    /// and returns those arrays with all their values, for one fmi3Set call.
    fn whole<T: Element>(&mut self, vrs: &[u32], values: &[T]) -> (Vec<u32>, Vec<T>) {
        let (which, at) = self.locate(T::TYPE, vrs);
        let last = T::last(self);
        for (&(k, e), &v) in at.iter().zip(values) {
            last.get_mut(&which[k]).expect("an array of the layout")[e] = v;
        }
        let all = which.iter().flat_map(|a| last[a].iter().copied()).collect();
        (which, all)
    }

    /// The FMI 3.0 arrays the scalars `vrs` are in (each once, in order of
    /// first use) and, per scalar, its array's index there and its element.
    fn locate(&self, ty: VarType, vrs: &[u32]) -> (Vec<u32>, Vec<(usize, usize)>) {
        let mut arrays: Vec<u32> = Vec::new();
        let at = vrs
            .iter()
            .map(|vr| {
                let (vr3, e) = self.element[&(ty, *vr)];
                let k = match arrays.iter().position(|&a| a == vr3) {
                    Some(k) => k,
                    None => {
                        arrays.push(vr3);
                        arrays.len() - 1
                    }
                };
                (k, e)
            })
            .collect();
        (arrays, at)
    }
}

/// A value type of the FMI 3.0 arrays: the master's type for it and where
/// [`Arrays`] keeps its arrays' last-set values.
trait Element: Copy {
    const TYPE: VarType;
    fn last(a: &mut Arrays) -> &mut HashMap<u32, Vec<Self>>;
}

impl Element for f64 {
    const TYPE: VarType = VarType::Real;
    fn last(a: &mut Arrays) -> &mut HashMap<u32, Vec<f64>> {
        &mut a.real
    }
}

impl Element for i32 {
    const TYPE: VarType = VarType::Integer;
    fn last(a: &mut Arrays) -> &mut HashMap<u32, Vec<i32>> {
        &mut a.integer
    }
}

impl Element for bool {
    const TYPE: VarType = VarType::Boolean;
    fn last(a: &mut Arrays) -> &mut HashMap<u32, Vec<bool>> {
        &mut a.boolean
    }
}

/// The FMU archive `bytes` with its modelDescription.xml's Float64 variables
/// stripped of their `unit` attribute, everything else copied as it is.
///
/// `unit` is an attribute of every FMI 3.0 Float64 variable (fmi3Variable.xsd,
/// RealVariableAttributes), but fmi-schema 0.8.0 (the pinned `fmi` crate's)
/// parses variables strictly and has no `unit` field on them, so it refuses
/// any FMI 3.0 modelDescription with a unit on a variable. The master reads
/// no units, so nothing it uses is lost.
fn without_variable_units(bytes: &[u8]) -> Result<Vec<u8>, String> {
    use std::io::{Read as _, Write as _};
    const MD: &str = "modelDescription.xml";
    let mut zip =
        zip::ZipArchive::new(Cursor::new(bytes)).map_err(|e| format!("not a zip archive ({e})"))?;
    let mut xml = String::new();
    zip.by_name(MD)
        .map_err(|e| format!("no {MD} ({e})"))?
        .read_to_string(&mut xml)
        .map_err(|e| format!("{MD}: {e}"))?;
    let mut fixed = String::with_capacity(xml.len());
    let mut rest = xml.as_str();
    while let Some(i) = rest.find("<Float64 ") {
        let end = i + rest[i..]
            .find('>')
            .ok_or_else(|| format!("{MD}: an unclosed tag"))?;
        let tag = &rest[i..end];
        fixed.push_str(&rest[..i]);
        match tag.find(" unit=\"") {
            Some(u) => {
                let close = u
                    + 7
                    + tag[u + 7..]
                        .find('"')
                        .ok_or_else(|| format!("{MD}: unit unclosed"))?;
                fixed.push_str(&tag[..u]);
                fixed.push_str(&tag[close + 1..]);
            }
            None => fixed.push_str(tag),
        }
        rest = &rest[end..];
    }
    fixed.push_str(rest);
    let mut out = zip::ZipWriter::new(Cursor::new(Vec::new()));
    let fail = |e: zip::result::ZipError| format!("cannot repack the archive ({e})");
    for k in 0..zip.len() {
        let entry = zip.by_index_raw(k).map_err(fail)?;
        if entry.name().is_ok_and(|n| n == MD) {
            drop(entry);
            out.start_file(MD, zip::write::SimpleFileOptions::default())
                .map_err(fail)?;
            out.write_all(fixed.as_bytes())
                .map_err(|e| format!("cannot repack the archive ({e})"))?;
        } else {
            out.raw_copy_file(entry).map_err(fail)?;
        }
    }
    Ok(out.finish().map_err(fail)?.into_inner())
}

/// The model table of one of the project's FMUs.
fn model_info(model_identifier: &str) -> Option<&'static fmi2_export::ModelInfo> {
    use fmi2_export::Model as _;
    match model_identifier {
        aiauv_system::PLANT_ID => Some(aiauv_plant_model::PlantModel::info()),
        aiauv_system::CONTROLLER_ID => Some(aiauv_controller_model::ControllerModel::info()),
        _ => None,
    }
}

fn bad(file: &str, reason: impl Into<String>) -> MasterError {
    MasterError::BadFmu {
        fmu: file.to_string(),
        reason: reason.into(),
    }
}

impl Fmu {
    /// Unpacks and checks the FMU archive `bytes` (named `file` in messages),
    /// an FMI 2.0 or FMI 3.0 one (by its modelDescription's fmiVersion).
    pub fn load(component: &str, file: &str, bytes: &[u8]) -> Result<Fmu, MasterError> {
        let version = fmi::import::peek_descr(Cursor::new(bytes))
            .map_err(|e| bad(file, format!("not a readable FMU ({e})")))?
            .fmi_version;
        if version.starts_with("3.") {
            return Self::load3(component, file, bytes);
        }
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
        check_library(file, &import, &model_identifier, &FMI2_CS_FUNCTIONS)?;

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
            fmi_version: 2,
            variables,
            import: Import::Fmi2(Box::new(import)),
        })
    }

    /// [`Fmu::load`] of an FMI 3.0 archive: one of the project's FMUs, whose
    /// scalars come from its model table (see the module docs).
    fn load3(component: &str, file: &str, bytes: &[u8]) -> Result<Fmu, MasterError> {
        let readable = without_variable_units(bytes).map_err(|e| bad(file, e))?;
        let import: Fmi3Import = fmi::import::new(Cursor::new(readable))
            .map_err(|e| bad(file, format!("not a readable FMI 3.0 FMU ({e})")))?;
        let md = import.model_description();
        let Some(cs) = md.co_simulation.as_ref() else {
            return Err(bad(file, "it has no CoSimulation interface"));
        };
        let model_identifier = cs.model_identifier().to_string();
        let Some(info) = model_info(&model_identifier) else {
            return Err(bad(
                file,
                format!(
                    "it is an FMI 3.0 FMU `{model_identifier}`: the master runs FMI 3.0 FMUs of this project only \
                     ({} and {}), whose arrays it maps onto the FMI 2.0 names of the system file",
                    aiauv_system::PLANT_ID,
                    aiauv_system::CONTROLLER_ID
                ),
            ));
        };
        check_library(file, &import, &model_identifier, &FMI3_FUNCTIONS)?;
        let arrays = Arrays::of(info).map_err(|e| bad(file, e))?;
        let variables = info
            .variables
            .iter()
            .map(|v| {
                let ty = match v.var_type {
                    fmi2_export::VarType::Real { .. } => VarType::Real,
                    fmi2_export::VarType::Integer { .. } => VarType::Integer,
                    fmi2_export::VarType::Boolean { .. } => VarType::Boolean,
                };
                let var = VarInfo {
                    vr: v.value_reference,
                    ty,
                    causality: v.causality,
                    variability: v.variability,
                };
                (v.name.clone(), var)
            })
            .collect();
        Ok(Fmu {
            component: component.to_string(),
            file: file.to_string(),
            model_identifier,
            guid: md.instantiation_token.clone(),
            fmi_version: 3,
            variables,
            import: Import::Fmi3(Box::new(import), Box::new(arrays)),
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

    /// fmi2Instantiate (fmi3InstantiateCoSimulation) as a co-simulation slave.
    pub fn instantiate(self, logging_on: bool) -> Result<Slave, MasterError> {
        let (instance, call) = match &self.import {
            Import::Fmi2(import) => (
                import
                    .instantiate_cs(&self.component, false, logging_on)
                    .map(|i| Instance::Fmi2(Box::new(i)))
                    .map_err(|e| e.to_string()),
                "fmi2Instantiate",
            ),
            Import::Fmi3(import, arrays) => (
                import
                    .instantiate_cs(&self.component, false, logging_on, false, false, &[])
                    .map(|i| Instance::Fmi3(Box::new(i), arrays.clone()))
                    .map_err(|e| e.to_string()),
                "fmi3InstantiateCoSimulation",
            ),
        };
        let instance = instance.map_err(|e| MasterError::FmiCall {
            component: self.component.clone(),
            call: call.into(),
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

/// The archive's shared library for this platform exists and exports `functions`.
fn check_library(
    file: &str,
    import: &impl FmiImport,
    model_identifier: &str,
    functions: &[&str],
) -> Result<(), MasterError> {
    let lib_rel = import
        .shared_lib_path(model_identifier)
        .map_err(|e| bad(file, format!("no binary for this platform ({e})")))?;
    let lib_path = import.archive_path().join(&lib_rel);
    if !lib_path.is_file() {
        return Err(bad(file, format!("it contains no {}", lib_rel.display())));
    }
    check_symbols(file, &lib_path, functions)
}

fn check_symbols(
    file: &str,
    lib_path: &std::path::Path,
    functions: &[&str],
) -> Result<(), MasterError> {
    // SAFETY: loading the FMU's own library runs its initialisers, exactly as
    // the import does a moment later; nothing is called here.
    let lib = unsafe { libloading::Library::new(lib_path) }
        .map_err(|e| bad(file, format!("its shared library does not load ({e})")))?;
    let missing: Vec<&str> = functions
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

/// An instance of either version (for FMI 3.0 with its arrays' values).
enum Instance {
    Fmi2(Box<InstanceCS>),
    Fmi3(Box<InstanceCS3>, Box<Arrays>),
}

/// An instantiated co-simulation slave. The instance is declared before the
/// FMU so that it is freed (fmi2FreeInstance) before the unpacked files go.
pub struct Slave {
    instance: Instance,
    pub fmu: Fmu,
    pub timing: SlaveTiming,
    /// Wall time of each fmi2DoStep [ns], up to the capacity given by
    /// [`Slave::record_latencies`] (none by default).
    pub latencies: Vec<u32>,
}

/// The status of a failed call, by name.
#[derive(Debug)]
pub struct Failed(String);

impl From<Fmi2Error> for Failed {
    fn from(e: Fmi2Error) -> Failed {
        Failed(match e {
            Fmi2Error::Discard => "fmi2Discard".into(),
            Fmi2Error::Error => "fmi2Error".into(),
            Fmi2Error::Fatal => "fmi2Fatal".into(),
            other => other.to_string(),
        })
    }
}

impl From<Fmi3Error> for Failed {
    fn from(e: Fmi3Error) -> Failed {
        Failed(match e {
            Fmi3Error::Discard => "fmi3Discard".into(),
            Fmi3Error::Error => "fmi3Error".into(),
            Fmi3Error::Fatal => "fmi3Fatal".into(),
        })
    }
}

/// The FMI 2.0 name of a call, or its FMI 3.0 name for an FMI 3.0 slave.
fn call_name(instance: &Instance, fmi2: &'static str, fmi3: &'static str) -> &'static str {
    match instance {
        Instance::Fmi2(_) => fmi2,
        Instance::Fmi3(..) => fmi3,
    }
}

impl Slave {
    pub fn name(&self) -> &str {
        &self.fmu.component
    }

    fn fail(&self, call: &str, time: f64, e: Failed) -> MasterError {
        MasterError::FmiCall {
            component: self.fmu.component.clone(),
            call: call.to_string(),
            time,
            status: e.0,
            messages: take_messages(match self.instance {
                Instance::Fmi2(_) => &self.fmu.component,
                Instance::Fmi3(..) => FMI3_MESSAGES,
            }),
        }
    }

    /// `r` as the master's result of the call named `fmi2` / `fmi3`.
    fn check<E: Into<Failed>, R>(
        &self,
        r: Result<R, E>,
        (fmi2, fmi3): (&'static str, &'static str),
        t: f64,
    ) -> Result<(), MasterError> {
        r.map(|_| ())
            .map_err(|e| self.fail(call_name(&self.instance, fmi2, fmi3), t, e.into()))
    }

    /// A call without values on either version: `v2` on an FMI 2.0
    /// instance, `v3` on an FMI 3.0 one.
    fn call(
        &mut self,
        call: (&'static str, &'static str),
        t: f64,
        v2: impl FnOnce(&mut InstanceCS) -> Result<(), Fmi2Error>,
        v3: impl FnOnce(&mut InstanceCS3) -> Result<(), Fmi3Error>,
    ) -> Result<(), MasterError> {
        let r: Result<(), Failed> = match &mut self.instance {
            Instance::Fmi2(i) => v2(i).map_err(Failed::from),
            Instance::Fmi3(i, _) => v3(i).map_err(Failed::from),
        };
        self.check(r, call, t)
    }

    /// fmi2SetupExperiment + fmi2EnterInitializationMode (fmi3EnterInitializationMode).
    pub fn enter_initialization(&mut self, start: f64, stop: f64) -> Result<(), MasterError> {
        self.call(
            (
                "fmi2SetupExperiment/fmi2EnterInitializationMode",
                "fmi3EnterInitializationMode",
            ),
            start,
            |i| FmiInstance::enter_initialization_mode(i, None, start, Some(stop)).map(|_| ()),
            |i| Common3::enter_initialization_mode(i, None, start, Some(stop)).map(|_| ()),
        )
    }

    pub fn exit_initialization(&mut self, t: f64) -> Result<(), MasterError> {
        self.call(
            ("fmi2ExitInitializationMode", "fmi3ExitInitializationMode"),
            t,
            |i| FmiInstance::exit_initialization_mode(i).map(|_| ()),
            |i| Common3::exit_initialization_mode(i).map(|_| ()),
        )
    }

    pub fn terminate(&mut self, t: f64) -> Result<(), MasterError> {
        self.call(
            ("fmi2Terminate", "fmi3Terminate"),
            t,
            |i| FmiInstance::terminate(i).map(|_| ()),
            |i| Common3::terminate(i).map(|_| ()),
        )
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64], t: f64) -> Result<(), MasterError> {
        const CALL: (&str, &str) = ("fmi2SetReal", "fmi3SetFloat64");
        let t0 = Instant::now();
        let r: Result<(), Failed> = match &mut self.instance {
            Instance::Fmi2(i) => i.set_real(vrs, values).map(|_| ()).map_err(Failed::from),
            Instance::Fmi3(i, a) => {
                let (arrays, all) = a.whole(vrs, values);
                i.set_float64(&arrays, &all)
                    .map(|_| ())
                    .map_err(Failed::from)
            }
        };
        self.timing.set += t0.elapsed();
        self.timing.set_calls += 1;
        self.check(r, CALL, t)
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64], t: f64) -> Result<(), MasterError> {
        const CALL: (&str, &str) = ("fmi2GetReal", "fmi3GetFloat64");
        let t0 = Instant::now();
        let r: Result<(), Failed> = match &mut self.instance {
            Instance::Fmi2(i) => i.get_real(vrs, values).map(|_| ()).map_err(Failed::from),
            Instance::Fmi3(i, a) => {
                let (arrays, at) = a.locate(VarType::Real, vrs);
                let offsets: Vec<usize> = arrays
                    .iter()
                    .scan(0, |o, vr3| {
                        let here = *o;
                        *o += a.real[vr3].len();
                        Some(here)
                    })
                    .collect();
                let n = arrays.iter().map(|vr3| a.real[vr3].len()).sum();
                let mut all = vec![0.0; n];
                let r = i.get_float64(&arrays, &mut all);
                for (v, &(k, e)) in values.iter_mut().zip(&at) {
                    *v = all[offsets[k] + e];
                }
                r.map(|_| ()).map_err(Failed::from)
            }
        };
        self.timing.get += t0.elapsed();
        self.timing.get_calls += 1;
        self.check(r, CALL, t)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32], t: f64) -> Result<(), MasterError> {
        const CALL: (&str, &str) = ("fmi2SetInteger", "fmi3SetInt32");
        let r: Result<(), Failed> = match &mut self.instance {
            Instance::Fmi2(i) => i.set_integer(vrs, values).map(|_| ()).map_err(Failed::from),
            Instance::Fmi3(i, a) => {
                let (arrays, all) = a.whole(vrs, values);
                i.set_int32(&arrays, &all).map(|_| ()).map_err(Failed::from)
            }
        };
        self.check(r, CALL, t)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32], t: f64) -> Result<(), MasterError> {
        const CALL: (&str, &str) = ("fmi2SetBoolean", "fmi3SetBoolean");
        let r: Result<(), Failed> = match &mut self.instance {
            Instance::Fmi2(i) => i.set_boolean(vrs, values).map(|_| ()).map_err(Failed::from),
            Instance::Fmi3(i, a) => {
                let values: Vec<bool> = values.iter().map(|&v| v != 0).collect();
                let (arrays, all) = a.whole(vrs, &values);
                i.set_boolean(&arrays, &all)
                    .map(|_| ())
                    .map_err(Failed::from)
            }
        };
        self.check(r, CALL, t)
    }

    /// Keeps the wall time of each of the next `calls` doSteps, preallocated
    /// so that the loop does not allocate.
    pub fn record_latencies(&mut self, calls: usize) {
        self.latencies = Vec::with_capacity(calls);
    }

    /// fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true), or fmi3DoStep.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), MasterError> {
        let t0 = Instant::now();
        let r: Result<(), Failed> = match &mut self.instance {
            Instance::Fmi2(i) => i.do_step(t, h, true).map(|_| ()).map_err(Failed::from),
            Instance::Fmi3(i, _) => {
                let (mut event, mut terminate, mut early, mut last) = (false, false, false, t);
                CoSimulation3::do_step(
                    &mut **i,
                    t,
                    h,
                    true,
                    &mut event,
                    &mut terminate,
                    &mut early,
                    &mut last,
                )
                .map(|_| ())
                .map_err(Failed::from)
            }
        };
        let dt = t0.elapsed();
        self.timing.do_step += dt;
        self.timing.do_step_calls += 1;
        if self.latencies.len() < self.latencies.capacity() {
            self.latencies
                .push(dt.as_nanos().min(u32::MAX as u128) as u32);
        }
        self.check(r, ("fmi2DoStep", "fmi3DoStep"), t)
    }
}

/// Where the messages of FMI 3.0 instances are kept: the `fmi` crate's FMI
/// 3.0 logger passes the category, not the instance name.
const FMI3_MESSAGES: &str = "(FMI 3.0)";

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
        // fmi-sys's FMI 2.0 logger (module "logger", target the instance)
        // or the fmi crate's FMI 3.0 one (module "fmu", target the category).
        let fmi3 = record.module_path() == Some("fmu");
        if !(fmi3 || record.module_path() == Some("logger")) || !self.enabled(record.metadata()) {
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
            let key = if fmi3 { FMI3_MESSAGES } else { record.target() };
            let v = map.entry(key.to_string()).or_default();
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
