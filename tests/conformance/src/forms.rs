//! The argument forms masters pass to fmi2Instantiate and
//! fmi3InstantiateCoSimulation, shared by the FMI 2.0 and 3.0 suites: wrong
//! identities (GUID or instantiationToken), instance names, resource
//! locations.

use std::ffi::CString;

use crate::fmus::workspace_root;

/// Identities that are not `good` (NULL, empty, `other`, and near misses of
/// `good`): each must make instantiation fail with a message.
pub fn wrong_identities(good: &str, other: &str) -> Vec<(String, Option<CString>)> {
    let c = |s: &str| Some(CString::new(s).unwrap());
    vec![
        ("NULL".into(), None),
        ("empty".into(), c("")),
        ("the other FMU's".into(), c(other)),
        ("upper case".into(), c(&good.to_uppercase())),
        (
            "without braces".into(),
            c(good.trim_matches(|ch| ch == '{' || ch == '}')),
        ),
        ("with a trailing space".into(), c(&format!("{good} "))),
        (
            "one digit off".into(),
            c(&good.replacen(|ch: char| ch.is_ascii_digit(), "x", 1)),
        ),
    ]
}

/// Instance names masters really pass (file paths, empty, long, with a `%`
/// that must not be read as a printf format).
pub fn instance_names() -> Vec<String> {
    [
        "",
        "/tmp/some dir/aiauv_plant.fmu",
        "C:\\models\\fmu",
        "100%s %n %d",
        "ünïcödé",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain(std::iter::once("n".repeat(10_000)))
    .collect()
}

/// fmuResourceLocation (an URI) in every form masters send, and some they
/// should not; for FMI 3.0, whose resourcePath is a file path, these are
/// the foreign forms.
pub fn resource_locations() -> Vec<(String, Option<String>)> {
    let root = workspace_root();
    let root = root.display();
    vec![
        ("NULL".into(), None),
        ("empty".into(), Some(String::new())),
        ("file:///".into(), Some(format!("file://{root}"))),
        ("file:////".into(), Some(format!("file:///{root}"))),
        ("file:/".into(), Some(format!("file:{root}"))),
        (
            "file://localhost/".into(),
            Some(format!("file://localhost{root}")),
        ),
        (
            "trailing slash".into(),
            Some(format!("file://{root}/resources/")),
        ),
        (
            "percent-encoded".into(),
            Some("file:///tmp/fmu%20dir/r%C3%A9sources".into()),
        ),
        (
            "bad percent escape".into(),
            Some("file:///tmp/%zz%2".into()),
        ),
        (
            "Windows drive".into(),
            Some("file:///C:/Users/me/fmu/resources".into()),
        ),
        (
            "remote host".into(),
            Some("file://server/share/resources".into()),
        ),
        ("http".into(), Some("http://example.org/resources".into())),
        ("plain path".into(), Some("/tmp/resources".into())),
        ("relative".into(), Some("resources".into())),
        (
            "very long".into(),
            Some(format!("file:///{}", "d/".repeat(20_000))),
        ),
    ]
}
