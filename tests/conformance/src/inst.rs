//! A master's view of one FMU instance: the raw C calls with the pointers a
//! well-behaved master passes, plus the pieces every test needs (bring-up,
//! reading all outputs as bits, FMU state round trips). Tests that misuse
//! the API call `fmu.api` directly with `inst.c`.

// The FMU-state methods hand the state pointer to the FMU, whose job is to
// check it (the suite passes foreign and junk states on purpose); this crate
// never dereferences it.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

use crate::ffi::*;
use crate::fmus::Fmu;
use crate::logging::{Env, Recorder, callbacks};
use crate::md::BaseType;

/// One instance and its logger. Freed (fmi2FreeInstance, without
/// fmi2Terminate unless the test terminated it) on drop.
pub struct Instance {
    pub fmu: &'static Fmu,
    pub c: Component,
    pub log: Box<Recorder>,
    _env: Box<Env>,
}

// SAFETY: FMI 2.0 allows an instance to be used from any thread as long as
// calls on it do not overlap; `&mut`/ownership rules enforce that here.
unsafe impl Send for Instance {}

/// A resource location every master can produce: the workspace folder.
pub fn resource_uri() -> CString {
    CString::new(format!(
        "file://{}",
        crate::fmus::workspace_root().display()
    ))
    .unwrap()
}

impl Instance {
    /// fmi2Instantiate as a well-behaved master calls it; panics on NULL.
    pub fn new(fmu: &'static Fmu) -> Instance {
        Self::with(fmu, "conformance", Some(&resource_uri()), false)
    }

    pub fn with(
        fmu: &'static Fmu,
        name: &str,
        resource: Option<&CStr>,
        logging_on: bool,
    ) -> Instance {
        let log = Box::<Recorder>::default();
        let env = Env::new(&log);
        let cb = callbacks(&env);
        let name = CString::new(name).unwrap();
        let guid = CString::new(fmu.md.guid.as_str()).unwrap();
        // SAFETY: valid strings and callbacks; the FMU copies what it keeps.
        let c = unsafe {
            (fmu.api.instantiate)(
                name.as_ptr(),
                CO_SIMULATION,
                guid.as_ptr(),
                resource.map_or(null(), CStr::as_ptr),
                &cb,
                FALSE,
                if logging_on { TRUE } else { FALSE },
            )
        };
        assert!(
            !c.is_null(),
            "{}: fmi2Instantiate returned NULL: {:?}",
            fmu.id,
            log.texts()
        );
        Instance {
            fmu,
            c,
            log,
            _env: env,
        }
    }

    pub fn api(&self) -> &Api {
        &self.fmu.api
    }

