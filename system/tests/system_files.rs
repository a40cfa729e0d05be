//! The system files: generated from the one connection table, parsed back,
//! checked against both FMUs' variable tables, byte-stable, and the .ssd
//! parser's refusals.

use std::collections::HashMap;

use aiauv_system::parse_ssd;
use aiauv_system::{
    CONNECTIONS, CONTROLLER, ConnectorKind, Measurement, OBSERVED, PLANT, ParamValue, Scenario,
    SystemDescription, osp_xml, ssd_xml, tracking_system, tracking_system_with,
};
use fmi2_export::{Causality, Model, ModelInfo};
use quick_xml::Reader;
use quick_xml::events::Event;

fn info(component: &str) -> &'static ModelInfo {
    match component {
        PLANT => aiauv_plant_model::PlantModel::info(),
        CONTROLLER => aiauv_controller_model::ControllerModel::info(),
        other => panic!("unknown component {other}"),
    }
}

fn variables(component: &str) -> HashMap<&'static str, Causality> {
    info(component)
        .variables
        .iter()
        .map(|v| (v.name.as_str(), v.causality))
        .collect()
}

#[test]
fn ssd_parses_back_to_the_same_system() {
    for m in Measurement::ALL {
        let sys = tracking_system_with(&Scenario::default(), m);
        let back = parse_ssd(&ssd_xml(&sys)).expect("the generated .ssd parses");
        // Bit-identical: reals are written in shortest round-trip form.
        assert_eq!(back, sys, "{m:?}");
    }
}

/// The sensed variant is the default system with the 14 measurement connections starting
/// at `plant.xi_measured[i]` instead of `plant.xi[i]`, the true xi still declared (observed),
/// and its own name; everything else (the other connections, parameters, experiment) is
/// the same. The default system is the one `tracking_system` always gave: its .ssd is the
/// committed `system/generated/SystemStructure.ssd`, byte for byte.
#[test]
fn the_sensed_variant_swaps_only_the_measurement() {
    let s = Scenario::default();
    let default = tracking_system(&s);
    assert_eq!(tracking_system_with(&s, Measurement::True), default);
    let committed = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("generated/SystemStructure.ssd"),
    )
    .unwrap();
    assert_eq!(ssd_xml(&default), committed);
    let sensed = tracking_system_with(&s, Measurement::Sensed);
    assert_eq!(sensed.name, "aiauv_tracking_sensed");
    assert_eq!(default.name, "aiauv_tracking");
    assert_eq!(sensed.connections.len(), default.connections.len());
    let mut swapped = 0;
    for (a, b) in default.connections.iter().zip(&sensed.connections) {
        if a.end_element == CONTROLLER && a.end_connector.starts_with("xi[") {
            let i = &a.end_connector["xi".len()..];
            assert_eq!(a.start_connector, format!("xi{i}"));
            assert_eq!(b.start_connector, format!("xi_measured{i}"));
            assert_eq!(
                (&b.start_element, &b.end_element, &b.end_connector),
                (&a.start_element, &a.end_element, &a.end_connector)
            );
            swapped += 1;
        } else {
            assert_eq!(a, b);
        }
    }
    assert_eq!(swapped, 14);
    let plant = sensed.component(PLANT).unwrap();
    for i in 1..=14 {
        for name in [format!("xi[{i}]"), format!("xi_measured[{i}]")] {
            assert!(
                plant
                    .connectors
                    .iter()
                    .any(|k| k.name == name && k.kind == ConnectorKind::Output),
                "plant.{name} is declared"
            );
        }
    }
    for name in [PLANT, CONTROLLER] {
        assert_eq!(
            sensed.component(name).unwrap().parameters,
            default.component(name).unwrap().parameters
        );
    }
    assert_eq!(
        (sensed.start_time, sensed.stop_time, sensed.step_size),
        (default.start_time, default.stop_time, default.step_size)
    );
}

#[test]
fn every_table_connection_is_in_the_ssd() {
    let sys = parse_ssd(&ssd_xml(&tracking_system(&Scenario::default()))).unwrap();
    let expected: usize = CONNECTIONS.iter().map(|c| c.4).sum();
    assert_eq!(
        expected,
        14 + 7 + 8 + 7 + 8,
        "xi, thrust_measured, tau_q_measured, tau_thr, tau_q"
    );
    assert_eq!(sys.connections.len(), expected);
    for (from, out, to, inp, n) in CONNECTIONS {
        for i in 1..=n {
            let found = sys.connections.iter().filter(|c| {
                c.start_element == from
                    && c.start_connector == format!("{out}[{i}]")
                    && c.end_element == to
                    && c.end_connector == format!("{inp}[{i}]")
            });
            assert_eq!(found.count(), 1, "{from}.{out}[{i}] -> {to}.{inp}[{i}]");
        }
    }
}

