//! Issue 45's "no output change": every option set of `tests/equivalence/cases.txt` (every
//! spacing, domain, algorithm, device, count, initial points, mesh, format, streamed or not)
//! through `generate` gives the bytes it gave on 2db4e67, the commit before the redesign
//! started (`tests/equivalence/hashes.txt`, made by `scripts/equivalence_hashes.sh` there),
//! and the option sets added since (per-axis periodicity) the bytes they gave when they came;
//! the one tiled field (`streamed-field`) the bytes it gives since issue 50 tiled fields by
//! their work (`tests/equivalence/cases.txt` says so beside it).
//! The GPU cases need an adapter (lavapipe in CI).

use std::path::Path;
use std::process::Command;

#[test]
fn every_option_set_writes_the_bytes_it_wrote_before_the_redesign() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let out = Command::new("bash")
        .arg(root.join("scripts/equivalence_hashes.sh"))
        .arg(env!("CARGO_BIN_EXE_poisson-lab"))
        .output()
        .expect("bash runs the script");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let got = String::from_utf8(out.stdout).expect("UTF-8");
    let want = std::fs::read_to_string(root.join("tests/equivalence/hashes.txt"))
        .expect("tests/equivalence/hashes.txt");
    let cases = want.lines().count();
    assert!(cases >= 30, "only {cases} option sets");
    let differ: Vec<_> = got
        .lines()
        .zip(want.lines())
        .filter(|(g, w)| g != w)
        .collect();
    assert!(
        differ.is_empty() && got.lines().count() == cases,
        "{} of {cases} option sets changed (got, before): {differ:#?}",
        differ.len()
    );
}
