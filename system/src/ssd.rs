//! Writing the SSP 1.0 `SystemStructure.ssd`.

use std::io;

use crate::description::{Component, SystemDescription, xml_real};
use crate::xml::{GENERATOR, XmlWriter, document, element, empty};

const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// Namespace of libcosim's SSP annotations.
pub const NS_OSP_SSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
/// Annotation type libcosim looks for.
pub const OSP_ANNOTATION_TYPE: &str = "com.opensimulationplatform";

/// The system's `description`.
const DESCRIPTION: &str = "Eelume-class AIAUV plant and its super-twisting tracking controller (Borlaug, Pettersen, Gravdahl)";

/// The SSP 1.0 `SystemStructure.ssd` of `sys`.
pub fn ssd_xml(sys: &SystemDescription) -> String {
    document(|w| write_ssd(w, sys))
}

fn write_ssd(w: &mut XmlWriter, sys: &SystemDescription) -> io::Result<()> {
    let root = [
        ("xmlns:ssd", NS_SSD),
        ("xmlns:ssc", NS_SSC),
        ("xmlns:ssv", NS_SSV),
        ("xmlns:osp", NS_OSP_SSP),
        ("version", "1.0"),
        ("name", sys.name.as_str()),
        ("generationTool", GENERATOR),
    ];
    element(w, "ssd:SystemStructureDescription", &root, |w| {
        let system = [("name", sys.name.as_str()), ("description", DESCRIPTION)];
        element(w, "ssd:System", &system, |w| {
            element(w, "ssd:Elements", &[], |w| {
                sys.components
                    .iter()
                    .try_for_each(|c| write_component(w, c))
            })?;
            element(w, "ssd:Connections", &[], |w| {
                for c in &sys.connections {
                    let ends = [
                        ("startElement", c.start_element.as_str()),
                        ("startConnector", c.start_connector.as_str()),
                        ("endElement", c.end_element.as_str()),
                        ("endConnector", c.end_connector.as_str()),
                    ];
                    empty(w, "ssd:Connection", &ends)?;
                }
                Ok(())
            })
        })?;
        write_default_experiment(w, sys)
    })
}

/// Start and stop time, and the step in the OSP annotation libcosim reads.
fn write_default_experiment(w: &mut XmlWriter, sys: &SystemDescription) -> io::Result<()> {
    let start = xml_real(sys.start_time);
    let stop = xml_real(sys.stop_time);
    let step = xml_real(sys.step_size);
    let times = [("startTime", start.as_str()), ("stopTime", stop.as_str())];
    element(w, "ssd:DefaultExperiment", &times, |w| {
        element(w, "ssd:Annotations", &[], |w| {
            element(w, "ssc:Annotation", &[("type", OSP_ANNOTATION_TYPE)], |w| {
                element(w, "osp:Algorithm", &[], |w| {
                    empty(
                        w,
                        "osp:FixedStepAlgorithm",
                        &[("baseStepSize", step.as_str())],
                    )
                })
            })
        })
    })
}

fn write_component(w: &mut XmlWriter, c: &Component) -> io::Result<()> {
    let attrs = [
        ("name", c.name.as_str()),
        ("type", "application/x-fmu-sharedlibrary"),
        ("source", c.source.as_str()),
    ];
    element(w, "ssd:Component", &attrs, |w| {
        element(w, "ssd:Connectors", &[], |w| {
            for k in &c.connectors {
                let attrs = [("name", k.name.as_str()), ("kind", k.kind.as_str())];
                element(w, "ssd:Connector", &attrs, |w| empty(w, "ssc:Real", &[]))?;
            }
            Ok(())
        })?;
        if c.parameters.is_empty() {
            return Ok(());
        }
        write_parameter_bindings(w, c)
    })
}

/// The component's start values, as one inline parameter set.
fn write_parameter_bindings(w: &mut XmlWriter, c: &Component) -> io::Result<()> {
    let set = [("version", "1.0"), ("name", "scenario")];
    element(w, "ssd:ParameterBindings", &[], |w| {
        element(w, "ssd:ParameterBinding", &[], |w| {
            element(w, "ssd:ParameterValues", &[], |w| {
                element(w, "ssv:ParameterSet", &set, |w| {
                    element(w, "ssv:Parameters", &[], |w| {
                        for (name, v) in &c.parameters {
                            let (ty, v) = v.xml();
                            element(w, "ssv:Parameter", &[("name", name.as_str())], |w| {
                                empty(w, &format!("ssv:{ty}"), &[("value", v.as_str())])
                            })?;
                        }
                        Ok(())
                    })
                })
            })
        })
    })
}
