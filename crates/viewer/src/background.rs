//! Work off the UI thread, as a `poll-promise` promise: the one way the panels start it.

use poll_promise::Promise;

/// Runs `work` on a thread of its own. The promise holds its result, and egui is asked for
/// a frame right after the result is in, so the frame that polls finds it.
pub fn spawn<T: Send + 'static>(
    ctx: &egui::Context,
    work: impl FnOnce() -> T + Send + 'static,
) -> Promise<T> {
    let ctx = ctx.clone();
    let (sender, promise) = Promise::new();
    std::thread::spawn(move || {
        sender.send(work());
        ctx.request_repaint();
    });
    promise
}
