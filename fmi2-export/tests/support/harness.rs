// A minimal master for the tests: callbacks with a recording logger, and a
// thin safe wrapper over the exported fmi2* functions of the including crate
// (which must `include!` exports.rs before this file).

use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

use fmi2_export::types::*;

#[derive(Clone, Debug)]
pub struct Message {
    pub status: fmi2Status,
    pub category: String,
    pub text: String,
    pub instance: String,
}

#[derive(Default)]
pub struct Recorder {
    pub messages: Mutex<Vec<Message>>,
}

impl Recorder {
    pub fn take(&self) -> Vec<Message> {
        std::mem::take(&mut *self.messages.lock().unwrap())
    }
}

/// The logger a master gives. FMI declares it variadic; Rust cannot define a
/// variadic function on stable, so this one takes the single variadic argument
/// the export layer passes (the text for "%s") as a sixth fixed parameter.
/// Under the x86-64 System V ABI a variadic call passes these six
/// integer-class arguments in the same registers as a non-variadic one (it
/// only sets %al as well, which this callee ignores), so the cast below is
/// sound on the platform the FMUs are built for. The C-level test in xtask
/// exercises a real variadic C logger.
extern "C" fn record(
    env: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    text: *const c_char,
) {
    let s = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    assert_eq!(
        s(format),
        "%s",
        "the message must be passed as \"%s\" + argument"
    );
    let recorder = unsafe { &*(env as *const Recorder) };
    recorder.messages.lock().unwrap().push(Message {
        status,
        category: s(category),
        text: s(text),
        instance: s(instance),
    });
}

pub fn callbacks(recorder: &Recorder) -> fmi2CallbackFunctions {
    type Fixed = extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        *const c_char,
    );
    type Variadic = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    );
    // SAFETY: see `record`.
    let logger = unsafe { std::mem::transmute::<Fixed, Variadic>(record as Fixed) };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: recorder as *const Recorder as *mut c_void,
    }
}

pub fn guid() -> String {
    fmi2_export::guid::guid(<crate::FmuModel as fmi2_export::Model>::info()).unwrap()
}

/// One instance with its recorder; frees itself on drop.
pub struct Fmu {
    pub c: fmi2Component,
    pub recorder: Box<Recorder>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

pub use fmi2_export::types::fmi2Status::{
    fmi2Discard as DISCARD, fmi2Error as ERROR, fmi2Fatal as FATAL, fmi2OK as OK,
};

impl Fmu {
    pub fn try_new(
        name: &str,
        fmu_type: fmi2Type,
        guid: &str,
        logging_on: bool,
    ) -> Result<Fmu, Vec<Message>> {
        let recorder = Box::new(Recorder::default());
        let cb = Box::new(callbacks(&recorder));
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid).unwrap();
        let c = unsafe {
            crate::fmi2Instantiate(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                c"file:///tmp/resources".as_ptr(),
                &*cb,
                fmi2False,
                logging_on as fmi2Boolean,
            )
        };
        if c.is_null() {
            Err(recorder.take())
        } else {
            Ok(Fmu {
                c,
                recorder,
                _callbacks: cb,
            })
        }
    }

    pub fn new() -> Fmu {
        Fmu::try_new("test", fmi2CoSimulation, &guid(), false).expect("instantiate")
    }

    /// Instantiated, set up from t0 without stop time, initialised.
    pub fn initialized(t0: f64) -> Fmu {
        let f = Fmu::new();
        assert_eq!(f.setup(t0, None), OK);
        assert_eq!(unsafe { crate::fmi2EnterInitializationMode(f.c) }, OK);
        assert_eq!(unsafe { crate::fmi2ExitInitializationMode(f.c) }, OK);
        f
    }

    pub fn setup(&self, t0: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            crate::fmi2SetupExperiment(
                self.c,
                fmi2False,
                0.0,
                t0,
                stop.is_some() as fmi2Boolean,
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { crate::fmi2DoStep(self.c, t, h, fmi2True) }
    }

    pub fn get_real(&self, vr: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vr.len()];
        let s = unsafe { crate::fmi2GetReal(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out)
    }

    pub fn real(&self, vr: u32) -> f64 {
        let (s, v) = self.get_real(&[vr]);
        assert_eq!(s, OK, "{:?}", self.recorder.take());
        v[0]
    }

    pub fn set_real(&self, vr: &[u32], v: &[f64]) -> fmi2Status {
        unsafe { crate::fmi2SetReal(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }

    pub fn set_integer(&self, vr: &[u32], v: &[i32]) -> fmi2Status {
        unsafe { crate::fmi2SetInteger(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }

    pub fn get_integer(&self, vr: &[u32]) -> (fmi2Status, Vec<i32>) {
        let mut out = vec![-1; vr.len()];
        let s = unsafe { crate::fmi2GetInteger(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out)
    }

    pub fn get_boolean(&self, vr: &[u32]) -> (fmi2Status, Vec<i32>) {
        let mut out = vec![-1; vr.len()];
        let s = unsafe { crate::fmi2GetBoolean(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out)
    }

    pub fn set_boolean(&self, vr: &[u32], v: &[i32]) -> fmi2Status {
        unsafe { crate::fmi2SetBoolean(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }

    /// All Real, Integer and Boolean values, bit patterns for exact comparison.
    pub fn snapshot_bits(&self, n_real: usize) -> (Vec<u64>, Vec<i32>, Vec<i32>) {
        let vr: Vec<u32> = (0..n_real as u32).collect();
        let (s, r) = self.get_real(&vr);
        assert_eq!(s, OK);
        let (s, i) = self.get_integer(&[0, 1]);
        assert_eq!(s, OK);
        let (s, b) = self.get_boolean(&[0, 1]);
        assert_eq!(s, OK);
        (r.iter().map(|x| x.to_bits()).collect(), i, b)
    }

    pub fn last_successful_time(&self) -> (fmi2Status, f64) {
        let mut t = f64::NAN;
        let s = unsafe { crate::fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut t) };
        (s, t)
    }

    /// Asserts that the last calls logged an error whose text contains `needle`.
    /// A message containing `needle` was logged, whatever its status.
    pub fn expect_message(&self, needle: &str) {
        let msgs = self.recorder.take();
        assert!(
            msgs.iter().any(|m| m.text.contains(needle)),
            "expected a message containing {needle:?}, got {msgs:#?}"
        );
    }

    pub fn expect_error(&self, needle: &str) {
        let msgs = self.recorder.take();
        assert!(
            msgs.iter().any(|m| m.status == fmi2Status::fmi2Error
                && m.category == "logStatusError"
                && m.text.contains(needle)),
            "expected an error containing {needle:?}, got {msgs:#?}"
        );
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { crate::fmi2FreeInstance(self.c) }
    }
}
