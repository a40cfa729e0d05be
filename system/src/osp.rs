//! Writing libcosim's `OspSystemStructure.xml`.

use std::io;

use crate::description::{Component, SystemDescription, source_file_name, xml_real};
use crate::xml::{XmlWriter, document, element, empty, text};

/// Namespace of OspSystemStructure.xml.
pub const NS_OSP_SYSTEM: &str = "http://opensimulationplatform.com/MSMI/OSPSystemStructure";

/// libcosim's `OspSystemStructure.xml` of `sys`, for a file that lies in the
/// folder of the FMUs (sources are the bare FMU file names).
pub fn osp_xml(sys: &SystemDescription) -> String {
    document(|w| write_osp(w, sys))
}

fn write_osp(w: &mut XmlWriter, sys: &SystemDescription) -> io::Result<()> {
    let root = [("xmlns", NS_OSP_SYSTEM), ("version", "0.1")];
    element(w, "OspSystemStructure", &root, |w| {
        text(w, "StartTime", &xml_real(sys.start_time))?;
        text(w, "EndTime", &xml_real(sys.stop_time))?;
        text(w, "BaseStepSize", &xml_real(sys.step_size))?;
        text(w, "Algorithm", "fixedStep")?;
        element(w, "Simulators", &[], |w| {
            sys.components
                .iter()
                .try_for_each(|c| write_simulator(w, c))
        })?;
        element(w, "Connections", &[], |w| {
            for c in &sys.connections {
                element(w, "VariableConnection", &[], |w| {
                    variable(w, &c.start_element, &c.start_connector)?;
                    variable(w, &c.end_element, &c.end_connector)
                })?;
            }
            Ok(())
        })
    })
}

fn write_simulator(w: &mut XmlWriter, c: &Component) -> io::Result<()> {
    let attrs = [
        ("name", c.name.as_str()),
        ("source", source_file_name(&c.source)),
    ];
    element(w, "Simulator", &attrs, |w| {
        if c.parameters.is_empty() {
            return Ok(());
        }
        element(w, "InitialValues", &[], |w| {
            for (name, v) in &c.parameters {
                let (ty, v) = v.xml();
                element(w, "InitialValue", &[("variable", name.as_str())], |w| {
                    empty(w, ty, &[("value", v.as_str())])
                })?;
            }
            Ok(())
        })
    })
}

/// One end of a connection.
fn variable(w: &mut XmlWriter, simulator: &str, name: &str) -> io::Result<()> {
    empty(w, "Variable", &[("simulator", simulator), ("name", name)])
}
