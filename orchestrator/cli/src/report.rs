//! `report.html`: one self-contained page a command writes into its
//! `--out` (no network, no script, no external file: the plots' SVG markup
//! is inlined), readable in any browser. [`Page`] builds it from headings,
//! tables, paragraphs, plots and links; [`run_page`] is `agvsim run`'s.
//!
//! `--open` opens the report the process wrote ([`open_written`]), kept
//! by [`Page::write`]: so a command opens nothing stale when it ends
//! before its report or runs in a mode that writes none (`sweep --list`),
//! and the commands need not hand the path back.
use agvsim_engine::execution::{Outcome, RunReport};
use agvsim_engine::plan::Plan;
use agvsim_engine::system::{Number, System, Value};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The report's name in a run's directory.
pub const REPORT: &str = "report.html";

/// The report this process wrote last.
static WRITTEN: Mutex<Option<PathBuf>> = Mutex::new(None);

/// `--open`: the report this process wrote, in the user's browser through
/// the system's handler of the file (the desktop's launcher on Linux:
/// xdg-open, then gio, gnome-open, kde-open; `open` on macOS; the shell on
/// Windows). What cannot be opened is a warning, never a failure: the
/// files are written, and the warning says where.
pub fn open_written() {
    let written = WRITTEN.lock().unwrap_or_else(|e| e.into_inner()).clone();
    let Some(path) = written else {
        eprintln!("agvsim: warning: --open: no {REPORT} was written");
        return;
    };
    // Absolute, so the launcher and the user see the same file.
    let path = std::path::absolute(&path).unwrap_or(path);
    // Waits a moment for a launcher that fails at once (xdg-open without a
    // browser), then leaves the browser running beyond this process.
    match open::that_detached(&path) {
        Ok(()) => eprintln!("agvsim: opening {} in the browser", path.display()),
        Err(e) => {
            let why = match e.kind() {
                std::io::ErrorKind::NotFound => "found no program to open it with".to_owned(),
                _ => e.to_string(),
            };
            eprintln!(
                "agvsim: warning: could not open {} in a browser ({why}); it is written, open it yourself",
                path.display()
            );
        }
    }
}

/// A page being written: its title and its body's HTML so far.
pub struct Page {
    title: String,
    body: String,
}

impl Page {
    pub fn new(title: &str) -> Self {
        let mut page = Self { title: title.to_owned(), body: String::new() };
        let _ = writeln!(page.body, "<h1>{}</h1>", escape(title));
        page
    }

    pub fn heading(&mut self, text: &str) {
        let _ = writeln!(self.body, "<h2>{}</h2>", escape(text));
    }

    pub fn paragraph(&mut self, text: &str) {
        let _ = writeln!(self.body, "<p>{}</p>", escape(text));
    }

    /// `text` as the terminal shows it (monospaced, lines kept).
    pub fn preformatted(&mut self, text: &str) {
        let _ = writeln!(self.body, "<pre>{}</pre>", escape(text));
    }

    /// A table of `header` (none if empty) and `rows` (cells as text).
    pub fn table(&mut self, header: &[&str], rows: &[Vec<String>]) {
        self.body.push_str("<table>\n");
        if !header.is_empty() {
            self.body.push_str("<tr>");
            for h in header {
                let _ = write!(self.body, "<th>{}</th>", escape(h));
            }
            self.body.push_str("</tr>\n");
        }
        for row in rows {
            self.body.push_str("<tr>");
            for cell in row {
                let _ = write!(self.body, "<td>{}</td>", escape(cell));
            }
            self.body.push_str("</tr>\n");
        }
        self.body.push_str("</table>\n");
    }

    /// A list of name and value pairs.
    pub fn facts(&mut self, facts: &[(&str, String)]) {
        let rows: Vec<Vec<String>> =
            facts.iter().map(|(k, v)| vec![(*k).to_owned(), v.clone()]).collect();
        self.table(&[], &rows);
    }

