//! `agvsim sweep merge DIR... --out OUT`: the shards of one sweep joined
//! into one runs.csv (sorted by index) and sweep.json, as the unsharded
//! sweep would have written them apart from the timing. Shards of
//! different sweeps (another hash of the sweep file's text), of other
//! columns, or that share a case are refused, naming the directories.
use super::output::{self, Identity, Row};
use std::path::{Path, PathBuf};

struct Shard {
    dir: PathBuf,
    json: serde_json::Value,
    header: Vec<String>,
    rows: Vec<Row>,
}

fn read(dir: &Path) -> Result<Shard, String> {
    let path = dir.join(output::SWEEP_JSON);
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let json: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let (header, rows) = output::read_runs(&dir.join(output::RUNS))?;
    Ok(Shard { dir: dir.to_owned(), json, header, rows })
}

pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<(), String> {
    let shards = dirs.iter().map(|d| read(d)).collect::<Result<Vec<_>, _>>()?;
    let first = &shards[0];
    let hash_of = |s: &Shard| s.json["sweep"]["hash"].as_str().unwrap_or_default().to_owned();
    for s in &shards[1..] {
        if hash_of(s) != hash_of(first) {
            return Err(format!(
                "{} holds sweep {} ({}) but {} holds sweep {} ({}): shards of different sweeps are not merged",
                first.dir.display(),
                hash_of(first),
                first.json["sweep"]["file"],
                s.dir.display(),
                hash_of(s),
                s.json["sweep"]["file"]
            ));
        }
        if s.header != first.header {
            return Err(format!(
                "{} and {}: runs.csv of other columns",
                first.dir.display(),
                s.dir.display()
            ));
        }
    }
    let mut rows: Vec<Row> = Vec::new();
    let mut from: std::collections::HashMap<String, &Path> = std::collections::HashMap::new();
    for s in &shards {
        for r in &s.rows {
            if let Some(other) = from.insert(r[0].clone(), &s.dir) {
                return Err(format!(
                    "case {} is in both {} and {}",
                    r[0],
                    other.display(),
                    s.dir.display()
                ));
            }
            rows.push(r.clone());
        }
    }
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let rows = output::write_sorted(out, &first.header, rows)?;
    let text = |key: &str| first.json[key].as_str().unwrap_or_default().to_owned();
    let cases = first.json["cases"].as_u64().unwrap_or_default() as usize;
    let shards_planned: u64 =
        shards.iter().map(|s| s.json["planned"].as_u64().unwrap_or_default()).sum();
    let wall: f64 = shards.iter().map(|s| s.json["wall_s"].as_f64().unwrap_or_default()).sum();
    let id = Identity {
        file: first.json["sweep"]["file"].as_str().unwrap_or_default(),
        text: first.json["sweep"]["text"].as_str().unwrap_or_default(),
        system: &text("system"),
        cases,
        shard: None,
        planned: shards_planned as usize,
        wall,
    };
    output::write_json(out, &id, &first.header, &rows)?;
    println!(
        "{} rows of {} shards in {}",
        rows.len(),
        shards.len(),
        out.join(output::RUNS).display()
    );
    Ok(())
}
