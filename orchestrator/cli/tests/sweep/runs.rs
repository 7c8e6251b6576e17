//! How the runs are driven: resume, shards and merge, worker processes and
//! Ctrl-C, each keeping runs.csv whole.
use crate::common::{agvsim, fmu, stderr};
use crate::*;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[test]
fn resume_runs_only_the_cases_missing_from_runs_csv() {
    let (dir, file) = sweep_dir(FIRST_ORDER, GRID);
    let out = dir.path().join("out");
    assert!(sweep(&file, &out, &[]).status.success());
    let full = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    let lines: Vec<&str> = full.lines().collect();
    // Keep cases 0-4, case 2 with a stale hash (an edited input).
    let mut partial: Vec<String> = lines[..6].iter().map(|l| l.to_string()).collect();
    let hash = runs(&out)[2]["hash"].clone();
    partial[3] = partial[3].replace(&hash, "0000000000000000");
    let mut marked: Vec<String> =
        partial.iter().map(|l| format!("{},9.999", &l[..l.rfind(',').unwrap()])).collect();
    marked[0] = partial[0].clone();
    std::fs::write(out.join("runs.csv"), marked[..].join("\n") + "\n").unwrap();
    let refused = sweep(&file, &out, &[]);
    assert!(
        !refused.status.success() && stderr(&refused).contains("--resume"),
        "{}",
        stderr(&refused)
    );
    let o = sweep(&file, &out, &["--resume"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let rows = runs(&out);
    assert_eq!(rows.len(), 12);
    // The kept rows are the marked ones, the stale one was run again.
    let wall: Vec<&str> = rows.iter().map(|r| r["wall_s"].as_str()).collect();
    assert_eq!(wall[..5].iter().filter(|w| **w == "9.999").count(), 4, "{wall:?}");
    assert_ne!(wall[2], "9.999");
    assert!(wall[5..].iter().all(|w| *w != "9.999"));
    assert_eq!(rows[2]["hash"], hash);
    assert_eq!(without_timing(&out.join("runs.csv")), {
        let tmp = dir.path().join("full.csv");
        std::fs::write(&tmp, &full).unwrap();
        without_timing(&tmp)
    });
}

#[test]
fn shards_merged_equal_the_whole_sweep_apart_from_timing() {
    let (dir, file) = sweep_dir(FIRST_ORDER, GRID);
    let d = dir.path();
    for (extra, name) in
        [(vec![], "whole"), (vec!["--shard", "0/2"], "s0"), (vec!["--shard", "1/2"], "s1")]
    {
        let o = sweep(&file, &d.join(name), &extra);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let indices: Vec<f64> = runs(&d.join("s1")).iter().map(|r| number(r, "index")).collect();
    assert_eq!(indices, [1.0, 3.0, 5.0, 7.0, 9.0, 11.0]);
    let listed: Vec<u64> =
        list(&file, &["--shard", "1/2"]).iter().map(|c| c["index"].as_u64().unwrap()).collect();
    assert_eq!(listed, [1, 3, 5, 7, 9, 11]);
    let merged = d.join("merged");
    let o = agvsim(&[
        "sweep",
        "merge",
        d.join("s1").to_str().unwrap(),
        d.join("s0").to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in ["runs.csv", "sweep.json"] {
        assert_eq!(
            without_timing(&merged.join(f)),
            without_timing(&d.join("whole").join(f)),
            "{f}"
        );
    }
    // Another sweep's shard is refused, naming both directories.
    let other = file.with_file_name("other.toml");
    std::fs::write(&other, GRID.replace("[0.5, 1.2]", "[0.5, 1.3]")).unwrap();
    assert!(sweep(&other, &d.join("o1"), &["--shard", "1/2"]).status.success());
    let o = agvsim(&[
        "sweep",
        "merge",
        d.join("s0").to_str().unwrap(),
        d.join("o1").to_str().unwrap(),
        "--out",
        d.join("bad").to_str().unwrap(),
    ]);
    let e = stderr(&o);
    assert!(!o.status.success());
    assert!(e.contains(&format!("{} holds sweep", d.join("s0").display())), "{e}");
    assert!(e.contains(&format!("but {} holds sweep", d.join("o1").display())), "{e}");
}

#[test]
fn worker_processes_give_the_rows_of_in_process_cases() {
    let (dir, file) = sweep_dir(FIRST_ORDER, GRID);
    let d = dir.path();
    assert!(sweep(&file, &d.join("threads"), &[]).status.success());
    let o = sweep(&file, &d.join("processes"), &["--processes", "--jobs", "2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        without_timing(&d.join("processes/runs.csv")),
        without_timing(&d.join("threads/runs.csv"))
    );
    // An FMU that says it can be instantiated once per process sends every case to a worker.
    let once = d.join("OnceFirstOrder.fmu");
    common::zipped::repackage(&fmu("FirstOrder"), &once, |md| {
        md.replace(
            "canBeInstantiatedOnlyOncePerProcess=\"false\"",
            "canBeInstantiatedOnlyOncePerProcess=\"true\"",
        )
    });
    let system = std::fs::read_to_string(d.join("system.toml"))
        .unwrap()
        .replace(&fmu("FirstOrder"), once.to_str().unwrap());
    std::fs::write(d.join("system.toml"), system).unwrap();
    let o = sweep(&file, &d.join("once"), &["--jobs", "2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("each case runs in a worker process: FirstOrder can be instantiated only once per process"), "{}", stderr(&o));
    assert_eq!(
        without_timing(&d.join("once/runs.csv")),
        without_timing(&d.join("threads/runs.csv"))
    );
}

#[test]
fn sigint_stops_after_the_cases_in_flight_keeping_every_row_and_resume_finishes() {
    // Eight cases of about 0.3 s each (1e-4 s steps over 30 s), one at a time.
    let system = FIRST_ORDER.replace("stop = 1.0\nstep = 0.01", "stop = 30.0\nstep = 1e-4");
    let text = "system = \"system.toml\"\n[[dimension]]\nvariable = \"src.k\"\nvalues = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]\n[[metric]]\nname = \"y_end\"\nfinal = \"src.y\"\n";
    let (dir, file) = sweep_dir(&system, text);
    let out = dir.path().join("out");
    let mut child = Command::new(env!("CARGO_BIN_EXE_agvsim"))
        .args([
            "sweep",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--quiet",
            "--jobs",
            "1",
        ])
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let began = Instant::now();
    while std::fs::read_to_string(out.join("runs.csv")).map_or(0, |t| t.lines().count()) < 2 {
        assert!(began.elapsed() < Duration::from_secs(60), "no row");
        std::thread::sleep(Duration::from_millis(10));
    }
    assert!(Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap()
        .success());
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130));
    let rows = runs(&out);
    assert!((1..8).contains(&rows.len()), "{} rows", rows.len());
    for r in &rows {
        let k = number(r, "src.k");
        assert!((number(r, "y_end") - (-k * 30.0).exp()).abs() < 1e-12, "{r:?}");
    }
    assert_eq!(json(&out)["not_run"].as_u64(), Some(8 - rows.len() as u64));
    let o = sweep(&file, &out, &["--resume"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(runs(&out).len(), 8);
    assert_eq!(json(&out)["not_run"].as_u64(), Some(0));
}
