//! # aiauv-system: the tracking system in one place
//!
//! The system of Borlaug, Pettersen and Gravdahl, "Trajectory tracking for an
//! articulated intervention AUV using a super-twisting algorithm in 6 DOF":
//! the plant FMU `aiauv_plant` and the controller FMU `aiauv_controller`, which FMU variables are connected, which
//! outputs are worth observing, the scenario's parameter values, and the two
//! system files generated from them (SSP 1.0 `SystemStructure.ssd`, zipped with
//! the FMUs into `aiauv_tracking.ssp`, and libcosim's `OspSystemStructure.xml`).
//!
//! Nothing here is kept by hand: [`tracking_system`] builds a
//! [`SystemDescription`] from [`CONNECTIONS`], [`OBSERVED`] and
//! [`Scenario::default`], and [`ssd_xml`] / [`osp_xml`] render it with
//! quick-xml. One variant parameter, [`Measurement`], chooses what the
//! controller measures: the true `plant.xi` (the default system,
//! `aiauv_tracking.ssp`) or the plant's sensor output `plant.xi_measured`
//! (`aiauv_tracking_sensed.ssp`, [`tracking_system_with`]). The Rust master (crate `aiauv-master`) reads the connections back
//! from the `.ssd` ([`parse_ssd`]), so the file every master uses is the one
//! the Rust master is tested with.
//!
//! Modules: [`table`] (what is connected and observed), [`scenario`] (the
//! paper's Section 4.2 case), [`description`] (the system as data),
//! [`ssd`] / [`osp`] (writing the two system files), [`parse`] (reading an
//! .ssd back), [`ssp`] (the SSP archive and its freshness).
//!
//! Choices made for the masters this project is run in (fmpy 0.3, libcosim 0.10):
//! - literal `ssd:`/`ssc:`/`ssv:`/`osp:` prefixes (libcosim's SSP parser matches
//!   element names, not namespaces);
//! - the default experiment carries the OSP annotation
//!   `osp:Algorithm/osp:FixedStepAlgorithm baseStepSize`, which libcosim needs to
//!   choose its step;
//! - parameter values are inline `ssv:ParameterSet`s in each component's
//!   `ParameterBindings` (libcosim and fmpy both read them there);
//! - only connected inputs are declared as connectors: fmpy's `simulate_ssp`
//!   writes every declared input connector before each step (0.0 when nothing
//!   drives it), so the controller's set-point inputs are bound as start values
//!   but not declared;
//! - the controller's measurement inputs `xi[i]` get the plant's initial state
//!   as start values, so a master that does not propagate outputs during
//!   initialisation still hands the controller the right first configuration;
//! - no date or time in either file: regenerating them gives the same bytes.

pub mod description;
pub mod layout;
pub mod osp;
pub mod parse;
pub mod scenario;
pub mod ssd;
pub mod ssp;
pub mod table;
mod xml;

pub use description::{
    Component, Connection, Connector, ConnectorKind, ParamValue, SystemDescription,
    source_file_name, system_name, tracking_system, tracking_system_with, xml_real,
};
pub use osp::{NS_OSP_SYSTEM, osp_xml};
pub use parse::{SsdError, parse_ssd};
pub use scenario::{Scenario, describe_scenario};
pub use ssd::{NS_OSP_SSP, OSP_ANNOTATION_TYPE, ssd_xml};
pub use ssp::{
    SystemFilesError, ssp_bytes, ssp_is_current, write_system_files, write_system_files_for,
};
pub use table::{
    COMPONENTS, CONNECTIONS, Measurement, OBSERVED, array_names, connections, observed,
};

/// Instance name of the plant FMU in the system files.
pub const PLANT: &str = "plant";
/// Instance name of the controller FMU in the system files.
pub const CONTROLLER: &str = "controller";
/// modelIdentifier of the plant FMU (`aiauv_plant.fmu`).
pub const PLANT_ID: &str = "aiauv_plant";
/// modelIdentifier of the controller FMU (`aiauv_controller.fmu`).
pub const CONTROLLER_ID: &str = "aiauv_controller";

/// Name of the SSP archive written beside the FMUs.
pub const SSP_FILE: &str = "aiauv_tracking.ssp";
/// Name of libcosim's system file written beside the FMUs.
pub const OSP_FILE: &str = "OspSystemStructure.xml";
/// Name of the system (SSD `name`, and the SSP's system element).
pub const SYSTEM_NAME: &str = "aiauv_tracking";
/// Name of the SSP archive of the sensed variant ([`Measurement::Sensed`]: the controller
/// measures `plant.xi_measured`), written beside the default one.
pub const SSP_SENSED_FILE: &str = "aiauv_tracking_sensed.ssp";
/// libcosim's system file of the sensed variant (load it by its path: libcosim reads any
/// file name, and resolves the FMU sources against its folder).
pub const OSP_SENSED_FILE: &str = "OspSystemStructure_sensed.xml";

impl Measurement {
    /// The SSP archive and libcosim file names of this variant.
    pub fn file_names(self) -> (&'static str, &'static str) {
        match self {
            Measurement::True => (SSP_FILE, OSP_FILE),
            Measurement::Sensed => (SSP_SENSED_FILE, OSP_SENSED_FILE),
        }
    }
}
