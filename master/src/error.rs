//! User-facing errors of the master: each says what went wrong and what to do.

use std::path::PathBuf;

use aiauv_system::SsdError;

/// Hint printed with every error about the packaged FMUs.
pub const PACKAGE_HINT: &str =
    "run `cargo xtask package-fmu` to build and package the FMUs and the system files";

#[derive(Debug)]
pub enum MasterError {
    /// A file the run needs does not exist.
    Missing { path: PathBuf, what: String },
    /// An FMU whose interface differs from the sources it claims to be built from.
    StaleFmu {
        component: String,
        fmu: String,
        packaged_guid: String,
        source_guid: String,
    },
    /// An FMU that cannot be used (bad archive, bad modelDescription, missing symbols).
    BadFmu { fmu: String, reason: String },
    /// The .ssd cannot be used.
    Ssd { file: String, error: SsdError },
    /// The .ssd names a variable the FMU does not have (or has with the wrong causality/type).
    UnknownVariable {
        component: String,
        fmu: String,
        variable: String,
        role: String,
        reason: String,
    },
    /// Step and stop time do not fit together.
    BadStep { message: String },
    /// Bad command-line use.
    Usage(String),
    /// An FMI call failed.
    FmiCall {
        component: String,
        call: String,
        time: f64,
        status: String,
        messages: Vec<String>,
    },
    Io {
        path: PathBuf,
        error: std::io::Error,
    },
    /// Anything else, already worded for the user.
    Other(String),
}

impl std::fmt::Display for MasterError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MasterError::Missing { path, what } => {
                write!(
                    f,
                    "{what} {} does not exist: {PACKAGE_HINT}",
                    path.display()
                )
            }
            MasterError::StaleFmu {
                component,
                fmu,
                packaged_guid,
                source_guid,
            } => write!(
                f,
                "{fmu} ({component}) is stale: its GUID {packaged_guid} is not the GUID {source_guid} of the \
                 current sources (the variable table changed since it was packaged); {PACKAGE_HINT}"
            ),
            MasterError::BadFmu { fmu, reason } => {
                write!(f, "{fmu} cannot be used: {reason}; {PACKAGE_HINT}")
            }
            MasterError::Ssd { file, error } => write!(f, "{file}: {error}"),
            MasterError::UnknownVariable {
                component,
                fmu,
                variable,
                role,
                reason,
            } => write!(
                f,
                "the system file names {component}.{variable} ({role}), but {fmu} {reason}: fix the .ssd or \
                 regenerate it ({PACKAGE_HINT})"
            ),
            MasterError::BadStep { message } => write!(f, "{message}"),
            MasterError::Usage(m) => write!(f, "{m}"),
            MasterError::FmiCall {
                component,
                call,
                time,
                status,
                messages,
            } => {
                write!(f, "{component}: {call} at t = {time} s returned {status}")?;
                if messages.is_empty() {
                    write!(f, " (the FMU logged no message)")
                } else {
                    write!(f, "; the FMU said:")?;
                    for m in messages {
                        write!(f, "\n    {m}")?;
                    }
                    Ok(())
                }
            }
            MasterError::Io { path, error } => write!(f, "{}: {error}", path.display()),
            MasterError::Other(m) => write!(f, "{m}"),
        }
    }
}

impl std::error::Error for MasterError {}

impl MasterError {
    /// Process exit code: 2 for bad input (usage, files), 1 for a failed run.
    pub fn exit_code(&self) -> i32 {
        match self {
            MasterError::FmiCall { .. } | MasterError::Io { .. } | MasterError::Other(_) => 1,
            _ => 2,
        }
    }
}
