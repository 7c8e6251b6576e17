//! Records the git commit the engine is built from (`AGVSIM_COMMIT`, for
//! `agvsim --version` and summary.json): `git rev-parse`'s short hash, with
//! `-dirty` when the work tree has changes, or `unknown` outside a git
//! checkout (a crate unpacked from an archive).
use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok()?;
    out.status.success().then(|| String::from_utf8_lossy(&out.stdout).trim().to_owned())
}

fn main() {
    let commit = match git(&["rev-parse", "--short=12", "HEAD"]) {
        Some(hash) => {
            let clean = Command::new("git")
                .args(["diff-index", "--quiet", "HEAD", "--"])
                .status()
                .is_ok_and(|s| s.success());
            if clean {
                hash
            } else {
                format!("{hash}-dirty")
            }
        }
        None => "unknown".to_owned(),
    };
    println!("cargo:rustc-env=AGVSIM_COMMIT={commit}");
    // A new commit or checkout moves HEAD or the branch it names.
    if let Some(dir) = git(&["rev-parse", "--absolute-git-dir"]) {
        println!("cargo:rerun-if-changed={dir}/HEAD");
        println!("cargo:rerun-if-changed={dir}/index");
        // Branch refs live in the common directory (the main checkout's
        // `.git` when this is a `git worktree`).
        let common = git(&["rev-parse", "--path-format=absolute", "--git-common-dir"]);
        if let (Some(branch), Some(common)) = (git(&["symbolic-ref", "-q", "HEAD"]), common) {
            println!("cargo:rerun-if-changed={common}/{branch}");
        }
    }
}
