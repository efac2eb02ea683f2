//! Parameter files: what `evaluate`, `validate` and `generalize` read, what a run writes as
//! `best_params.json` (a `controller::ControllerConfig`, the FMU's parameter file).

use std::path::Path;

use anyhow::{bail, Context};

use crate::config::RunConfig;
use crate::rundir::serde_name;

/// A parameter file as [`load_param_file`] read it.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamFile {
    /// The learned vector `[weights, gamma, w, kappa_r, kappa_phi, kappa_o, lambda]`.
    pub params: Vec<f64>,
    /// The whole controller configuration, when the file is one (`best_params.json`, the FMU's
    /// parameter file).
    pub controller: Option<controller::ControllerConfig>,
}

/// Reads a parameter vector: a `controller::ControllerConfig` (what `best_params.json` holds,
/// the FMU's parameter file), a JSON array of numbers, or an object with a `params` array.
pub fn load_params(path: &Path) -> anyhow::Result<Vec<f64>> {
    Ok(load_param_file(path)?.params)
}

/// [`load_params`], keeping the controller configuration when the file is one.
pub fn load_param_file(path: &Path) -> anyhow::Result<ParamFile> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read parameter file {}", path.display()))?;
    let value: serde_json::Value = serde_json::from_str(&text)
        .with_context(|| format!("parameter file {} is not valid JSON", path.display()))?;
    let array = match &value {
        serde_json::Value::Array(_) => &value,
        serde_json::Value::Object(o) if o.contains_key("params") => &o["params"],
        serde_json::Value::Object(o) if o.contains_key("gains") || o.contains_key("gait") => {
            return controller_file(path, value);
        }
        _ => bail!(
            "parameter file {} must hold a controller configuration (best_params.json), [..] or {{\"params\": [..]}}",
            path.display()
        ),
    };
    let params = serde_json::from_value::<Vec<f64>>(array.clone()).with_context(|| {
        format!(
            "the `params` of {} must be an array of numbers",
            path.display()
        )
    })?;
    Ok(ParamFile {
        params,
        controller: None,
    })
}

/// A parameter file holding a whole controller configuration.
fn controller_file(path: &Path, value: serde_json::Value) -> anyhow::Result<ParamFile> {
    let cfg: controller::ControllerConfig = serde_json::from_value(value).with_context(|| {
        format!(
            "parameter file {} is not a valid controller configuration",
            path.display()
        )
    })?;
    cfg.validate().with_context(|| {
        format!(
            "parameter file {}: invalid controller configuration",
            path.display()
        )
    })?;
    Ok(ParamFile {
        params: cfg.param_vector(),
        controller: Some(cfg),
    })
}

/// Reads a parameter file for `cfg`, checking that its network is the one `cfg` trains (the
/// error names the flags that fix it); a controller file with another gait only warns, as
/// only its learned vector is used.
pub fn load_params_for(path: &Path, cfg: &RunConfig) -> anyhow::Result<Vec<f64>> {
    let file = load_param_file(path)?;
    let expected = cfg.base_controller();
    if let Some(c) = &file.controller {
        if c.network != expected.network {
            bail!(
                "{} holds a controller whose network reads {} input(s) through {} hidden neuron(s), but --sensor {} with network.hidden = {} reads {} through {}; give the matching --sensor (and --config with [network] hidden)",
                path.display(),
                c.network.inputs.len(),
                c.network.hidden,
                serde_name(&cfg.sensor),
                cfg.network.hidden,
                expected.network.inputs.len(),
                expected.network.hidden
            );
        }
        if c.gait != expected.gait {
            log::warn!(
                "{}: its gait differs from the paper's open-loop gait; only its learned vector (weights and gains) is used",
                path.display()
            );
        }
    }
    if file.params.len() != cfg.parameter_count() {
        bail!(
            "{} has {} parameters, but --sensor {} with {} hidden neurons needs {}; give the run's --sensor and --config",
            path.display(),
            file.params.len(),
            serde_name(&cfg.sensor),
            cfg.network.hidden,
            cfg.parameter_count()
        );
    }
    Ok(file.params)
}
