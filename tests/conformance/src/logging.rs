//! The master's logger and memory callbacks. The logger itself is C
//! (`csrc/callbacks.c`): FMI 2.0's `fmi2CallbackLogger` is variadic, which
//! stable Rust can call but not define. The C logger formats the message with
//! `vsnprintf`, as every C master does, and hands the text to [`sink`], which
//! records it in the [`Recorder`] named by the componentEnvironment. Going
//! through a real variadic function (rather than a non-variadic Rust function
//! cast to the variadic type, which happens to be ABI-compatible on x86-64
//! System V for a "%s" + one argument call) means that an FMU passing a format
//! that does not match its arguments is caught here, and valgrind sees every
//! va_arg read.

use std::ffi::{CStr, c_char, c_int, c_long, c_void};
use std::sync::Mutex;

use crate::ffi::{CallbackFunctions, ComponentEnvironment, FmiString, Status};

unsafe extern "C" {
    fn conformance_logger(
        env: ComponentEnvironment,
        instance: FmiString,
        status: Status,
        category: FmiString,
        message: FmiString,
        ...
    );
    fn conformance_allocate(n: usize, size: usize) -> *mut c_void;
    fn conformance_free(p: *mut c_void);
    fn conformance_step_finished(env: ComponentEnvironment, status: Status);
    fn conformance_allocate_calls() -> c_long;
    fn conformance_free_calls() -> c_long;
    fn conformance_step_finished_calls() -> c_long;
}

/// One message as the master received it.
#[derive(Clone, Debug)]
pub struct Message {
    pub instance: String,
    pub status: Status,
    pub category: String,
    /// The format string the FMU passed (the layer always passes "%s").
    pub format: String,
    /// The formatted text.
    pub text: String,
}

#[derive(Default)]
pub struct Recorder {
    messages: Mutex<Vec<Message>>,
}

impl Recorder {
    pub fn take(&self) -> Vec<Message> {
        std::mem::take(&mut *self.messages.lock().unwrap_or_else(|p| p.into_inner()))
    }

    pub fn len(&self) -> usize {
        self.messages
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Texts of the recorded messages, for failure output.
    pub fn texts(&self) -> Vec<String> {
        self.messages
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .iter()
            .map(|m| {
                format!(
                    "[{} {}] {}",
                    crate::ffi::status_name(m.status),
                    m.category,
                    m.text
                )
            })
            .collect()
    }
}

/// What the suite passes as componentEnvironment (layout of `conformance_env`
/// in callbacks.c).
#[repr(C)]
pub struct Env {
    sink: unsafe extern "C" fn(*mut c_void, FmiString, c_int, FmiString, FmiString, *const c_char),
    ctx: *const Recorder,
}

impl Env {
    /// `recorder` must outlive every instance that logs into this Env.
    pub fn new(recorder: &Recorder) -> Box<Env> {
        Box::new(Env {
            sink,
            ctx: recorder,
        })
    }
}

fn lossy(p: *const c_char) -> String {
    if p.is_null() {
        "(NULL)".into()
    } else {
        // SAFETY: non-null strings from the FMU or the C logger are NUL-terminated.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// Called by the C logger with the formatted text. Never panics (a panic here
/// would unwind into C).
unsafe extern "C" fn sink(
    ctx: *mut c_void,
    instance: FmiString,
    status: c_int,
    category: FmiString,
    format: FmiString,
    text: *const c_char,
) {
    if ctx.is_null() {
        return;
    }
    // SAFETY: ctx is the Recorder of an Env built by Env::new, alive while the
    // instance is.
    let recorder = unsafe { &*(ctx as *const Recorder) };
    let m = Message {
        instance: lossy(instance),
        status,
        category: lossy(category),
        format: lossy(format),
        text: lossy(text),
    };
    if std::env::var_os("AIAUV_CONFORMANCE_ECHO").is_some() {
        eprintln!(
            "[{} {} {}] {}",
            m.instance,
            crate::ffi::status_name(m.status),
            m.category,
            m.text
        );
    }
    recorder
        .messages
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .push(m);
}

/// Callbacks with the C logger and no memory functions (the FMUs declare
/// canNotUseMemoryManagementFunctions="true", so NULL is allowed).
pub fn callbacks(env: &Env) -> CallbackFunctions {
    CallbackFunctions {
        logger: Some(conformance_logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: env as *const Env as *mut c_void,
    }
}

/// Callbacks with counting memory and stepFinished functions, to prove an
/// FMU never calls them.
pub fn counting_callbacks(env: &Env) -> CallbackFunctions {
    CallbackFunctions {
        allocate_memory: Some(conformance_allocate),
        free_memory: Some(conformance_free),
        step_finished: Some(conformance_step_finished),
        ..callbacks(env)
    }
}

/// (allocateMemory, freeMemory, stepFinished) calls so far, process-wide.
pub fn callback_counts() -> (i64, i64, i64) {
    // SAFETY: plain atomic loads in C.
    unsafe {
        (
            conformance_allocate_calls() as i64,
            conformance_free_calls() as i64,
            conformance_step_finished_calls() as i64,
        )
    }
}
