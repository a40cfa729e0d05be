//! documentation/index.html of an FMU: the model's own HTML body followed by
//! the generated table of variables.

use fmi2_export::{ModelInfo, VarType};

pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

pub fn documentation(info: &ModelInfo, guid: &str, body: &str) -> String {
    let mut rows = String::new();
    for v in &info.variables {
        let (unit, start) = match &v.var_type {
            VarType::Real { start, unit, .. } => {
                (unit.unwrap_or(""), start.map(|x| format!("{x:?}")))
            }
            VarType::Integer { start, .. } => ("", start.map(|x| x.to_string())),
            VarType::Boolean { start } => ("", start.map(|x| x.to_string())),
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(&v.name),
            v.causality.as_str(),
            v.variability.as_str(),
            escape(unit),
            escape(start.as_deref().unwrap_or("")),
            escape(&v.description),
        ));
    }
    let de = &info.default_experiment;
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{name}</title>\n\
         <style>body{{font-family:sans-serif;max-width:60em;margin:auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #bbb;padding:2px 6px;text-align:left}}</style>\n</head>\n<body>\n\
         <h1>{name} <small>{version}</small></h1>\n<p>{description}</p>\n\
         <p>modelIdentifier <code>{id}</code>, GUID <code>{guid}</code>, FMI 2.0 Co-Simulation.\
          Default experiment: {start} s to {stop} s, communication step {step} s.</p>\n\
         {body}\n<h2>Variables</h2>\n<table>\n\
         <tr><th>name</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>description</th></tr>\n\
         {rows}</table>\n</body>\n</html>\n",
        name = escape(info.model_name),
        version = escape(info.version),
        description = escape(info.description),
        id = escape(info.model_identifier),
        guid = escape(guid),
        start = de.start_time,
        stop = de.stop_time,
        step = de.step_size,
    )
}
