//! Log lines on stderr, above the progress bar.

/// Log lines on stderr, printed above the progress bar when one is drawn.
struct StderrLogger {
    level: log::LevelFilter,
    /// Level for the plant's messages: it reports every fall at `info`, one line per fallen
    /// episode, which would bury a training run's progress; shown from `-v` on.
    plant_level: log::LevelFilter,
}

impl log::Log for StderrLogger {
    fn enabled(&self, m: &log::Metadata) -> bool {
        let level = if m.target().starts_with("physics_ode") {
            self.plant_level
        } else {
            self.level
        };
        m.level() <= level
    }
    fn log(&self, r: &log::Record) {
        if self.enabled(r.metadata()) {
            let line = format!("[{} {}] {}", r.level(), r.target(), r.args());
            experiments::progress::suspend_bar(|| eprintln!("{line}"));
        }
    }
    fn flush(&self) {}
}

pub(crate) fn init_logging(verbose: u8) {
    let from_env = std::env::var("RUST_LOG")
        .ok()
        .and_then(|v| v.parse::<log::LevelFilter>().ok());
    let level = match verbose {
        0 => from_env.unwrap_or(log::LevelFilter::Info),
        1 => log::LevelFilter::Debug,
        _ => log::LevelFilter::Trace,
    };
    let plant_level = if level >= log::LevelFilter::Debug {
        level
    } else {
        level.min(log::LevelFilter::Warn)
    };
    let logger = Box::leak(Box::new(StderrLogger { level, plant_level }));
    if log::set_logger(logger).is_ok() {
        log::set_max_level(level);
    }
}
