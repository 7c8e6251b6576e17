//! SSP 1.0: systems exported from TOML run bit for bit as the TOML does;
//! unit conversions, transformations, nested systems, system parameters and
//! `.ssv`/`.ssm` parameter sets land in the system model with the values
//! the standard gives them; every unsupported or wrong SSP is refused with
//! its file, line and name, and a non-zero exit.
mod common;

use common::{agvsim, column, fmu, project_system, read_csv, run, stderr, SSD_HEAD as HEAD};
use std::path::{Path, PathBuf};

/// Units of the tests: mm and m, degC and K, N.
const UNITS: &str = r#"<ssd:Units>
<ssc:Unit name="m"><ssc:BaseUnit m="1"/></ssc:Unit>
<ssc:Unit name="mm"><ssc:BaseUnit m="1" factor="0.001"/></ssc:Unit>
<ssc:Unit name="K"><ssc:BaseUnit K="1"/></ssc:Unit>
<ssc:Unit name="degC"><ssc:BaseUnit K="1" offset="273.15"/></ssc:Unit>
<ssc:Unit name="N"><ssc:BaseUnit kg="1" m="1" s="-2"/></ssc:Unit>
</ssd:Units>
<ssd:DefaultExperiment startTime="0" stopTime="1"/>
<ssd:Annotations><ssc:Annotation type="org.agvsim.system"><agvsim:Settings xmlns:agvsim="urn:agvsim:ssp" step="0.1"/></ssc:Annotation></ssd:Annotations>
</ssd:SystemStructureDescription>
"#;

/// A component `name` of the FMU `id` with connectors `(name, kind, unit)`.
fn component(name: &str, id: &str, connectors: &[(&str, &str, &str)]) -> String {
    let list: String = connectors
        .iter()
        .map(|(n, kind, unit)| {
            let unit = if unit.is_empty() { String::new() } else { format!(" unit=\"{unit}\"") };
            format!(
                "<ssd:Connector name=\"{n}\" kind=\"{kind}\"><ssc:Real{unit}/></ssd:Connector>\n"
            )
        })
        .collect();
    format!(
        "<ssd:Component name=\"{name}\" source=\"{}\">\n<ssd:Connectors>\n{list}</ssd:Connectors>\n</ssd:Component>\n",
        fmu(id)
    )
}

fn connection(from: (&str, &str), to: (&str, &str), inner: &str) -> String {
    let element = |key: &str, e: &str| {
        if e.is_empty() {
            String::new()
        } else {
            format!(" {key}Element=\"{e}\"")
        }
    };
    format!(
        "<ssd:Connection{} startConnector=\"{}\"{} endConnector=\"{}\">{inner}</ssd:Connection>\n",
        element("start", from.0),
        from.1,
        element("end", to.0),
        to.1
    )
}

/// Writes the SSD of the system `body` (its children) and `files` into a
/// new directory.
fn ssp_dir(body: &str, files: &[(&str, &str)]) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let text = format!("{HEAD}<ssd:System name=\"root\">\n{body}</ssd:System>\n{UNITS}");
    std::fs::write(dir.path().join("SystemStructure.ssd"), text).unwrap();
    for (name, text) in files {
        let path = dir.path().join(name);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, text).unwrap();
    }
    let path = dir.path().to_owned();
    (dir, path)
}

