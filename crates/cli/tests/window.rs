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
    let dir = std::env::temp_dir().join(format!("poisson-lab-window-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let xvfb_log = dir.join("xvfb.log");
    // Xvfb picks a free display itself and writes its number once it accepts connections
    // (`-displayfd`): a guessed number can collide with a stale lock left by a killed server.
    let mut xvfb = Command::new("Xvfb")
        .args(["-displayfd", "1", "-screen", "0", "1280x800x24", "-nolisten", "tcp"])
        .stdout(Stdio::piped())
        .stderr(std::fs::File::create(&xvfb_log).expect("Xvfb log file"))
        .spawn()
        .expect("Xvfb must be installed for the real-window test (apt-get install xvfb, or bash .ci/run)");
    let stdout = xvfb.stdout.take().expect("Xvfb stdout");
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let mut line = String::new();
        let _ = std::io::BufRead::read_line(&mut std::io::BufReader::new(stdout), &mut line);
        let _ = tx.send(line);
    });
    let display = match rx.recv_timeout(Duration::from_secs(60)) {
        Ok(line) if !line.trim().is_empty() => line.trim().to_owned(),
        other => {
            stop(&mut xvfb);
            let err = std::fs::read_to_string(&xvfb_log).unwrap_or_default();
            panic!("Xvfb did not report a display within 60 s ({other:?}): {err}");
        }
    };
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
    stop(&mut xvfb);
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

/// Ends Xvfb with SIGTERM so it removes its lock and socket (SIGKILL leaves them behind).
fn stop(xvfb: &mut std::process::Child) {
    let terminated = Command::new("kill")
        .args(["-TERM", &xvfb.id().to_string()])
        .status()
        .is_ok_and(|s| s.success());
    let t = Instant::now();
    while terminated && t.elapsed() < Duration::from_secs(5) {
        if let Ok(Some(_)) = xvfb.try_wait() {
            return;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let _ = xvfb.kill();
    let _ = xvfb.wait();
}
