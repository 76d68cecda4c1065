//! Behaviour tests of leapo-sim; the modules mirror `src/`.

mod batch;
mod closed_loop;
mod collision;
mod crowd;
mod detection;
mod mcap_log;
mod oracle;
mod plot;
mod predict_eval;
mod scenario;
mod settings_loader;
mod sim_predictor_choice;
mod track_file;
mod tracks;

/// Runs the `leapo-sim` binary with `args`, asserts that it succeeded (showing its stderr if not)
/// and returns its stdout.
fn run_cli<S: AsRef<std::ffi::OsStr>>(args: impl IntoIterator<Item = S>) -> Vec<u8> {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_leapo-sim"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

/// The ETH/UCY scene file `name` in `../shared/data/ethucy`, or `None` (with a visible message)
/// when it is absent.
fn ethucy_scene(name: &str) -> Option<std::path::PathBuf> {
    let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/data/ethucy")
        .join(name);
    if path.exists() {
        Some(path)
    } else {
        eprintln!("skipped: {} is absent", path.display());
        None
    }
}
