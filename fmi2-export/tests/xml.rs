//! modelDescription.xml generation, validation and the GUID, checked by parsing
//! the document back with quick-xml.

include!("support/oscillator.rs");

use fmi2_export::validate::validate;
use fmi2_export::xml::model_description;
use quick_xml::events::Event;
use quick_xml::{Reader, XmlVersion};

/// (element path, attributes) of every element, in document order.
fn parse(xml: &str) -> Vec<(String, Vec<(String, String)>)> {
    let mut reader = Reader::from_str(xml);
    let mut stack: Vec<String> = Vec::new();
    let mut out = Vec::new();
    loop {
        let (e, empty) = match reader.read_event().expect("well-formed XML") {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                stack.pop();
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let attrs = e
            .attributes()
            .map(|a| {
                let a = a.expect("well-formed attribute");
                let value = a
                    .normalized_value(XmlVersion::Explicit1_0)
                    .expect("valid escapes")
                    .into_owned();
                (a.key.as_ref().to_string(), value)
            })
            .collect();
        stack.push(e.name().as_ref().to_string());
        out.push((stack.join("/"), attrs));
        if empty {
            stack.pop();
        }
    }
    out
}

fn attr<'a>(attrs: &'a [(String, String)], key: &str) -> Option<&'a str> {
    attrs
        .iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v.as_str())
}

#[test]
fn the_document_describes_the_table() {
    let info = oscillator_info();
    let xml = model_description(&info).unwrap();
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>"));
    let doc = parse(&xml);
    let root = &doc
        .iter()
        .find(|(p, _)| p == "fmiModelDescription")
        .unwrap()
        .1;
    assert_eq!(attr(root, "fmiVersion"), Some("2.0"));
    assert_eq!(attr(root, "modelName"), Some("Oscillator"));
    assert_eq!(attr(root, "variableNamingConvention"), Some("structured"));
    assert_eq!(attr(root, "numberOfEventIndicators"), Some("0"));
    assert_eq!(
        attr(root, "guid"),
        Some(fmi2_export::guid::guid(&info).unwrap().as_str())
    );
    assert_eq!(
        attr(root, "generationDateAndTime"),
        None,
        "omitted on purpose: it would drift"
    );

    let cs = &doc
        .iter()
        .find(|(p, _)| p == "fmiModelDescription/CoSimulation")
        .unwrap()
        .1;
    assert_eq!(attr(cs, "modelIdentifier"), Some("fmi2_test_oscillator"));
    assert_eq!(attr(cs, "canGetAndSetFMUstate"), Some("true"));
    assert_eq!(attr(cs, "providesDirectionalDerivative"), Some("false"));
    assert_eq!(attr(cs, "canInterpolateInputs"), Some("false"));
    assert_eq!(attr(cs, "maxOutputDerivativeOrder"), Some("0"));

    let of = |path: &str| {
        doc.iter()
            .filter(|(p, _)| p == path)
            .map(|(_, a)| a)
            .collect::<Vec<_>>()
    };
    let vars = of("fmiModelDescription/ModelVariables/ScalarVariable");
    assert_eq!(vars.len(), info.variables.len());
    for (v, a) in info.variables.iter().zip(&vars) {
        assert_eq!(attr(a, "name"), Some(v.name.as_str()));
        assert_eq!(
            attr(a, "valueReference"),
            Some(v.value_reference.to_string().as_str())
        );
        assert_eq!(attr(a, "description"), Some(v.description.as_str()));
    }
    assert_eq!(
        of("fmiModelDescription/ModelVariables/ScalarVariable/Real").len(),
        13
    );
    assert_eq!(
        of("fmiModelDescription/ModelVariables/ScalarVariable/Integer").len(),
        2
    );
    assert_eq!(
        of("fmiModelDescription/ModelVariables/ScalarVariable/Boolean").len(),
        2
    );
    // Start values parse back bit-identically, and calculated outputs have none.
    let reals = of("fmiModelDescription/ModelVariables/ScalarVariable/Real");
    assert_eq!(
        attr(reals[vr::H_INT as usize], "start")
            .unwrap()
            .parse::<f64>()
            .unwrap(),
        1e-3
    );
    assert_eq!(attr(reals[vr::X as usize], "start"), None);
    assert_eq!(attr(reals[vr::K as usize], "unit"), Some("N/m"));
    assert_eq!(attr(reals[vr::K as usize], "min"), Some("0.0"));

    let units = of("fmiModelDescription/UnitDefinitions/Unit");
    assert_eq!(units.len(), info.units.len());
    let base = of("fmiModelDescription/UnitDefinitions/Unit/BaseUnit");
    let j = info.units.iter().position(|u| u.name == "J").unwrap();
    assert_eq!(
        base[j],
        &vec![
            ("kg".to_string(), "1".to_string()),
            ("m".into(), "2".into()),
            ("s".into(), "-2".into())
        ]
    );

    let cats: Vec<_> = of("fmiModelDescription/LogCategories/Category")
        .iter()
        .map(|a| attr(a, "name").unwrap().to_string())
        .collect();
    assert_eq!(cats[0], "logSteps");
    for c in ["logStatusError", "logStatusFatal", "logAll", "logFmiCalls"] {
        assert!(cats.iter().any(|x| x == c), "{c}");
    }

    let de = &of("fmiModelDescription/DefaultExperiment")[0];
    assert_eq!(attr(de, "stopTime"), Some("10.0"));
    assert_eq!(attr(de, "stepSize"), Some("0.01"));

    // ModelStructure: 1-based indices into ModelVariables.
    let idx = |path: &str| -> Vec<usize> {
        of(path)
            .iter()
            .map(|a| attr(a, "index").unwrap().parse().unwrap())
            .collect()
    };
    let outputs = idx("fmiModelDescription/ModelStructure/Outputs/Unknown");
    let names = |ix: &[usize]| {
        ix.iter()
            .map(|i| info.variables[i - 1].name.clone())
            .collect::<Vec<_>>()
    };
    assert_eq!(
        names(&outputs),
        ["x", "v", "energy", "x_peak", "steps", "at_rest"]
    );
    let initial = idx("fmiModelDescription/ModelStructure/InitialUnknowns/Unknown");
    // x_peak is initial=exact, so it is not an initial unknown.
    assert_eq!(
        names(&initial),
        ["x", "v", "energy", "omega_n", "period", "steps", "at_rest"]
    );
}