/// Every name the system files use exists in the FMU's variable table with
/// the causality its connector kind (or parameter binding) needs.
#[test]
fn every_name_exists_in_both_fmus() {
    for m in Measurement::ALL {
        every_name_exists_in_both_fmus_of(&tracking_system_with(&Scenario::default(), m));
    }
}

fn every_name_exists_in_both_fmus_of(sys: &SystemDescription) {
    assert_eq!(sys.components.len(), 2);
    for c in &sys.components {
        let vars = variables(&c.name);
        assert_eq!(
            c.source,
            format!("resources/{}.fmu", info(&c.name).model_identifier),
            "component source names the FMU by its modelIdentifier"
        );
        for k in &c.connectors {
            let want = match k.kind {
                ConnectorKind::Input => Causality::Input,
                ConnectorKind::Output => Causality::Output,
                ConnectorKind::Parameter => Causality::Parameter,
            };
            assert_eq!(
                vars.get(k.name.as_str()),
                Some(&want),
                "{}.{} as {:?}",
                c.name,
                k.name,
                k.kind
            );
        }
        for (name, _) in &c.parameters {
            let causality = vars
                .get(name.as_str())
                .unwrap_or_else(|| panic!("{}.{name} is not a variable", c.name));
            assert!(
                matches!(causality, Causality::Parameter | Causality::Input),
                "{}.{name} has causality {causality:?}: start values go to parameters and inputs",
                c.name
            );
        }
    }
    // The observed outputs are all declared.
    for (element, name, n) in OBSERVED {
        let c = sys.component(element).unwrap();
        for i in 1..=n {
            assert!(
                c.connectors
                    .iter()
                    .any(|k| k.name == format!("{name}[{i}]") && k.kind == ConnectorKind::Output)
            );
        }
    }
}

/// fmpy's simulate_ssp writes every declared input connector before each
/// step (0.0 if unconnected): only connected inputs may be declared.
#[test]
fn only_connected_inputs_are_declared() {
    for m in Measurement::ALL {
        only_connected_inputs_are_declared_in(&tracking_system_with(&Scenario::default(), m));
    }
}

fn only_connected_inputs_are_declared_in(sys: &SystemDescription) {
    for c in &sys.components {
        for k in c
            .connectors
            .iter()
            .filter(|k| k.kind == ConnectorKind::Input)
        {
            assert!(
                sys.connections
                    .iter()
                    .any(|x| x.end_element == c.name && x.end_connector == k.name),
                "{}.{} is an unconnected input connector",
                c.name,
                k.name
            );
        }
    }
}

#[test]
fn scenario_values_are_bound() {
    let s = Scenario::default();
    let sys = tracking_system(&s);
    let real = |comp: &str, name: &str| -> f64 {
        match sys
            .component(comp)
            .unwrap()
            .parameters
            .iter()
            .find(|(n, _)| n == name)
        {
            Some((_, ParamValue::Real(x))) => *x,
            other => panic!("{comp}.{name}: {other:?}"),
        }
    };
    let (p0, e0) = s.initial_ee_pose();
    let (p, e) = s.ee_setpoint();
    for i in 0..14 {
        assert_eq!(real(PLANT, &format!("xi0[{}]", i + 1)), s.xi0[i]);
        // The controller's measurement starts at the plant's initial state.
        assert_eq!(real(CONTROLLER, &format!("xi[{}]", i + 1)), s.xi0[i]);
    }
    for k in 0..3 {
        assert_eq!(
            real(CONTROLLER, &format!("ee_setpoint_position[{}]", k + 1)),
            p[k]
        );
        assert_eq!(
            real(CONTROLLER, &format!("ee_setpoint_euler[{}]", k + 1)),
            e[k]
        );
        // Rounded to 1e-6 only: within half a micrometre / microradian.
        assert!((p[k] - p0[k] - s.ee_position_offset[k]).abs() <= 5e-7 + 1e-15);
        assert!((e[k] - e0[k] - s.ee_euler_offset[k]).abs() <= 5e-7 + 1e-15);
    }
    // Bent within the +-65 deg joint limits, level base at the origin.
    let limit = 65f64.to_radians();
    assert!(
        s.xi0[6..]
            .iter()
            .all(|q| q.abs() > 0.05 && q.abs() < 0.5 * limit)
    );
    assert!(s.xi0[..6].iter().all(|x| *x == 0.0));
    assert_eq!((s.stop_time, s.step_size), (sys.stop_time, sys.step_size));
}