/// Runs the SSP directory `dir` into `dir/out` and returns results.csv.
fn results(dir: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let out = dir.join("out");
    let o = agvsim(&["run", dir.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    read_csv(&out.join("results.csv"))
}

/// A FirstOrder `a` (y = exp(-t), its unit `unit_a`) driving a Gain `g`
/// (its input's unit `unit_g`, K = 1).
fn source_and_gain(unit_a: &str, unit_g: &str) -> String {
    format!(
        "<ssd:Elements>\n{}{}</ssd:Elements>\n<ssd:Connections>\n{}</ssd:Connections>\n",
        component("a", "FirstOrder", &[("y", "output", unit_a)]),
        component("g", "Gain", &[("u", "input", unit_g), ("y", "output", "")]),
        connection(("a", "y"), ("g", "u"), "")
    )
}

#[test]
fn a_toml_system_exported_to_ssp_runs_bit_for_bit_as_the_toml() {
    for (file, stop) in [("closed_loop.toml", "2.0"), ("validation_ch5.toml", "2.0")] {
        let (_dir, toml) = project_system(file, &[("stop = 24.5", &format!("stop = {stop}"))]);
        let archive = toml.with_extension("ssp");
        let o = agvsim(&["export-ssp", toml.to_str().unwrap(), "--out", archive.to_str().unwrap()]);
        assert!(o.status.success(), "{}", stderr(&o));
        let (a, out_toml) = run(&toml, &[]);
        let csv_toml = std::fs::read(out_toml.join("results.csv")).unwrap();
        let (b, out_ssp) = run(&archive, &[]);
        assert!(a.status.success() && b.status.success(), "{}{}", stderr(&a), stderr(&b));
        let csv_ssp = std::fs::read(out_ssp.join("results.csv")).unwrap();
        // 2 s recorded every 10 ms: 201 rows and the header.
        assert_eq!(csv_toml.iter().filter(|&&c| c == b'\n').count(), 202, "{file}");
        assert!(csv_toml == csv_ssp, "{file}: results differ after the SSP round trip");
        // The plots of the annotation were drawn too.
        assert!(out_ssp.join("path.svg").exists(), "{file}");
    }
}

#[test]
fn millimetres_convert_to_metres_and_celsius_to_kelvin() {
    let (_d, dir) = ssp_dir(&source_and_gain("mm", "m"), &[]);
    let (h, rows) = results(&dir);
    let (a, g) = (column(&h, &rows, "a.y"), column(&h, &rows, "g.y"));
    assert_eq!(a[0], 1.0);
    for (a, g) in a.iter().zip(&g) {
        assert_eq!(*g, 1e-3 * a);
    }
    let (_d, dir) = ssp_dir(&source_and_gain("degC", "K"), &[]);
    let (h, rows) = results(&dir);
    let (a, g) = (column(&h, &rows, "a.y"), column(&h, &rows, "g.y"));
    // y(0) = 1 degC is 274.15 K; y(1 s) = exp(-1) degC.
    assert_eq!(g[0], 274.15);
    assert!((g[10] - ((-1.0f64).exp() + 273.15)).abs() < 1e-12, "{}", g[10]);
    assert_eq!(a.len(), 11);
}

#[test]
fn a_transformation_applies_after_the_unit_conversion() {
    // g.u = 2 (1e-3 a.y) + 0.5, as the standard orders them.
    let body = source_and_gain("mm", "m").replace(
        "endConnector=\"u\">",
        "endConnector=\"u\"><ssc:LinearTransformation factor=\"2\" offset=\"0.5\"/>",
    );
    let (_d, dir) = ssp_dir(&body, &[]);
    let (h, rows) = results(&dir);
    let (a, g) = (column(&h, &rows, "a.y"), column(&h, &rows, "g.y"));
    for (a, g) in a.iter().zip(&g) {
        assert!((g - (2.0 * 1e-3 * a + 0.5)).abs() < 1e-15, "{a} {g}");
    }
}

#[test]
fn nested_systems_system_parameters_and_mapped_parameter_sets_flatten() {
    // The subsystem s: its input `in` drives g.u, its parameter `Kp` g.K.
    let sub = format!(
        "<ssd:System name=\"s\">\n<ssd:Connectors>\n<ssd:Connector name=\"in\" kind=\"input\"><ssc:Real/></ssd:Connector>\n<ssd:Connector name=\"Kp\" kind=\"parameter\"><ssc:Real/></ssd:Connector>\n</ssd:Connectors>\n<ssd:Elements>\n{}</ssd:Elements>\n<ssd:Connections>\n{}{}</ssd:Connections>\n</ssd:System>\n",
        component("g", "Gain", &[("u", "input", ""), ("y", "output", ""), ("K", "parameter", "")]),
        connection(("", "in"), ("g", "u"), ""),
        connection(("", "Kp"), ("g", "K"), ""),
    );
    let body = format!(
        "<ssd:Connectors><ssd:Connector name=\"K\" kind=\"parameter\"><ssc:Real/></ssd:Connector></ssd:Connectors>\n\
         <ssd:ParameterBindings><ssd:ParameterBinding source=\"resources/p.ssv\"><ssd:ParameterMapping source=\"resources/p.ssm\"/></ssd:ParameterBinding></ssd:ParameterBindings>\n\
         <ssd:Elements>\n{}{sub}</ssd:Elements>\n<ssd:Connections>\n{}{}</ssd:Connections>\n",
        component("a", "FirstOrder", &[("y", "output", ""), ("k", "parameter", "")]),
        connection(("a", "y"), ("s", "in"), "<ssc:LinearTransformation factor=\"3\"/>"),
        connection(("", "K"), ("s", "Kp"), ""),
    );
    let ssv = r#"<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="p"><ssv:Parameters>
<ssv:Parameter name="gain"><ssv:Real value="4"/></ssv:Parameter>
<ssv:Parameter name="a.k"><ssv:Real value="2"/></ssv:Parameter>
</ssv:Parameters></ssv:ParameterSet>"#;
    // The mapping renames gain to the system's K, halving it.
    let ssm = r#"<ssm:ParameterMapping xmlns:ssm="http://ssp-standard.org/SSP1/SystemStructureParameterMapping" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0">
<ssm:MappingEntry source="gain" target="K"><ssc:LinearTransformation factor="0.5"/></ssm:MappingEntry>
</ssm:ParameterMapping>"#;
    let (_d, dir) = ssp_dir(&body, &[("resources/p.ssv", ssv), ("resources/p.ssm", ssm)]);
    let (h, rows) = results(&dir);
    let (t, g) = (column(&h, &rows, "time"), column(&h, &rows, "s/g.y"));
    // g.y = K 3 a.y with K = 4/2 and a.y = exp(-2 t).
    for (t, g) in t.iter().zip(&g) {
        assert!((g - 6.0 * (-2.0 * t).exp()).abs() < 1e-12, "{t} {g}");
    }
}

/// Asserts that `check` and `run` of the SSP directory both fail with `needle`.
fn refused(body: &str, files: &[(&str, &str)], needle: &str) {
    let (_d, dir) = ssp_dir(body, files);
    for command in ["check", "run"] {
        let out = if command == "run" {
            run(&dir.join("SystemStructure.ssd"), &[]).0
        } else {
            agvsim(&["check", dir.to_str().unwrap()])
        };
        assert!(!out.status.success(), "{command} accepted a bad SSP");
        let message = stderr(&out);
        assert!(message.contains(needle), "{command}: '{needle}' not in: {message}");
    }
}

#[test]
fn newtons_do_not_convert_to_metres() {
    refused(
        &source_and_gain("N", "m"),
        &[],
        "SystemStructure.ssd:18: connection a.y -> g.u: unit 'N' (kg.m.s-2) does not convert to 'm' (m)",
    );
    refused(&source_and_gain("inch", "m"), &[], "unit 'inch' is not defined in the SSD's Units");
}

#[test]
fn unsupported_features_are_named_with_their_line() {
    let body = source_and_gain("", "");
    refused(
        &body.replace("<ssd:Component name=\"g\"", "<ssd:Component name=\"g\" type=\"application/x-ssp-package\""),
        &[],
        "SystemStructure.ssd:10: component 'g': type 'application/x-ssp-package' is not supported (only FMUs",
    );
    refused(
        &body.replace(
            "<ssd:Component name=\"a\"",
            "<ssd:Component name=\"a\" implementation=\"ModelExchange\"",
        ),
        &[],
        "component 'a': implementation 'ModelExchange' is not supported",
    );
    refused(
        &body.replace(
            "</ssd:Elements>",
            "<ssd:SignalDictionaryReference name=\"d\" dictionary=\"x\"/>\n</ssd:Elements>",
        ),
        &[],
        "element 'd': SignalDictionaryReference is not supported",
    );
    let mapping = "<ssc:BooleanMappingTransformation><ssc:MapEntry source=\"true\" target=\"false\"/><ssc:MapEntry source=\"false\" target=\"true\"/></ssc:BooleanMappingTransformation>";
    refused(
        &body.replace("endConnector=\"u\">", &format!("endConnector=\"u\">{mapping}")),
        &[],
        "a.y -> g.u: a BooleanMappingTransformation needs Boolean connectors at both ends",
    );
    refused(
        &body.replace("<ssd:Elements>", "<ssd:ParameterBindings><ssd:ParameterBinding type=\"text/csv\" source=\"p.csv\"/></ssd:ParameterBindings>\n<ssd:Elements>"),
        &[],
        "SystemStructure.ssd:4: ParameterBinding of type 'text/csv' is not supported",
    );
}

#[test]
fn wrong_connections_parameters_and_xml_are_named_with_their_line() {
    let body = source_and_gain("", "");
    refused(
        &body.replace("endConnector=\"u\"", "endConnector=\"w\""),
        &[],
        "SystemStructure.ssd:18: connection a.y -> g.w: no connector 'g.w'",
    );
    refused(
        &body.replace(
            "</ssd:Connections>",
            &format!("{}</ssd:Connections>", connection(("a", "y"), ("g", "u"), "")),
        ),
        &[],
        "SystemStructure.ssd:19: connector 'g.u' is driven twice (first at",
    );
    let ssv = r#"<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="p"><ssv:Parameters>
<ssv:Parameter name="nobody.k"><ssv:Real value="2"/></ssv:Parameter>
</ssv:Parameters></ssv:ParameterSet>"#;
    let bound = body.replace(
        "<ssd:Elements>",
        "<ssd:ParameterBindings><ssd:ParameterBinding source=\"p.ssv\"/></ssd:ParameterBindings>\n<ssd:Elements>",
    );
    refused(
        &bound,
        &[("p.ssv", ssv)],
        "p.ssv:2: parameter 'nobody.k' names no element or connector",
    );
    refused(
        &bound,
        &[("p.ssv", &ssv.replace("nobody.k", "a.k").replace("\"2\"", "\"fast\""))],
        "p.ssv:2: parameter 'a.k': 'fast' is not a number",
    );
    refused(&bound, &[], "SystemStructure.ssd:4: ");
    refused(
        &body.replace("</ssd:Elements>", "</ssd:Element>"),
        &[],
        "SystemStructure.ssd:16: XML:",
    );
    // What validation finds keeps the SSD's line: a.y is not an input.
    refused(
        &body.replace("endElement=\"g\" endConnector=\"u\"", "endElement=\"a\" endConnector=\"y\""),
        &[],
        "SystemStructure.ssd:18: 'a.y' is an output, not an input",
    );
}

/// Relays `a -> b -> c` (Boolean `y = u`) with BooleanMappingTransformations
/// on the connections: `a.u` starts false; negated into `b`, mapped to the
/// constant false into `c`.
#[test]
fn boolean_mappings_negate_and_fix_booleans() {
    let relay = |name: &str| {
        format!(
            "<ssd:Component name=\"{name}\" source=\"{}\">\n<ssd:Connectors>\n\
             <ssd:Connector name=\"u\" kind=\"input\"><ssc:Boolean/></ssd:Connector>\n\
             <ssd:Connector name=\"y\" kind=\"output\"><ssc:Boolean/></ssd:Connector>\n\
             </ssd:Connectors>\n</ssd:Component>\n",
            fmu("Relay")
        )
    };
    let map = |entries: &[(&str, &str)]| {
        let list: String = entries
            .iter()
            .map(|(s, t)| format!("<ssc:MapEntry source=\"{s}\" target=\"{t}\"/>"))
            .collect();
        format!("<ssc:BooleanMappingTransformation>{list}</ssc:BooleanMappingTransformation>")
    };
    let body = format!(
        "<ssd:Elements>\n{}{}{}</ssd:Elements>\n<ssd:Connections>\n{}{}</ssd:Connections>\n",
        relay("a"),
        relay("b"),
        relay("c"),
        connection(("a", "y"), ("b", "u"), &map(&[("true", "false"), ("false", "true")])),
        connection(("b", "y"), ("c", "u"), &map(&[("true", "false")])),
    );
    let (_d, dir) = ssp_dir(&body, &[]);
    let (h, rows) = results(&dir);
    for (name, value) in [("a.y", 0.0), ("b.y", 1.0), ("c.y", 0.0)] {
        assert!(column(&h, &rows, name).iter().all(|&v| v == value), "{name}");
    }
    // A source mapped twice is named.
    let twice =
        body.replace(&map(&[("true", "false")]), &map(&[("true", "false"), ("true", "true")]));
    refused(&twice, &[], "connection b.y -> c.u: true is mapped twice");
}
