//! Parameter files: what `evaluate`, `validate` and `generalize` read, what a run writes as
//! `best_params.json` (a `controller::ControllerConfig`, the FMU's parameter file).

use std::path::Path;

use anyhow::{bail, Context};

use crate::config::{Experiment, RunConfig, Sensor};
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

/// What a parameter file says of how to test its controller: the settings `evaluate`,
/// `validate` and `generalize` take from it unless told otherwise.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Described {
    /// The experiment it was trained in (from its training record).
    pub experiment: Option<Experiment>,
    /// The sensor its network reads (from the network's inputs, or its record).
    pub sensor: Option<Sensor>,
    /// The network's hidden neurons.
    pub hidden: Option<usize>,
    /// The camera's image regions, when the network reads the flow.
    pub flow_regions: Option<usize>,
}

impl Described {
    /// What the file at `path` says (nothing for a bare vector); an unreadable file is an
    /// error naming it.
    pub fn read(path: &Path) -> anyhow::Result<Self> {
        let Some(cfg) = load_param_file(path)?.controller else {
            return Ok(Described::default());
        };
        let record = cfg.trained.as_ref();
        fn parse<T: serde::de::DeserializeOwned>(path: &Path, what: &str, name: &str) -> Option<T> {
            serde_json::from_value(serde_json::Value::String(name.to_string()))
                .map_err(|_| {
                    log::warn!(
                        "{}: unknown {what} `{name}` in its training record",
                        path.display()
                    )
                })
                .ok()
        }
        let flow = cfg.network.inputs.flow_parts;
        Ok(Described {
            experiment: record.and_then(|r| parse(path, "experiment", &r.experiment)),
            sensor: Sensor::of_controller(&cfg)
                .or_else(|| record.and_then(|r| parse(path, "sensor", &r.sensor))),
            hidden: cfg.reflex.is_none().then_some(cfg.network.hidden),
            flow_regions: (flow > 0).then_some(flow),
        })
    }
}

/// Reads a parameter file for `cfg`, checking that its network is the one `cfg` trains (the
/// error names the flags that fix it); a controller file with another gait only warns, as
/// only its learned vector is used. A controller file's input normalization becomes `cfg`'s:
/// its weights are in the units that normalization made.
pub fn load_params_for(path: &Path, cfg: &mut RunConfig) -> anyhow::Result<Vec<f64>> {
    let file = load_param_file(path)?;
    if let Some(c) = &file.controller {
        let normalization = &mut cfg.network.input_normalization;
        if !normalization.is_identity() && *normalization != c.input_normalization {
            log::warn!(
                "{}: the configuration's network.input_normalization is replaced by the parameter file's",
                path.display()
            );
        }
        *normalization = c.input_normalization.clone();
    }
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
