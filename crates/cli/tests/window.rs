//! The real viewer binary in a real window under Xvfb: it must draw the default circle of
//! samples (not a blank or an error screen). Needs `Xvfb` (`bash .ci/run` installs it);
//! `POISSON_LAB_SKIP_WINDOW=1` is a local opt-out that says it skipped.

mod common;

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[test]
fn viewer_draws_the_default_circle() {
    if std::env::var_os("POISSON_LAB_SKIP_WINDOW").is_some_and(|v| v == "1") {
        eprintln!("SKIPPED: POISSON_LAB_SKIP_WINDOW=1 is set, the real-window test did not run");
        return;
    }
    let display = 90 + (std::process::id() % 100);
    let mut xvfb = Command::new("Xvfb")
        .args([format!(":{display}"), "-screen".into(), "0".into(), "1280x800x24".into(), "-nolisten".into(), "tcp".into()])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("Xvfb must be installed for the real-window test (apt-get install xvfb, or bash .ci/run)");
    let socket = format!("/tmp/.X11-unix/X{display}");
    let t = Instant::now();
    while !std::path::Path::new(&socket).exists() && t.elapsed() < Duration::from_secs(20) {
        std::thread::sleep(Duration::from_millis(100));
    }
    let dir = std::env::temp_dir().join(format!("poisson-lab-window-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let shot = dir.join("shot.png");
    let xdg = dir.join("xdg");
    std::fs::create_dir_all(&xdg).expect("xdg dir");
    let mut child = common::bin()
        .env("DISPLAY", format!(":{display}"))
        .env("XDG_RUNTIME_DIR", &xdg)
        .env("XDG_DATA_HOME", &dir)
        .env("HOME", &dir)
        .env_remove("WAYLAND_DISPLAY")
        .env("POISSON_LAB_SCREENSHOT", &shot)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("viewer starts");
    let t = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("wait") {
            break Some(s);
        }
        if t.elapsed() > Duration::from_secs(120) {
            let _ = child.kill();
            break None;
        }
        std::thread::sleep(Duration::from_millis(200));
    };
    let _ = xvfb.kill();
    let _ = xvfb.wait();
    let stderr = child
        .wait_with_output()
        .map(|o| String::from_utf8_lossy(&o.stderr).into_owned())
        .unwrap_or_default();
    assert!(
        status.is_some(),
        "the viewer did not finish within 120 s: {stderr}"
    );
    let img = image::open(&shot)
        .unwrap_or_else(|e| panic!("no screenshot at {}: {e}; stderr: {stderr}", shot.display()))
        .to_rgba8();
    let (w, h) = img.dimensions();
    assert!(w >= 800 && h >= 600, "{w}x{h}");
    // The canvas is the middle of the window: bright sample pixels fill a disk there and leave
    // the canvas corners dark.
    let bright = |x0: u32, y0: u32, x1: u32, y1: u32| {
        let mut n = 0usize;
        let mut total = 0usize;
        for y in y0..y1 {
            for x in x0..x1 {
                let p = img.get_pixel(x, y);
                n += usize::from(p[0] > 150 && p[1] > 150 && p[2] > 100);
                total += 1;
            }
        }
        n as f64 / total as f64
    };
    let (cx, cy) = (w / 2, h / 2);
    let centre = bright(cx - 100, cy - 100, cx + 100, cy + 100);
    let corner = bright(cx - 390, cy - 390, cx - 330, cy - 330);
    assert!(
        centre > 0.03,
        "no samples drawn in the centre: bright fraction {centre}"
    );
    assert!(
        corner < 0.3 * centre,
        "the corner is as bright as the centre: not a circle ({corner} vs {centre})"
    );
}
