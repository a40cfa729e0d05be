//! The FMI 3.0 side of the suite: the C types and the functions the 3.0
//! driver calls (transcribed from `fmi3FunctionTypes.h` of the FMI 3.0
//! standard, not imported from `fmi2-export`), the two FMI 3.0 libraries
//! (`target/release/lib<id>_fmi3.so`, built from `fmu-plant/fmi3` and
//! `fmu-controller/fmi3`) with their `modelDescription/3.0/<id>.xml`, and an
//! instance wrapper with a recording `fmi3LogMessageCallback`.
//!
//! The build and the environment variables are those of [`crate::fmus`]:
//! `AIAUV_CONFORMANCE_NO_BUILD=1` builds nothing, `AIAUV_CONFORMANCE_LIB_DIR`
//! loads `DIR/lib<id>_fmi3.so` (the glibc 2.17 builds of `cargo xtask
//! package-fmu`).

// The FMU-state methods hand the state pointer to the FMU, whose job is to
// check it; this crate never dereferences it.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use std::ffi::{CStr, CString, c_char, c_void};
use std::path::PathBuf;
use std::ptr::{null, null_mut};
use std::sync::{Mutex, OnceLock};

use libloading::Library;
use quick_xml::Reader;
use quick_xml::events::Event;

use crate::fmus::{lib_dir, library_and_description};
use crate::md::attributes;

pub type Instance3 = *mut c_void;
pub type State3 = *mut c_void;
pub type Status = i32;
pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;

pub type LogMessage = unsafe extern "C" fn(*mut c_void, Status, *const c_char, *const c_char);
pub type Instantiate = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    bool,
    bool,
    bool,
    bool,
    *const u32,
    usize,
    *mut c_void,
    Option<LogMessage>,
    *const c_void,
) -> Instance3;
pub type FreeInstance = unsafe extern "C" fn(Instance3);
pub type EnterInit = unsafe extern "C" fn(Instance3, bool, f64, f64, bool, f64) -> Status;
pub type Plain = unsafe extern "C" fn(Instance3) -> Status;
pub type GetF64 = unsafe extern "C" fn(Instance3, *const u32, usize, *mut f64, usize) -> Status;
pub type SetF64 = unsafe extern "C" fn(Instance3, *const u32, usize, *const f64, usize) -> Status;
pub type GetI32 = unsafe extern "C" fn(Instance3, *const u32, usize, *mut i32, usize) -> Status;
pub type SetI32 = unsafe extern "C" fn(Instance3, *const u32, usize, *const i32, usize) -> Status;
pub type GetF32 = unsafe extern "C" fn(Instance3, *const u32, usize, *mut f32, usize) -> Status;
pub type DoStep = unsafe extern "C" fn(
    Instance3,
    f64,
    f64,
    bool,
    *mut bool,
    *mut bool,
    *mut bool,
    *mut f64,
) -> Status;
pub type SetDebugLogging =
    unsafe extern "C" fn(Instance3, bool, usize, *const *const c_char) -> Status;
pub type GetState = unsafe extern "C" fn(Instance3, *mut State3) -> Status;
pub type SetState = unsafe extern "C" fn(Instance3, State3) -> Status;
pub type StateSize = unsafe extern "C" fn(Instance3, State3, *mut usize) -> Status;
pub type Serialize = unsafe extern "C" fn(Instance3, State3, *mut u8, usize) -> Status;
pub type Deserialize = unsafe extern "C" fn(Instance3, *const u8, usize, *mut State3) -> Status;
pub type UpdateDiscreteStates = unsafe extern "C" fn(
    Instance3,
    *mut bool,
    *mut bool,
    *mut bool,
    *mut bool,
    *mut bool,
    *mut f64,
) -> Status;

/// The functions of one library the driver calls.
pub struct Api3 {
    _lib: Library,
    pub instantiate: Instantiate,
    pub free_instance: FreeInstance,
    pub enter_initialization_mode: EnterInit,
    pub exit_initialization_mode: Plain,
    pub terminate: Plain,
    pub reset: Plain,
    pub enter_event_mode: Plain,
    pub enter_step_mode: Plain,
    pub get_float64: GetF64,
    pub set_float64: SetF64,
    pub get_int32: GetI32,
    pub set_int32: SetI32,
    pub get_float32: GetF32,
    pub do_step: DoStep,
    pub set_debug_logging: SetDebugLogging,
    pub get_fmu_state: GetState,
    pub set_fmu_state: SetState,
    pub free_fmu_state: GetState,
    pub serialized_fmu_state_size: StateSize,
    pub serialize_fmu_state: Serialize,
    pub deserialize_fmu_state: Deserialize,
    pub update_discrete_states: UpdateDiscreteStates,
}

