//! Prints the default controller configuration (the FMU's default parameter file) as JSON.

fn main() {
    let cfg = controller::ControllerConfig::paper_open_loop();
    println!(
        "{}",
        serde_json::to_string_pretty(&cfg).expect("serializable")
    );
}
