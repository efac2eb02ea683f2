//! Shared by the examples: the `--flag value` command line, the benchmark lookup, the median.

use std::process::ExitCode;
use std::str::FromStr;

use optim::benchmarks::{self, Benchmark};

/// The value that follows a flag on the command line.
pub struct Value<'a> {
    flag: &'a str,
    rest: &'a mut dyn Iterator<Item = String>,
}

impl Value<'_> {
    /// The value as given.
    pub fn text(&mut self) -> Result<String, String> {
        self.rest
            .next()
            .ok_or(format!("{} needs a value", self.flag))
    }

    /// The value as a number.
    pub fn num<T: FromStr>(&mut self) -> Result<T, String> {
        let v = self.text()?;
        v.parse()
            .map_err(|_| format!("{}: `{v}` is not a valid number", self.flag))
    }
}

/// Hands every flag of the command line to `option`, with the means to take its value.
pub fn each_option(
    mut option: impl FnMut(&str, &mut Value<'_>) -> Result<(), String>,
) -> Result<(), String> {
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        option(
            &flag,
            &mut Value {
                flag: &flag,
                rest: &mut it,
            },
        )?;
    }
    Ok(())
}

/// The benchmark function called `name`; the error lists the known ones.
pub fn benchmark(name: &str) -> Result<Benchmark, String> {
    benchmarks::by_name(name).ok_or_else(|| {
        let names: Vec<_> = benchmarks::ALL.iter().map(|b| b.name).collect();
        format!("unknown function `{name}`; one of {names:?}")
    })
}

/// Runs an example's body: an error is printed under the example's name, with a failing exit
/// status.
pub fn exit_on_error(name: &str, body: impl FnOnce() -> Result<(), String>) -> ExitCode {
    match body() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{name}: {e}");
            ExitCode::FAILURE
        }
    }
}

/// The median (NaN for no values).
pub fn median(values: &[f64]) -> f64 {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}
