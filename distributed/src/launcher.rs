//! What an MPI launcher (`mpirun`, `mpiexec`, `srun`) tells the processes it starts, read from
//! their environment, in every build: a build with the `mpi` feature joins the job, a build
//! without it refuses to run as one of several copies (each would run the whole command on its
//! own, into the same run directory).

/// The environment variables that say how many processes the launcher started: Open MPI's,
/// MPICH's (Hydra, and Slurm's PMI), Slurm's own for a job step.
const WORLD_SIZE_VARIABLES: [&str; 3] =
    ["OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"];

/// Whether this process was started by an MPI launcher (`mpirun`, `mpiexec`, `srun`).
pub fn launched() -> bool {
    ["OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"]
        .iter()
        .any(|v| std::env::var_os(v).is_some())
}

/// How many processes the launcher started with this one, and the variable that says so
/// (none: not started as one of several), from the environment `var`.
pub fn world_size(var: impl Fn(&str) -> Option<String>) -> Option<(usize, &'static str)> {
    WORLD_SIZE_VARIABLES.iter().find_map(|&name| {
        let n = var(name)?.trim().parse::<usize>().ok()?;
        (n > 1).then_some((n, name))
    })
}

/// Why a build without the `mpi` feature must not run in the environment `var` (none: it may):
/// started as one of several processes, each would run the whole command on its own.
pub fn refusal_without_mpi(var: impl Fn(&str) -> Option<String>) -> Option<String> {
    let (n, name) = world_size(var)?;
    Some(format!(
        "this process is one of {n} started by an MPI launcher ({name}={n}), but this orchestrate \
         was built without the `mpi` feature, so each of them would run the whole command on its \
         own (into the same run directory); build it with `cargo build --release -p orchestrate \
         --features mpi` (needs Debian's libopenmpi-dev), or start it without the launcher"
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env<'a>(pairs: &'a [(&'a str, &'a str)]) -> impl Fn(&str) -> Option<String> + 'a {
        move |name| {
            (pairs.iter())
                .find(|(k, _)| *k == name)
                .map(|(_, v)| v.to_string())
        }
    }

    #[test]
    fn several_copies_under_any_launcher_are_refused_one_is_not() {
        for var in WORLD_SIZE_VARIABLES {
            let why = refusal_without_mpi(env(&[(var, "3")])).expect(var);
            assert!(
                why.contains(&format!("{var}=3")) && why.contains("--features mpi"),
                "{why}"
            );
            assert_eq!(refusal_without_mpi(env(&[(var, "1")])), None, "{var}");
        }
        assert_eq!(refusal_without_mpi(env(&[])), None);
        assert_eq!(refusal_without_mpi(env(&[("PMI_SIZE", "many")])), None);
    }
}