/// Independent check of the FK used for the set-point: with all joints at
/// zero the robot is straight along north, so the head tip lies at
/// (L1/2 + sum of the other lengths, 0, 0) from the base origin (centre of link 1).
#[test]
fn straight_end_effector_pose_is_the_sum_of_link_lengths() {
    let mut xi0 = [0.0; 14];
    xi0[0] = 1.0;
    xi0[2] = 2.0;
    let s = Scenario {
        xi0,
        ..Scenario::default()
    };
    let (p, e) = s.initial_ee_pose();
    let l = aiauv_dynamics::Params::default().link_length;
    let reach = l[0] / 2.0 + l[1..].iter().sum::<f64>();
    // Sums of a few lengths: exact to rounding.
    assert!(
        (p[0] - (1.0 + reach)).abs() < 1e-12,
        "{p:?} vs reach {reach}"
    );
    assert!(p[1].abs() < 1e-12 && (p[2] - 2.0).abs() < 1e-12);
    assert!(e.iter().all(|x| x.abs() < 1e-12));
}

/// Collects (element, attributes) of an XML document, for the OSP checks.
fn elements(xml: &str) -> Vec<(String, HashMap<String, String>)> {
    let mut r = Reader::from_str(xml);
    let mut out = Vec::new();
    loop {
        match r.read_event().expect("well-formed") {
            Event::Start(e) | Event::Empty(e) => {
                let attrs = e
                    .attributes()
                    .map(|a| {
                        let a = a.unwrap();
                        (
                            a.key.as_ref().to_string(),
                            a.normalized_value(quick_xml::XmlVersion::Implicit1_0)
                                .unwrap()
                                .into_owned(),
                        )
                    })
                    .collect();
                out.push((e.name().as_ref().to_string(), attrs));
            }
            Event::Eof => break,
            _ => {}
        }
    }
    out
}

#[test]
fn osp_system_structure_matches_the_table() {
    let sys = tracking_system(&Scenario::default());
    let xml = osp_xml(&sys);
    let els = elements(&xml);
    let root = &els[0];
    assert_eq!(root.0, "OspSystemStructure");
    assert_eq!(root.1["xmlns"], aiauv_system::NS_OSP_SYSTEM);
    assert_eq!(root.1["version"], "0.1");
    assert!(xml.contains("<BaseStepSize>0.001</BaseStepSize>"));
    assert!(xml.contains("<EndTime>20.0</EndTime>"));
    let sims: Vec<_> = els.iter().filter(|e| e.0 == "Simulator").collect();
    assert_eq!(sims.len(), 2);
    for s in &sims {
        let id = info(&s.1["name"]).model_identifier;
        assert_eq!(
            s.1["source"],
            format!("{id}.fmu"),
            "the OSP file lies beside the FMUs"
        );
    }
    // Variable endpoints come in pairs, output first.
    let vars: Vec<_> = els.iter().filter(|e| e.0 == "Variable").collect();
    assert_eq!(vars.len(), 2 * sys.connections.len());
    for (pair, c) in vars.chunks(2).zip(&sys.connections) {
        assert_eq!(
            (pair[0].1["simulator"].as_str(), pair[0].1["name"].as_str()),
            (c.start_element.as_str(), c.start_connector.as_str())
        );
        assert_eq!(
            (pair[1].1["simulator"].as_str(), pair[1].1["name"].as_str()),
            (c.end_element.as_str(), c.end_connector.as_str())
        );
    }
    let initial: Vec<_> = els.iter().filter(|e| e.0 == "InitialValue").collect();
    let bound: usize = sys.components.iter().map(|c| c.parameters.len()).sum();
    assert_eq!(initial.len(), bound);
}

#[test]
fn ssd_has_the_osp_step_annotation_and_literal_prefixes() {
    let xml = ssd_xml(&tracking_system(&Scenario::default()));
    for needle in [
        "<ssd:SystemStructureDescription",
        "xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\"",
        "xmlns:osp=\"http://opensimulationplatform.com/SSP/OSPAnnotations\"",
        "<ssd:DefaultExperiment startTime=\"0.0\" stopTime=\"20.0\">",
        "<ssc:Annotation type=\"com.opensimulationplatform\">",
        "<osp:FixedStepAlgorithm baseStepSize=\"0.001\"/>",
        "<ssv:ParameterSet version=\"1.0\" name=\"scenario\">",
        "source=\"resources/aiauv_plant.fmu\"",
        "source=\"resources/aiauv_controller.fmu\"",
    ] {
        assert!(xml.contains(needle), "missing {needle}");
    }
    // No date/time: nothing that changes between two generations.
    assert!(!xml.contains("generationDateAndTime"));
    assert_eq!(xml, ssd_xml(&tracking_system(&Scenario::default())));
}