impl Api3 {
    pub fn load(path: &std::path::Path) -> Result<Api3, String> {
        // SAFETY: loading runs the library's initialisers, as any master does.
        let lib = unsafe { Library::new(path) }.map_err(|e| format!("{}: {e}", path.display()))?;
        macro_rules! sym {
            ($name:literal) => {
                // SAFETY: the symbol has the standard's type (fmi3FunctionTypes.h).
                *unsafe { lib.get(concat!($name, "\0").as_bytes()) }
                    .map_err(|e| format!("{}: {}: {e}", path.display(), $name))?
            };
        }
        Ok(Api3 {
            instantiate: sym!("fmi3InstantiateCoSimulation"),
            free_instance: sym!("fmi3FreeInstance"),
            enter_initialization_mode: sym!("fmi3EnterInitializationMode"),
            exit_initialization_mode: sym!("fmi3ExitInitializationMode"),
            terminate: sym!("fmi3Terminate"),
            reset: sym!("fmi3Reset"),
            enter_event_mode: sym!("fmi3EnterEventMode"),
            enter_step_mode: sym!("fmi3EnterStepMode"),
            get_float64: sym!("fmi3GetFloat64"),
            set_float64: sym!("fmi3SetFloat64"),
            get_int32: sym!("fmi3GetInt32"),
            set_int32: sym!("fmi3SetInt32"),
            get_float32: sym!("fmi3GetFloat32"),
            do_step: sym!("fmi3DoStep"),
            set_debug_logging: sym!("fmi3SetDebugLogging"),
            get_fmu_state: sym!("fmi3GetFMUState"),
            set_fmu_state: sym!("fmi3SetFMUState"),
            free_fmu_state: sym!("fmi3FreeFMUState"),
            serialized_fmu_state_size: sym!("fmi3SerializedFMUStateSize"),
            serialize_fmu_state: sym!("fmi3SerializeFMUState"),
            deserialize_fmu_state: sym!("fmi3DeserializeFMUState"),
            update_discrete_states: sym!("fmi3UpdateDiscreteStates"),
            _lib: lib,
        })
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type3 {
    Float64,
    Int32,
    Boolean,
}

/// One FMI 3.0 variable (an array when `size` > 1 or it has a Dimension).
#[derive(Clone, Debug)]
pub struct Var3 {
    pub name: String,
    pub vr: u32,
    pub ty: Type3,
    pub causality: String,
    pub variability: String,
    pub size: usize,
    pub start: Vec<String>,
}

pub struct Md3 {
    pub token: String,
    /// The token as a C string.
    pub token_c: CString,
    pub vars: Vec<Var3>,
}

impl Md3 {
    pub fn parse(xml: &str) -> Result<Md3, String> {
        let mut reader = Reader::from_str(xml);
        let mut token = None;
        let mut vars: Vec<Var3> = Vec::new();
        let mut open = false;
        loop {
            let (e, empty) = match reader.read_event().map_err(|e| e.to_string())? {
                Event::Start(e) => (e, false),
                Event::Empty(e) => (e, true),
                Event::End(e) => {
                    if matches!(e.name().as_ref(), "Float64" | "Int32" | "Boolean") {
                        open = false;
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let a = attributes(&e)?;
            let ty = match e.name().as_ref() {
                "fmiModelDescription" => {
                    token = a.get("instantiationToken").cloned();
                    continue;
                }
                "Dimension" if open => {
                    let n: usize = a
                        .get("start")
                        .ok_or("a Dimension without start")?
                        .parse()
                        .map_err(|e| format!("Dimension start: {e}"))?;
                    let v = vars.last_mut().expect("open variable");
                    v.size = if v.size == 0 { n } else { v.size * n };
                    continue;
                }
                "Float64" => Type3::Float64,
                "Int32" => Type3::Int32,
                "Boolean" => Type3::Boolean,
                _ => continue,
            };
            let get = |k: &str| a.get(k).cloned();
            vars.push(Var3 {
                name: get("name").ok_or("a variable without name")?,
                vr: get("valueReference")
                    .ok_or("a variable without valueReference")?
                    .parse()
                    .map_err(|e| format!("valueReference: {e}"))?,
                ty,
                causality: get("causality").unwrap_or_else(|| "local".into()),
                variability: get("variability").unwrap_or_else(|| "continuous".into()),
                size: 0,
                start: get("start")
                    .map(|s| s.split_whitespace().map(String::from).collect())
                    .unwrap_or_default(),
            });
            open = !empty;
        }
        for v in &mut vars {
            v.size = v.size.max(1);
        }
        let token: String = token.ok_or("no instantiationToken")?;
        Ok(Md3 {
            token_c: CString::new(token.as_str()).map_err(|e| e.to_string())?,
            token,
            vars,
        })
    }

    pub fn var(&self, name: &str) -> &Var3 {
        self.vars
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no FMI 3.0 variable {name}"))
    }

    /// The Float64 variables of `causality`.
    pub fn float64(&self, causality: &str) -> Vec<&Var3> {
        self.vars
            .iter()
            .filter(|v| v.ty == Type3::Float64 && v.causality == causality)
            .collect()
    }
}

pub struct Fmu3 {
    pub id: &'static str,
    pub so: PathBuf,
    pub md: Md3,
    pub api: Api3,
}

/// (cargo package, modelIdentifier) of the FMI 3.0 FMUs.
pub const FMU3_CRATES: [(&str, &str); 2] = [
    ("fmu-plant-fmi3", "aiauv_plant"),
    ("fmu-controller-fmi3", "aiauv_controller"),
];

fn load() -> Result<Vec<Fmu3>, String> {
    let lib_dir = lib_dir(&FMU3_CRATES.map(|(package, _)| package))?;
    let mut out = Vec::new();
    for (package, id) in FMU3_CRATES {
        let (so, xml_path, xml) = library_and_description(
            lib_dir.join(format!("lib{id}_fmi3.so")),
            &format!("cargo build --release -p {package}"),
            &format!("modelDescription/3.0/{id}.xml"),
        )?;
        let md = Md3::parse(&xml).map_err(|e| format!("{}: {e}", xml_path.display()))?;
        let api = Api3::load(&so)?;
        out.push(Fmu3 { id, so, md, api });
    }
    Ok(out)
}

/// Both FMI 3.0 FMUs, built, loaded and described (once per process).
pub fn fmus3() -> &'static [Fmu3] {
    static FMUS: OnceLock<Result<Vec<Fmu3>, String>> = OnceLock::new();
    match FMUS.get_or_init(load) {
        Ok(f) => f,
        Err(e) => panic!("cannot load the FMI 3.0 FMUs under test: {e}"),
    }
}

/// What the FMU logged through its `fmi3LogMessageCallback`.
#[derive(Default)]
pub struct Log3 {
    pub messages: Mutex<Vec<(Status, String, String)>>,
}

impl Log3 {
    pub fn take(&self) -> Vec<(Status, String, String)> {
        std::mem::take(&mut *self.messages.lock().unwrap())
    }
}

unsafe extern "C" fn log_message(
    env: *mut c_void,
    status: Status,
    category: *const c_char,
    message: *const c_char,
) {
    let text = |p: *const c_char| {
        if p.is_null() {
            "<NULL>".to_string()
        } else {
            // SAFETY: a NUL-terminated string (FMI 3.0 contract).
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    // SAFETY: env is the Log3 the instance was created with (alive as long).
    let log = unsafe { &*env.cast::<Log3>() };
    let (category, message) = (text(category), text(message));
    if std::env::var_os("AIAUV_CONFORMANCE_ECHO").is_some() {
        eprintln!("[{status}] {category}: {message}");
    }
    log.messages
        .lock()
        .unwrap()
        .push((status, category, message));
}

/// The arguments of fmi3InstantiateCoSimulation a test varies (the
/// intermediate-update callback is always NULL).
pub struct Args3<'a> {
    pub name: Option<&'a CStr>,
    pub token: Option<&'a CStr>,
    pub resource: Option<&'a CStr>,
    pub visible: bool,
    pub logging_on: bool,
    pub event_mode_used: bool,
    pub early_return_allowed: bool,
    pub required: Vec<u32>,
    /// A logMessage callback (else NULL).
    pub logger: bool,
}

impl<'a> Args3<'a> {
    /// A well-behaved master's: this FMU's token, no resources, no flags.
    pub fn new(fmu: &'a Fmu3, name: &'a CStr) -> Args3<'a> {
        Args3 {
            name: Some(name),
            token: Some(fmu.md.token_c.as_c_str()),
            resource: None,
            visible: false,
            logging_on: false,
            event_mode_used: false,
            early_return_allowed: false,
            required: Vec::new(),
            logger: true,
        }
    }
}

/// One FMI 3.0 Co-Simulation instance; fmi3FreeInstance on drop.
pub struct Inst3 {
    pub fmu: &'static Fmu3,
    pub c: Instance3,
    pub log: Box<Log3>,
}

// SAFETY: calls on one instance never overlap (ownership).
unsafe impl Send for Inst3 {}

impl Inst3 {
    /// fmi3InstantiateCoSimulation as a well-behaved master calls it.
    pub fn new(fmu: &'static Fmu3) -> Inst3 {
        let name = CString::new("conformance3").unwrap();
        Inst3::with(fmu, &Args3::new(fmu, &name)).unwrap_or_else(|log| {
            panic!(
                "{}: fmi3InstantiateCoSimulation returned NULL: {log:?}",
                fmu.id
            )
        })
    }

    /// fmi3InstantiateCoSimulation with `args`; the messages of a refusal
    /// (NULL) as the error.
    pub fn with(fmu: &'static Fmu3, args: &Args3) -> Result<Inst3, Vec<(Status, String, String)>> {
        let log = Box::<Log3>::default();
        let env = std::ptr::from_ref::<Log3>(&log).cast_mut().cast::<c_void>();
        let opt = |s: Option<&CStr>| s.map_or(null(), CStr::as_ptr);
        // SAFETY: strings NUL-terminated or NULL, `required` as long as passed,
        // the environment outlives the instance.
        let c = unsafe {
            (fmu.api.instantiate)(
                opt(args.name),
                opt(args.token),
                opt(args.resource),
                args.visible,
                args.logging_on,
                args.event_mode_used,
                args.early_return_allowed,
                if args.required.is_empty() {
                    null()
                } else {
                    args.required.as_ptr()
                },
                args.required.len(),
                env,
                if args.logger { Some(log_message) } else { None },
                null(),
            )
        };
        if c.is_null() {
            Err(log.take())
        } else {
            Ok(Inst3 { fmu, c, log })
        }
    }

    /// fmi3EnterInitializationMode(start 0, no stop time).
    pub fn enter_init(&mut self) -> Status {
        // SAFETY: a live instance.
        unsafe { (self.fmu.api.enter_initialization_mode)(self.c, false, 0.0, 0.0, false, 0.0) }
    }

    pub fn exit_init(&mut self) -> Status {
        // SAFETY: a live instance.
        unsafe { (self.fmu.api.exit_initialization_mode)(self.c) }
    }

    /// Instantiated -> Step Mode, asserting fmi3OK.
    pub fn up(fmu: &'static Fmu3) -> Inst3 {
        let mut i = Inst3::new(fmu);
        assert_eq!(i.enter_init(), OK, "{}: {:?}", fmu.id, i.log.take());
        assert_eq!(i.exit_init(), OK, "{}: {:?}", fmu.id, i.log.take());
        i
    }

    pub fn get_f64(&mut self, vrs: &[u32], n: usize) -> (Status, Vec<f64>) {
        let mut out = vec![0.0; n];
        // SAFETY: arrays of the lengths passed.
        let s = unsafe {
            (self.fmu.api.get_float64)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n)
        };
        (s, out)
    }

    pub fn set_f64(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        // SAFETY: arrays of the lengths passed.
        unsafe {
            (self.fmu.api.set_float64)(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }

    /// fmi3DoStep(t, h) and its lastSuccessfulTime.
    pub fn step(&mut self, t: f64, h: f64) -> (Status, f64) {
        let (mut ev, mut term, mut early, mut last) = (true, true, true, f64::NAN);
        // SAFETY: valid output pointers.
        let s = unsafe {
            (self.fmu.api.do_step)(
                self.c, t, h, false, &mut ev, &mut term, &mut early, &mut last,
            )
        };
        (s, last)
    }

    /// The bits of every Float64 output (one fmi3GetFloat64 of all of them).
    pub fn outputs(&mut self) -> Vec<u64> {
        let outs = self.fmu.md.float64("output");
        let vrs: Vec<u32> = outs.iter().map(|v| v.vr).collect();
        let n = outs.iter().map(|v| v.size).sum();
        let (s, values) = self.get_f64(&vrs, n);
        assert_eq!(s, OK, "{}: {:?}", self.fmu.id, self.log.take());
        values.iter().map(|v| v.to_bits()).collect()
    }

    /// Sets every Float64 input to a value of step `k` (small, varied), so
    /// that the dynamics and the controller move.
    pub fn drive(&mut self, k: usize) {
        self.drive_scaled(k, 1.0);
    }

    /// As [`Inst3::drive`], the values times `scale` (instances differ).
    pub fn drive_scaled(&mut self, k: usize, scale: f64) {
        let ins = self.fmu.md.float64("input");
        let vrs: Vec<u32> = ins.iter().map(|v| v.vr).collect();
        let n: usize = ins.iter().map(|v| v.size).sum();
        let values: Vec<f64> = (0..n)
            .map(|i| scale * (0.05 * ((k * 7 + i * 13) % 17) as f64 / 17.0))
            .collect();
        let s = self.set_f64(&vrs, &values);
        assert_eq!(s, OK, "{}: {:?}", self.fmu.id, self.log.take());
    }

    /// `n` steps of `h` from `t0`, driven; the outputs after each.
    pub fn run(&mut self, t0: f64, h: f64, k0: usize, n: usize) -> Vec<Vec<u64>> {
        self.run_scaled(t0, h, k0, n, 1.0)
    }

    /// As [`Inst3::run`] with the inputs of [`Inst3::drive_scaled`].
    pub fn run_scaled(
        &mut self,
        t0: f64,
        h: f64,
        k0: usize,
        n: usize,
        scale: f64,
    ) -> Vec<Vec<u64>> {
        (0..n)
            .map(|k| {
                self.drive_scaled(k0 + k, scale);
                let (s, _) = self.step(t0 + k as f64 * h, h);
                assert_eq!(s, OK, "{}: {:?}", self.fmu.id, self.log.take());
                self.outputs()
            })
            .collect()
    }

    pub fn get_state(&mut self) -> State3 {
        let mut st = null_mut();
        // SAFETY: valid pointer.
        let s = unsafe { (self.fmu.api.get_fmu_state)(self.c, &mut st) };
        assert_eq!(s, OK, "{}: {:?}", self.fmu.id, self.log.take());
        st
    }

    pub fn free_state(&mut self, mut st: State3) {
        // SAFETY: a state of this instance.
        let s = unsafe { (self.fmu.api.free_fmu_state)(self.c, &mut st) };
        assert_eq!(s, OK, "{}: {:?}", self.fmu.id, self.log.take());
    }

    pub fn serialize(&mut self, st: State3) -> Vec<u8> {
        let mut size = 0;
        // SAFETY: valid pointers.
        let s = unsafe { (self.fmu.api.serialized_fmu_state_size)(self.c, st, &mut size) };
        assert_eq!(s, OK, "{}: {:?}", self.fmu.id, self.log.take());
        let mut buf = vec![0u8; size];
        // SAFETY: a buffer of `size` bytes.
        let s = unsafe { (self.fmu.api.serialize_fmu_state)(self.c, st, buf.as_mut_ptr(), size) };
        assert_eq!(s, OK, "{}: {:?}", self.fmu.id, self.log.take());
        buf
    }

    /// fmi3DeserializeFMUState of `bytes` into a new state. The bytes are
    /// copied into an allocation of exactly their length (NULL if empty), so
    /// that valgrind flags any read past the end.
    pub fn deserialize(&mut self, bytes: &[u8]) -> (Status, State3) {
        let exact: Box<[u8]> = bytes.into();
        let p = if exact.is_empty() {
            null()
        } else {
            exact.as_ptr()
        };
        let mut st = null_mut();
        // SAFETY: a buffer of exact.len() bytes, a valid out pointer.
        let s = unsafe { (self.fmu.api.deserialize_fmu_state)(self.c, p, exact.len(), &mut st) };
        (s, st)
    }

    /// Whether an error message that names `function` was logged (and clears the log).
    pub fn logged_error(&self, function: &str) -> bool {
        self.log
            .take()
            .iter()
            .any(|(s, _, m)| *s == ERROR && m.contains(function))
    }
}

impl Drop for Inst3 {
    fn drop(&mut self) {
        // SAFETY: the instance is live and freed once.
        unsafe { (self.fmu.api.free_instance)(self.c) };
    }
}