    pub fn setup(&self, stop: Option<f64>) -> Status {
        let start = self.fmu.md.start_time;
        // SAFETY: a live instance (here and in every method below).
        unsafe {
            (self.api().setup_experiment)(
                self.c,
                FALSE,
                0.0,
                start,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn enter(&self) -> Status {
        unsafe { (self.api().enter_initialization_mode)(self.c) }
    }
    pub fn exit(&self) -> Status {
        unsafe { (self.api().exit_initialization_mode)(self.c) }
    }
    pub fn terminate(&self) -> Status {
        unsafe { (self.api().terminate)(self.c) }
    }
    pub fn reset(&self) -> Status {
        unsafe { (self.api().reset)(self.c) }
    }

    /// Setup (no stop time), enter and exit initialization mode; all must be OK.
    pub fn init(&self) {
        self.init_with(None, |_| {});
    }

    /// As [`Instance::init`] with a stop time and `set` run in initialization
    /// mode (parameters, start values).
    pub fn init_with(&self, stop: Option<f64>, set: impl FnOnce(&Instance)) {
        assert_eq!(
            self.setup(stop),
            OK,
            "{}: setup {:?}",
            self.fmu.id,
            self.log.texts()
        );
        assert_eq!(
            self.enter(),
            OK,
            "{}: enter {:?}",
            self.fmu.id,
            self.log.texts()
        );
        set(self);
        assert_eq!(
            self.exit(),
            OK,
            "{}: exit {:?}",
            self.fmu.id,
            self.log.texts()
        );
    }

    pub fn get_reals(&self, vrs: &[u32]) -> (Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        let s = unsafe { (self.api().get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }

    pub fn set_reals(&self, vrs: &[u32], values: &[f64]) -> Status {
        assert_eq!(vrs.len(), values.len());
        unsafe { (self.api().set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn get_integers(&self, vrs: &[u32]) -> (Status, Vec<i32>) {
        let mut out = vec![i32::MIN; vrs.len()];
        let s =
            unsafe { (self.api().get_integer)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }

    pub fn set_integers(&self, vrs: &[u32], values: &[i32]) -> Status {
        unsafe { (self.api().set_integer)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn set_real(&self, name: &str, value: f64) -> Status {
        let v = self.fmu.md.by_name(name);
        assert_eq!(v.base, BaseType::Real, "{name}");
        self.set_reals(&[v.value_reference], &[value])
    }

    pub fn get_real(&self, name: &str) -> (Status, f64) {
        let v = self.fmu.md.by_name(name);
        let (s, x) = self.get_reals(&[v.value_reference]);
        (s, x[0])
    }

    pub fn do_step(&self, t: f64, h: f64) -> Status {
        unsafe { (self.api().do_step)(self.c, t, h, FALSE) }
    }

    pub fn last_successful_time(&self) -> (Status, f64) {
        let mut t = f64::NAN;
        let s = unsafe { (self.api().get_real_status)(self.c, LAST_SUCCESSFUL_TIME, &mut t) };
        (s, t)
    }

    /// Every Real variable, as bits (so that -0.0, NaN payloads and the last
    /// ulp all count), and the status of the read.
    pub fn all_real_bits(&self) -> (Status, Vec<u64>) {
        let (s, v) = self.get_reals(&self.fmu.md.all_real_vrs());
        (s, v.into_iter().map(f64::to_bits).collect())
    }

    pub fn output_bits(&self) -> Vec<u64> {
        let (s, v) = self.get_reals(&self.fmu.md.output_vrs());
        assert_eq!(
            s,
            OK,
            "{}: GetReal of the outputs: {:?}",
            self.fmu.id,
            self.log.texts()
        );
        v.into_iter().map(f64::to_bits).collect()
    }

    pub fn get_state(&self) -> FmuState {
        let mut s: FmuState = null_mut();
        let st = unsafe { (self.api().get_fmu_state)(self.c, &mut s) };
        assert_eq!(
            st,
            OK,
            "{}: GetFMUstate {:?}",
            self.fmu.id,
            self.log.texts()
        );
        assert!(!s.is_null());
        s
    }

    pub fn set_state(&self, s: FmuState) -> Status {
        unsafe { (self.api().set_fmu_state)(self.c, s) }
    }

    pub fn free_state(&self, mut s: FmuState) {
        let st = unsafe { (self.api().free_fmu_state)(self.c, &mut s) };
        assert_eq!(
            st,
            OK,
            "{}: FreeFMUstate {:?}",
            self.fmu.id,
            self.log.texts()
        );
        assert!(s.is_null(), "fmi2FreeFMUstate must set *FMUstate to NULL");
    }

    pub fn serialize(&self, s: FmuState) -> Vec<u8> {
        let mut size = usize::MAX;
        let st = unsafe { (self.api().serialized_fmu_state_size)(self.c, s, &mut size) };
        assert_eq!(
            st,
            OK,
            "{}: SerializedFMUstateSize {:?}",
            self.fmu.id,
            self.log.texts()
        );
        let mut bytes = vec![0u8; size];
        let st =
            unsafe { (self.api().serialize_fmu_state)(self.c, s, bytes.as_mut_ptr().cast(), size) };
        assert_eq!(
            st,
            OK,
            "{}: SerializeFMUstate {:?}",
            self.fmu.id,
            self.log.texts()
        );
        bytes
    }

    /// fmi2DeSerializeFMUstate into a new state. The bytes are copied into an
    /// allocation of exactly their length, so that valgrind flags any read past
    /// the end.
    pub fn deserialize(&self, bytes: &[u8]) -> (Status, FmuState) {
        let exact: Box<[u8]> = bytes.into();
        let mut s: FmuState = null_mut();
        let st = unsafe {
            (self.api().de_serialize_fmu_state)(
                self.c,
                if exact.is_empty() {
                    null()
                } else {
                    exact.as_ptr().cast()
                },
                exact.len(),
                &mut s,
            )
        };
        (st, s)
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if !self.c.is_null() {
            // SAFETY: the component is live and freed exactly once.
            unsafe { (self.fmu.api.free_instance)(self.c) };
        }
    }
}

/// Inputs a master can feed for stepping, derived from the XML: every Real
/// input at its start value plus a slow sinusoid whose amplitude depends on
/// the unit (a few N of thrust, a fraction of a N.m of joint torque, a few cm
/// or hundredths of a radian of measurement): enough to make every output
/// move, far from any limit, so both FMUs step with fmi2OK for many seconds.
pub struct Drive {
    pub vrs: Vec<u32>,
    start: Vec<f64>,
    amplitude: Vec<f64>,
}

impl Drive {
    pub fn new(fmu: &Fmu) -> Drive {
        let inputs = fmu.md.reals("input");
        let amplitude = inputs
            .iter()
            .map(|v| match v.unit.as_deref() {
                Some("N") => 5.0,
                Some("N.m") => 0.5,
                Some("m/s") => 0.05,
                Some("m") => 0.05,
                Some("rad") => 0.02,
                _ => 0.0,
            })
            .collect();
        Drive {
            vrs: inputs.iter().map(|v| v.value_reference).collect(),
            start: inputs
                .iter()
                .map(|v| v.start_real().unwrap_or(0.0))
                .collect(),
            amplitude,
        }
    }

    /// The inputs of step `k`; `scale` makes instances differ.
    pub fn inputs(&self, k: usize, scale: f64) -> Vec<f64> {
        (0..self.vrs.len())
            .map(|i| {
                let phase = 0.05 * k as f64 * (1.0 + (i % 3) as f64) + i as f64;
                self.start[i] + scale * self.amplitude[i] * phase.sin()
            })
            .collect()
    }
}

/// Runs `steps` steps of `h` from the instance's current time with the drive
/// inputs (scaled), each step OK; returns the output bits after every step.
pub fn run(
    inst: &Instance,
    drive: &Drive,
    scale: f64,
    k0: usize,
    steps: usize,
    h: f64,
) -> Vec<u64> {
    let (s, mut t) = inst.last_successful_time();
    assert_eq!(s, OK);
    let mut out = Vec::with_capacity(steps * 64);
    for k in k0..k0 + steps {
        assert_eq!(
            inst.set_reals(&drive.vrs, &drive.inputs(k, scale)),
            OK,
            "{}: {:?}",
            inst.fmu.id,
            inst.log.texts()
        );
        let st = inst.do_step(t, h);
        assert_eq!(
            st,
            OK,
            "{}: step {k} at t = {t}: {:?}",
            inst.fmu.id,
            inst.log.texts()
        );
        t += h;
        out.extend(inst.output_bits());
    }
    out
}

/// Panics with the first differing output if two runs differ in any bit.
pub fn assert_same_bits(fmu: &Fmu, a: &[u64], b: &[u64], what: &str) {
    assert_eq!(a.len(), b.len(), "{}: {what}: lengths differ", fmu.id);
    if let Some(i) = a.iter().zip(b).position(|(x, y)| x != y) {
        let outputs = fmu.md.reals("output");
        let var = &outputs[i % outputs.len()];
        panic!(
            "{}: {what}: first difference after step {} in `{}`: {:e} vs {:e}",
            fmu.id,
            i / outputs.len(),
            var.name,
            f64::from_bits(a[i]),
            f64::from_bits(b[i])
        );
    }
}