#[test]
fn ssp_archive_is_byte_stable_and_complete() {
    let dir = std::env::temp_dir().join(format!("aiauv-ssp-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // Stand-in FMU bytes: the archive copies them verbatim.
    std::fs::write(dir.join("aiauv_plant.fmu"), b"plant bytes").unwrap();
    std::fs::write(dir.join("aiauv_controller.fmu"), b"controller bytes").unwrap();
    let sys = tracking_system(&Scenario::default());
    let a = aiauv_system::ssp_bytes(&sys, &dir).unwrap();
    let b = aiauv_system::ssp_bytes(&sys, &dir).unwrap();
    assert_eq!(a, b, "same inputs, same archive");
    let written = aiauv_system::write_system_files(&dir).unwrap();
    assert_eq!(std::fs::read(&written[0]).unwrap(), a);
    assert_eq!(std::fs::read_to_string(&written[1]).unwrap(), osp_xml(&sys));
    // Then the sensed variant, under its own names.
    let sensed = tracking_system_with(&Scenario::default(), Measurement::Sensed);
    assert_eq!(
        written[2..],
        [
            dir.join("aiauv_tracking_sensed.ssp"),
            dir.join("OspSystemStructure_sensed.xml")
        ]
    );
    assert_eq!(
        std::fs::read(&written[2]).unwrap(),
        aiauv_system::ssp_bytes(&sensed, &dir).unwrap()
    );
    assert_eq!(
        std::fs::read_to_string(&written[3]).unwrap(),
        osp_xml(&sensed)
    );
    assert!(osp_xml(&sensed).contains("name=\"xi_measured[14]\""));
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(a)).unwrap();
    let names: Vec<String> = zip.file_names().map(|n| n.unwrap().into_owned()).collect();
    assert_eq!(names[0], "SystemStructure.ssd");
    for (entry, content) in [
        ("resources/aiauv_plant.fmu", "plant bytes"),
        ("resources/aiauv_controller.fmu", "controller bytes"),
    ] {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut zip.by_name(entry).unwrap(), &mut s).unwrap();
        assert_eq!(s, content);
    }
    let mut ssd = String::new();
    std::io::Read::read_to_string(&mut zip.by_name("SystemStructure.ssd").unwrap(), &mut ssd)
        .unwrap();
    assert_eq!(ssd, ssd_xml(&sys));
    std::fs::remove_file(dir.join("aiauv_controller.fmu")).unwrap();
    let e = aiauv_system::write_system_files(&dir)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("aiauv_controller.fmu") && e.contains("cargo xtask package-fmu"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

fn with_ssd(edit: impl Fn(String) -> String) -> Result<SystemDescription, String> {
    parse_ssd(&edit(ssd_xml(&tracking_system(&Scenario::default())))).map_err(|e| e.to_string())
}

#[test]
fn parser_names_what_is_wrong() {
    type Edit = Box<dyn Fn(String) -> String>;
    let cases: [(&str, Edit, &str); 8] = [
        (
            "connection to a connector that is not declared",
            Box::new(|s| s.replacen("endConnector=\"xi[3]\"", "endConnector=\"xi[15]\"", 1)),
            "'xi[15]' is not a connector of 'controller'",
        ),
        (
            "connection to an unknown component",
            Box::new(|s| {
                s.replacen(
                    "startElement=\"controller\"",
                    "startElement=\"autopilot\"",
                    1,
                )
            }),
            "no component named 'autopilot'",
        ),
        (
            "connection from an input",
            Box::new(|s| {
                s.replacen(
                    "startConnector=\"xi[1]\"",
                    "startConnector=\"tau_thr[1]\"",
                    1,
                )
            }),
            "has kind input, expected output",
        ),
        (
            "an input driven twice",
            Box::new(|s| s.replacen("endConnector=\"xi[2]\"", "endConnector=\"xi[1]\"", 1)),
            "driven twice",
        ),
        (
            "an external parameter file",
            Box::new(|s| {
                s.replacen(
                    "<ssd:ParameterBinding>",
                    "<ssd:ParameterBinding source=\"resources/p.ssv\">",
                    1,
                )
            }),
            "external parameter files are not supported",
        ),
        (
            "a non-number",
            Box::new(|s| s.replacen("value=\"0.35\"", "value=\"zero\"", 1)),
            "not a number",
        ),
        (
            "broken XML",
            Box::new(|s| s.replacen("</ssd:Connections>", "", 1)),
            "not well-formed",
        ),
        (
            "a linear transformation",
            Box::new(|s| {
                s.replacen(
                    "endConnector=\"xi[1]\"/>",
                    "endConnector=\"xi[1]\"><ssc:LinearTransformation factor=\"2\"/></ssd:Connection>",
                    1,
                )
            }),
            "LinearTransformation",
        ),
    ];
    for (what, edit, needle) in cases {
        let e = with_ssd(edit).expect_err(what);
        assert!(e.contains(needle), "{what}: {e}");
    }
}
