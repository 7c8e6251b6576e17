//! What a user expects of any command-line tool: `--version` with the git
//! commit, the same in summary.json, and shell completions.

mod common;

use common::{agvsim, project_system, run, stderr, summary};

/// The commit as git names it here, as `--version` should print it (`None`
/// outside a git checkout, where the build says `unknown`).
fn git_commit() -> Option<String> {
    let out = std::process::Command::new("git")
        .args(["rev-parse", "--short=12", "HEAD"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .ok()?;
    out.status.success().then(|| String::from_utf8_lossy(&out.stdout).trim().to_owned())
}

#[test]
fn the_version_names_the_release_and_the_commit_and_summary_json_carries_them() {
    let out = agvsim(&["--version"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(text.starts_with(&format!("agvsim {} (", env!("CARGO_PKG_VERSION"))), "{text}");
    let commit = git_commit();
    // The build's commit is this checkout's (maybe `-dirty`), or unknown.
    let want = commit.clone().unwrap_or_else(|| "unknown".to_owned());
    assert!(text.contains(&format!("({want}")), "{text} vs {commit:?}");

    let (_dir, path) = project_system("closed_loop.toml", &[]);
    let (out, dir) = run(&path, &["--stop", "0.01"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let s = summary(&dir);
    assert_eq!(s["agvsim"]["version"], env!("CARGO_PKG_VERSION"));
    let recorded = s["agvsim"]["commit"].as_str().unwrap().to_owned();
    assert!(recorded.starts_with(&want), "{recorded} vs {want}");
}

#[test]
fn completions_know_the_commands_and_refuse_an_unknown_shell() {
    for shell in ["bash", "zsh", "fish"] {
        let out = agvsim(&["completions", shell]);
        assert!(out.status.success(), "{shell}: {}", stderr(&out));
        let script = String::from_utf8_lossy(&out.stdout);
        for command in ["run", "inverse", "envelope", "design", "export-ssp"] {
            assert!(script.contains(command), "{shell} completions lack {command}");
        }
    }
    let out = agvsim(&["completions", "tcsh"]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("possible values"), "{}", stderr(&out));
}