    /// The SVG file at `path`, inlined (its XML declaration dropped), with
    /// `caption` under it.
    pub fn svg(&mut self, path: &Path, caption: &str) -> Result<(), String> {
        let svg = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let start = svg.find("<svg").ok_or_else(|| format!("{}: no <svg>", path.display()))?;
        let _ = writeln!(
            self.body,
            "<figure>{}<figcaption>{}</figcaption></figure>",
            &svg[start..],
            escape(caption)
        );
        Ok(())
    }

    /// Links to files beside the report (relative names).
    pub fn links(&mut self, files: &[&str]) {
        self.body.push_str("<ul>\n");
        for f in files {
            let _ = writeln!(self.body, "<li><a href=\"{0}\">{0}</a></li>", escape(f));
        }
        self.body.push_str("</ul>\n");
    }

    /// The whole page.
    pub fn html(&self) -> String {
        format!(
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
             <title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n{}</body>\n</html>\n",
            escape(&self.title),
            self.body
        )
    }

    /// Writes the page to `path`, the report [`open_written`] opens.
    pub fn write(&self, path: &Path) -> Result<(), String> {
        std::fs::write(path, self.html()).map_err(|e| format!("{}: {e}", path.display()))?;
        *WRITTEN.lock().unwrap_or_else(|e| e.into_inner()) = Some(path.to_owned());
        Ok(())
    }
}

const STYLE: &str = "body{font-family:sans-serif;max-width:1150px;margin:2em auto;color:#222}\
table{border-collapse:collapse;margin:0.5em 0 1.5em}\
td,th{border:1px solid #ccc;padding:0.25em 0.6em;text-align:left;vertical-align:top}\
th{background:#f3f3f3}figure{margin:1em 0}figure svg{max-width:100%;height:auto}\
figcaption{color:#555;font-size:0.9em}pre{background:#f7f7f7;padding:0.8em;overflow-x:auto}";

/// `text` safe inside HTML elements and attribute values.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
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

/// A domain command's page (`agvsim inverse`, `envelope`, `design`): what
/// it printed, then each SVG among `files` (names in `out`) inline and
/// links to the others.
pub fn command_page(
    out: &Path,
    title: &str,
    printed: &str,
    files: &[String],
) -> Result<(), String> {
    let mut page = Page::new(title);
    page.paragraph(&format!("agvsim {}", agvsim_engine::VERSION));
    page.heading("Summary");
    page.preformatted(printed);
    let (svgs, others): (Vec<&String>, Vec<&String>) =
        files.iter().partition(|f| f.ends_with(".svg"));
    if !svgs.is_empty() {
        page.heading("Plots");
        for f in svgs {
            page.svg(&out.join(f), f)?;
        }
    }
    page.heading("Files");
    let others: Vec<&str> = others.iter().map(|f| f.as_str()).collect();
    page.links(&others);
    page.write(&out.join(REPORT))
}

