//! The master's logger, bound to one instance, and the log categories every FMU of this project
//! declares in its model description and honours in `fmi2SetDebugLogging`.

use crate::error::FmiError;
use crate::fmi2::{Fmi2CallbackLogger, Fmi2ComponentEnvironment, Fmi2Status};
use std::ffi::{c_char, CString};

/// Logging categories: name and description, in [`Category`] order.
pub const LOG_CATEGORIES: [(&str, &str); 3] = [
    (
        "logStatusError",
        "Errors: misuse of the FMI API and failed computations (always on)",
    ),
    (
        "logStatusWarning",
        "Warnings: recoverable oddities, e.g. a missing parameter file",
    ),
    ("logCalls", "Every FMI function call, by name"),
];

/// Index of a category in [`LOG_CATEGORIES`].
#[derive(Debug, Clone, Copy)]
pub enum Category {
    /// `logStatusError`.
    Error = 0,
    /// `logStatusWarning`.
    Warning = 1,
    /// `logCalls`.
    Calls = 2,
}

/// The master's logger, bound to this instance's name.
pub struct Logger {
    callback: Fmi2CallbackLogger,
    environment: Fmi2ComponentEnvironment,
    instance_name: CString,
    /// Enabled flag per entry of [`LOG_CATEGORIES`].
    enabled: [bool; LOG_CATEGORIES.len()],
}

impl Logger {
    /// A logger; errors are logged whatever `logging_on` says, until the master turns the
    /// `logStatusError` category off with `fmi2SetDebugLogging`.
    pub fn new(
        callback: Fmi2CallbackLogger,
        environment: Fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback,
            environment,
            instance_name: to_cstring(instance_name),
            enabled: [true, logging_on, logging_on],
        }
    }

    /// Log `message` under `category` if the category is enabled.
    pub fn log(&self, category: Category, status: Fmi2Status, message: &str) {
        if !self.enabled[category as usize] {
            return;
        }
        if let Some(cb) = self.callback {
            let cat = to_cstring(LOG_CATEGORIES[category as usize].0);
            // The logger's message is a printf format. The text is passed as the format with '%'
            // doubled, rather than through "%s", because masters that cannot read C varargs
            // (Python's ctypes: fmpy) print the format string as it is.
            let msg = to_cstring(&message.replace('%', "%%"));
            // SAFETY: the callback is the master's fmi2CallbackLogger; every pointer is a valid
            // NUL-terminated string that outlives the call, and the format has no conversions.
            unsafe {
                cb(
                    self.environment,
                    self.instance_name.as_ptr(),
                    status,
                    cat.as_ptr(),
                    msg.as_ptr() as *const c_char,
                )
            };
        }
    }

    /// Log a warning (under `logStatusWarning`).
    pub fn warn(&self, message: &str) {
        self.log(Category::Warning, Fmi2Status::Warning, message);
    }

    /// Whether a category is enabled.
    pub fn enabled(&self, category: Category) -> bool {
        self.enabled[category as usize]
    }

    /// `fmi2SetDebugLogging`: with no categories, all follow `on`; otherwise the named ones.
    pub fn set(&mut self, on: bool, categories: &[String]) -> Result<(), FmiError> {
        if categories.is_empty() {
            self.enabled = [on; LOG_CATEGORIES.len()];
            return Ok(());
        }
        let mut indices = Vec::new();
        for c in categories {
            let k = LOG_CATEGORIES
                .iter()
                .position(|(name, _)| name == c)
                .ok_or_else(|| FmiError::UnknownCategory {
                    name: c.clone(),
                    known: LOG_CATEGORIES.map(|(n, _)| n).join(", "),
                })?;
            indices.push(k);
        }
        for k in indices {
            self.enabled[k] = on;
        }
        Ok(())
    }
}

/// A C string from any text (NULs replaced).
pub fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).expect("NULs replaced")
}
