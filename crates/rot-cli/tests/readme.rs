//! The README's examples of `rot` stay true: every `console` block of README.md is run, each
//! `$ ` line through `sh` in the repository's root with the built `rot` first on PATH, and
//! its output (stdout and stderr as one stream) compared with the lines shown under it.

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The `(command, expected output)` pairs of the README's `console` blocks.
fn examples(readme: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut in_block = false;
    for line in readme.lines() {
        if line.starts_with("```console") {
            in_block = true;
        } else if in_block && line.starts_with("```") {
            in_block = false;
        } else if in_block {
            if let Some(cmd) = line.strip_prefix("$ ") {
                out.push((cmd.to_string(), String::new()));
            } else if let Some((_, expected)) = out.last_mut() {
                expected.push_str(line);
                expected.push('\n');
            }
        }
    }
    out
}

#[test]
fn every_rot_example_in_the_readme_prints_what_it_shows() {
    let readme = std::fs::read_to_string(root().join("README.md")).expect("README.md");
    let examples = examples(&readme);
    assert!(examples.len() >= 6, "the README shows rot's examples");
    let bin = Path::new(env!("CARGO_BIN_EXE_rot"))
        .parent()
        .unwrap()
        .to_path_buf();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    for (cmd, expected) in examples {
        let out = Command::new("sh")
            .arg("-c")
            // One stream, as a terminal shows it.
            .arg(format!("exec 2>&1; {cmd}"))
            .current_dir(root())
            .env("PATH", &path)
            .output()
            .expect("sh");
        let got = String::from_utf8(out.stdout).expect("UTF-8");
        assert_eq!(got, expected, "README example: $ {cmd}");
    }
}