#[test]
fn generation_is_deterministic_and_the_guid_follows_the_content() {
    let info = oscillator_info();
    assert_eq!(
        model_description(&info).unwrap(),
        model_description(&info).unwrap()
    );
    let g = fmi2_export::guid::guid(&info).unwrap();
    assert_eq!(g.len(), 38);
    assert_eq!(&g[15..16], "8", "version-8 UUID");
    let mut changed = oscillator_info();
    changed.variables[vr::K as usize].var_type = VarType::Real {
        start: Some(5.0),
        unit: Some("N/m"),
        min: Some(0.0),
        max: None,
    };
    assert_ne!(fmi2_export::guid::guid(&changed).unwrap(), g);
    let mut renamed = oscillator_info();
    renamed.variables[0].name = "k_spring".into();
    assert_ne!(fmi2_export::guid::guid(&renamed).unwrap(), g);
}

#[test]
fn escaping() {
    let mut info = oscillator_info();
    info.description = "a < b & \"c\"";
    let doc = parse(&model_description(&info).unwrap());
    assert_eq!(attr(&doc[0].1, "description"), Some("a < b & \"c\""));
}

#[test]
fn validation_rejects_what_the_standard_forbids() {
    let check = |edit: &dyn Fn(&mut ModelInfo), needle: &str| {
        let mut info = oscillator_info();
        edit(&mut info);
        let e = validate(&info).expect_err(needle);
        assert!(e.contains(needle), "expected {needle:?} in {e:?}");
        assert!(
            model_description(&info).is_err(),
            "the writer validates too"
        );
    };
    assert_eq!(validate(&oscillator_info()), Ok(()));
    check(&|i| i.variables[1].name = "k".into(), "used twice");
    check(&|i| i.variables[1].value_reference = 5, "contiguous");
    check(
        &|i| i.variables[vr::F as usize].variability = Variability::Fixed,
        "not allowed by FMI 2.0",
    );
    check(
        &|i| i.variables[vr::K as usize].variability = Variability::Continuous,
        "not allowed by FMI 2.0",
    );
    check(
        &|i| {
            i.variables[vr::X as usize].var_type = VarType::Real {
                start: Some(1.0),
                unit: None,
                min: None,
                max: None,
            }
        },
        "must not have a start",
    );
    check(
        &|i| {
            i.variables[vr::K as usize].var_type = VarType::Real {
                start: None,
                unit: None,
                min: None,
                max: None,
            }
        },
        "needs a start",
    );
    check(
        &|i| {
            i.variables[vr::F as usize].var_type = VarType::Real {
                start: None,
                unit: None,
                min: None,
                max: None,
            }
        },
        "needs a start",
    );
    check(
        &|i| i.variables[vr::K as usize].initial = Some(Initial::Calculated),
        "initial Calculated not allowed",
    );
    check(
        &|i| {
            i.variables[vr::K as usize].var_type = VarType::Real {
                start: Some(1.0),
                unit: Some("furlong"),
                min: None,
                max: None,
            }
        },
        "not declared in UnitDefinitions",
    );
    check(
        &|i| {
            i.variables[vr::K as usize].var_type = VarType::Real {
                start: Some(-1.0),
                unit: None,
                min: Some(0.0),
                max: None,
            }
        },
        "outside [min",
    );
    check(
        &|i| i.variables[vr::K as usize].name = "xi[0]".into(),
        "structured naming",
    );
    check(
        &|i| i.variables[vr::K as usize].description = String::new(),
        "no description",
    );
    check(
        &|i| i.variables[13].variability = Variability::Continuous,
        "only Real variables can be continuous",
    );
    check(
        &|i| i.log_categories.push(("logAll", "dup")),
        "declared twice",
    );
    check(&|i| i.units.push(i.units[0].clone()), "declared twice");
    check(&|i| i.model_identifier = "my-model", "not a C identifier");
    check(
        &|i| i.capabilities.can_get_and_set_fmu_state = false,
        "canSerializeFMUstate requires",
    );
    check(&|i| i.default_experiment.step_size = 0.0, "stepSize");
}