/// `agvsim run`'s page: the system (components with the parameters it
/// sets that differ from the FMU's defaults, connections, the robot file),
/// the experiment, how the run ended, each plot, the messages the FMUs
/// logged at warning level or above, and links to the results.
pub fn run_page(
    out: &Path,
    system: &System,
    plan: &Plan,
    report: &RunReport,
) -> Result<(), String> {
    let mut page = Page::new(&format!("agvsim run {}", system.source.display()));
    page.paragraph(&format!("agvsim {}", agvsim_engine::VERSION));

    page.heading("How the run ended");
    let e = &system.experiment;
    let wall = report.wall.as_secs_f64();
    let mut ended = vec![
        ("status", report.outcome.status().to_owned()),
        ("time reached", format!("{} s of {} s", Number(report.time), Number(e.stop))),
        ("steps", report.steps.to_string()),
        ("wall time", format!("{wall:.3} s")),
    ];
    if wall > 0.0 {
        ended.push(("real-time factor", format!("{:.1}", (report.time - e.start) / wall)));
    }
    match &report.outcome {
        Outcome::Failed(error) => ended.push(("error", error.to_string())),
        Outcome::Terminated { component } => ended.push(("terminated by", component.clone())),
        Outcome::Completed | Outcome::Interrupted => {}
    }
    page.facts(&ended);

    page.heading("Experiment");
    page.facts(&[
        ("start", format!("{} s", Number(e.start))),
        ("stop", format!("{} s", Number(e.stop))),
        ("step", format!("{} s", Number(e.step))),
        ("algorithm", e.algorithm.to_string()),
        ("recorded every", format!("{} steps", system.recording.every)),
    ]);

    page.heading("System");
    let robot = system.shared.as_ref().map_or("none".to_owned(), |s| s.file.display().to_string());
    page.facts(&[("description", system.source.display().to_string()), ("robot file", robot)]);
    page.table(&["component", "FMU", "set here (FMU default)"], &components(plan));
    let connections: Vec<Vec<String>> =
        system.connections.iter().map(|c| vec![c.from.to_string(), c.to.to_string()]).collect();
    page.table(&["from", "to"], &connections);

    page.heading("Plots");
    for p in &system.plots {
        let path = out.join(&p.file);
        if path.exists() {
            page.svg(&path, &p.file.display().to_string())?;
        }
    }

    page.heading("Messages of the FMUs");
    let messages = &report.messages;
    if messages.kept.is_empty() {
        page.paragraph("None at warning level or above.");
    } else {
        let rows: Vec<Vec<String>> = (messages.kept.iter())
            .map(|m| vec![m.component.clone(), m.status.to_owned(), m.text.clone()])
            .collect();
        page.table(&["component", "status", "message"], &rows);
        if messages.dropped > 0 {
            page.paragraph(&format!("… and {} more, not kept.", messages.dropped));
        }
    }

    page.heading("Files");
    page.links(&["results.csv", "summary.json"]);
    page.write(&out.join(REPORT))
}

/// Each component's row: its name, its FMU and the values the system sets
/// that differ from the FMU's start values.
fn components(plan: &Plan) -> Vec<Vec<String>> {
    plan.components
        .iter()
        .map(|c| {
            let md = c.fmu.model_description();
            let changed: Vec<String> = (c.settings.iter())
                .filter_map(|(v, value)| {
                    let var = md
                        .model_variables
                        .variables
                        .iter()
                        .find(|s| s.value_reference == v.vr && s.kind() == Some(v.kind))?;
                    let default = start_of(var);
                    (default.as_ref() != Some(value)).then(|| {
                        let was = default.map_or("none".to_owned(), |d| d.to_string());
                        format!("{} = {value} ({was})", var.name)
                    })
                })
                .collect();
            vec![c.name.clone(), c.fmu.path().display().to_string(), changed.join(", ")]
        })
        .collect()
}

/// A variable's start value in its modelDescription.
fn start_of(v: &fmi2::schema::ScalarVariable) -> Option<Value> {
    if let Some(r) = &v.real {
        return r.start.map(Value::Real);
    }
    if let Some(i) = &v.integer {
        return i.start.map(|s| Value::Integer(s.into()));
    }
    if let Some(b) = &v.boolean {
        return b.start.map(Value::Boolean);
    }
    v.string.as_ref().and_then(|s| s.start.clone()).map(Value::String)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_is_escaped_and_the_page_is_whole() {
        let mut page = Page::new("a < b & \"c\"");
        page.table(&["x"], &[vec!["<script>".to_owned()]]);
        let html = page.html();
        assert!(html.starts_with("<!DOCTYPE html>") && html.trim_end().ends_with("</html>"));
        assert!(html.contains("<h1>a &lt; b &amp; &quot;c&quot;</h1>"), "{html}");
        assert!(html.contains("<td>&lt;script&gt;</td>") && !html.contains("<script>"));
        // Self-contained: nothing is fetched.
        assert!(!html.contains("http") && !html.contains("src="));
    }
}
