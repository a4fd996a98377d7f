use clap::Parser;

fn main() {
    let cli = hylo::cli::Cli::parse();
    std::process::exit(hylo::cli::run(cli));
}
