//! Reading and validating a large SSP: 100 Gain components in 10 nested
//! subsystems and 1,000 connections, generated here, loaded into the
//! system model (flattening the subsystems, tracing every connection to
//! its driving output, propagating the system parameter `K` to every gain)
//! and validated against the FMUs (`validate::plan` loads each).
//!
//! Per subsystem: its input drives the first gain, each gain the next, its
//! parameter connector `Kp` every gain's `K`, and each gain's `y` a
//! subsystem output; at the root, the subsystems are chained, the root's
//! `K` drives every `Kp`, and the subsystem outputs fan out to monitor
//! outputs of the root until there are 1,000 connections.
//!
//! Run with `cargo xtask bench` (it packages the FMUs first; the target,
//! for load and validation, median of 5, is in its table).
mod support;

use agvsim_engine::{load, validate};
use std::fmt::Write;
use std::time::Instant;

const SUBSYSTEMS: usize = 10;
const GAINS: usize = 10;
const CONNECTIONS: usize = 1000;

fn connection(out: &mut String, from: (&str, &str), to: (&str, &str), count: &mut usize) {
    let element = |key: &str, e: &str| {
        if e.is_empty() {
            String::new()
        } else {
            format!(" {key}Element=\"{e}\"")
        }
    };
    let _ = writeln!(
        out,
        "<ssd:Connection{} startConnector=\"{}\"{} endConnector=\"{}\"/>",
        element("start", from.0),
        from.1,
        element("end", to.0),
        to.1
    );
    *count += 1;
}

/// The SSD text and its number of connections.
fn ssd() -> (String, usize) {
    let mut count = 0;
    let mut subsystems = String::new();
    for k in 0..SUBSYSTEMS {
        let mut connectors = String::from(
            "<ssd:Connector name=\"in\" kind=\"input\"><ssc:Real/></ssd:Connector>\n<ssd:Connector name=\"Kp\" kind=\"parameter\"><ssc:Real/></ssd:Connector>\n",
        );
        let mut elements = String::new();
        let mut links = String::new();
        for j in 0..GAINS {
            let g = format!("g{j}");
            let _ = writeln!(
                connectors,
                "<ssd:Connector name=\"o{j}\" kind=\"output\"><ssc:Real/></ssd:Connector>"
            );
            let _ = writeln!(
                elements,
                "<ssd:Component name=\"{g}\" source=\"resources/Gain.fmu\"><ssd:Connectors>\
                 <ssd:Connector name=\"u\" kind=\"input\"><ssc:Real/></ssd:Connector>\
                 <ssd:Connector name=\"y\" kind=\"output\"><ssc:Real/></ssd:Connector>\
                 <ssd:Connector name=\"K\" kind=\"parameter\"><ssc:Real/></ssd:Connector>\
                 </ssd:Connectors></ssd:Component>"
            );
            let previous =
                if j == 0 { ("".to_owned(), "in") } else { (format!("g{}", j - 1), "y") };
            connection(&mut links, (&previous.0, previous.1), (&g, "u"), &mut count);
            connection(&mut links, ("", "Kp"), (&g, "K"), &mut count);
            connection(&mut links, (&g, "y"), ("", &format!("o{j}")), &mut count);
        }
        let _ = writeln!(
            subsystems,
            "<ssd:System name=\"s{k}\"><ssd:Connectors>{connectors}</ssd:Connectors>\
             <ssd:Elements>{elements}</ssd:Elements><ssd:Connections>{links}</ssd:Connections></ssd:System>"
        );
    }
    let mut root_connectors =
        String::from("<ssd:Connector name=\"K\" kind=\"parameter\"><ssc:Real/></ssd:Connector>\n");
    let mut links = String::new();
    for k in 0..SUBSYSTEMS {
        let s = format!("s{k}");
        connection(&mut links, ("", "K"), (&s, "Kp"), &mut count);
        if k > 0 {
            connection(
                &mut links,
                (&format!("s{}", k - 1), &format!("o{}", GAINS - 1)),
                (&s, "in"),
                &mut count,
            );
        }
    }
    let mut monitor = 0;
    'fan_out: loop {
        for k in 0..SUBSYSTEMS {
            for j in 0..GAINS {
                if count == CONNECTIONS {
                    break 'fan_out;
                }
                let m = format!("m{monitor}");
                let _ = writeln!(
                    root_connectors,
                    "<ssd:Connector name=\"{m}\" kind=\"output\"><ssc:Real/></ssd:Connector>"
                );
                connection(&mut links, (&format!("s{k}"), &format!("o{j}")), ("", &m), &mut count);
                monitor += 1;
            }
        }
    }
    let text = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="large">
<ssd:System name="root">
<ssd:Connectors>{root_connectors}</ssd:Connectors>
<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
<ssv:ParameterSet version="1.0" name="gains"><ssv:Parameters>
<ssv:Parameter name="K"><ssv:Real value="1.001"/></ssv:Parameter>
</ssv:Parameters></ssv:ParameterSet>
</ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
<ssd:Elements>{subsystems}</ssd:Elements>
<ssd:Connections>{links}</ssd:Connections>
</ssd:System>
<ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>
"#
    );
    (text, count)
}

fn main() {
    let dir = tempfile::tempdir().unwrap();
    let resources = dir.path().join("resources");
    std::fs::create_dir_all(&resources).unwrap();
    std::fs::copy(support::fmu("Gain"), resources.join("Gain.fmu")).unwrap();
    let (text, count) = ssd();
    std::fs::write(dir.path().join("SystemStructure.ssd"), &text).unwrap();

    let mut times = Vec::new();
    let mut summary = (0, 0, 0);
    for _ in 0..5 {
        let began = Instant::now();
        let system = load::load(dir.path(), &Default::default()).unwrap();
        let plan = validate::plan(&system).unwrap();
        times.push(began.elapsed().as_secs_f64());
        let set = system.components.iter().filter(|c| !c.settings.is_empty()).count();
        summary = (plan.components.len(), plan.links.len(), set);
    }
    let median = support::median(&mut times);
    let (components, links, parameterized) = summary;
    println!(
        "ssp_load: {components} components, {count} SSD connections ({links} between \
         components after flattening, K bound on {parameterized} gains), {} kB of SSD",
        text.len() / 1024
    );
    println!("ssp_load: load + validate {:.1} ms (median of 5)", median * 1e3);
    support::record("ssp_load", &[("load_validate_s", median)]);
}
