//! `uavplan`: run the planning service, plan from the command line, list algorithms.
//!
//! - `uavplan serve [--bind ADDR] [--config FILE]` — the HTTP service (default 127.0.0.1:8080)
//! - `uavplan plan SCENARIO.json [...]` — plan and print (or `--json`)
//! - `uavplan algorithms` — the algorithms and their parameters

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "uavplan", version, about = "3D UAV path planning over terrain (HMSDBO and baselines)")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Plan a scenario file and print the result.
    Plan(uavplan::cli::PlanArgs),
    /// List the algorithms and their parameters.
    Algorithms,
}

fn main() {
    let cli = Cli::parse();
    let code = match cli.command {
        Command::Plan(a) => match uavplan::cli::plan_command(&a) {
            Ok(c) => c,
            Err(e) => {
                eprintln!("error: {e}");
                2
            }
        },
        Command::Algorithms => {
            uavplan::cli::algorithms_command();
            0
        }
    };
    std::process::exit(code);
}
