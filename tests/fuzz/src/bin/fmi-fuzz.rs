//! `fmi-fuzz`: drives the packed FMUs through their FMI 2.0 C API (docs/fmi.md §Fuzzing and soak).
//!
//! - `fmi-fuzz run [--fmu-dir DIR] [--fmu ID] [--minutes M] [--cases N] [--seed S] [--case-timeout SECS]
//!   [--out DIR]`: generated call sequences until the time or case budget is used (a case that uses more than
//!   `--case-timeout` CPU-seconds, default 120, or 20 × that of wall time, without a report is a hang); prints cases, calls and
//!   failures per FMU (exit code 1 if any failed), reproducers in `--out` (default `target/fuzz`);
//! - `fmi-fuzz replay --fmu FILE.fmu --file CASE.json`: one reproducer;
//! - `fmi-fuzz case --fmu FILE.fmu --seed S --case I`: prints the generated case as a reproducer;
//! - `fmi-fuzz soak --fmu FILE.fmu [--cycles N] [--warmup N] [--reload yes]`: the instantiate → … → free cycle
//!   (with `--reload yes` each on a fresh dlopen/dlclose of the library, as fmpy does), resident memory before and
//!   after;
//! - `fmi-fuzz worker …`: internal, the child process of `run`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Duration;

use cislunar_fmi_fuzz::{driver, soak, target};

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// `--name value` options.
struct Opts(Vec<(String, String)>);

impl Opts {
    fn parse(args: &[String]) -> Result<Opts, String> {
        let mut v = Vec::new();
        let mut it = args.iter();
        while let Some(a) = it.next() {
            let Some(k) = a.strip_prefix("--") else { return Err(format!("unexpected argument {a}")) };
            let val = it.next().ok_or_else(|| format!("--{k} needs a value"))?;
            v.push((k.to_string(), val.clone()));
        }
        Ok(Opts(v))
    }

    fn get(&self, k: &str) -> Option<&str> {
        self.0.iter().rev().find(|(n, _)| n == k).map(|(_, v)| v.as_str())
    }

    fn num<T: std::str::FromStr>(&self, k: &str, default: T) -> Result<T, String> {
        match self.get(k) {
            None => Ok(default),
            Some(v) => v.parse().map_err(|_| format!("--{k} {v}: not a number")),
        }
    }

    fn path(&self, k: &str) -> Result<PathBuf, String> {
        self.get(k).map(PathBuf::from).ok_or_else(|| format!("--{k} is required"))
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let r = match args.first().map(String::as_str) {
        Some(cmd @ ("run" | "worker" | "replay" | "soak" | "case")) => {
            Opts::parse(&args[1..]).and_then(|o| match cmd {
                "run" => run(&o),
                "worker" => driver::worker(
                    &o.path("fmu")?,
                    o.num("seed", 0)?,
                    o.num("first", 0)?,
                    o.num("count", 1)?,
                    o.num("seconds", f64::INFINITY)?,
                )
                .map(|()| ExitCode::SUCCESS),
                "replay" => driver::replay(&o.path("fmu")?, &o.path("file")?).map(|ok| {
                    if ok {
                        ExitCode::SUCCESS
                    } else {
                        ExitCode::FAILURE
                    }
                }),
                "case" => driver::case_json(&o.path("fmu")?, o.num("seed", 0)?, o.num("case", 0)?).map(|j| {
                    println!("{j}");
                    ExitCode::SUCCESS
                }),
                _ => run_soak(&o),
            })
        }
        _ => {
            Err("usage: fmi-fuzz run|replay|soak [--option value]... (see the doc comment of src/bin/fmi-fuzz.rs)"
                .into())
        }
    };
    r.unwrap_or_else(|e| {
        eprintln!("fmi-fuzz: {e}");
        ExitCode::from(2)
    })
}

fn run(o: &Opts) -> Result<ExitCode, String> {
    let dir = o.get("fmu-dir").map_or_else(|| workspace_root().join("target/fmu"), PathBuf::from);
    let seed = match o.get("seed") {
        Some(_) => o.num("seed", 0)?,
        None => std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(1, |d| d.as_secs()),
    };
    let minutes: f64 = o.num("minutes", 1.0)?;
    let plan = driver::Plan {
        exe: std::env::current_exe().map_err(|e| format!("cannot find this executable: {e}"))?,
        fmus: target::fmu_files(&dir, o.get("fmu"))?,
        seed,
        budget: Duration::from_secs_f64(minutes * 60.0),
        max_cases: o.get("cases").map(|_| o.num("cases", 0)).transpose()?,
        case_limit: driver::CaseLimit::cpu(Duration::from_secs_f64(o.num("case-timeout", 120.0)?)),
        batch: 200,
        out_dir: o.get("out").map_or_else(|| workspace_root().join("target/fuzz"), PathBuf::from),
    };
    println!("fmi-fuzz: seed {seed}, {minutes} min, {} FMUs from {}", plan.fmus.len(), dir.display());
    let t0 = std::time::Instant::now();
    let totals = driver::run(&plan)?;
    println!("fmi-fuzz: {:.1} min", t0.elapsed().as_secs_f64() / 60.0);
    println!("{:<24} {:>9} {:>12} {:>9}", "FMU", "cases", "calls", "failures");
    let mut failed = 0;
    for (id, t) in &totals {
        println!("{id:<24} {:>9} {:>12} {:>9}", t.cases, t.calls, t.failures.len());
        failed += t.failures.len();
    }
    let (cases, calls): (u64, u64) = totals.values().fold((0, 0), |(a, b), t| (a + t.cases, b + t.calls));
    println!("{:<24} {cases:>9} {calls:>12} {failed:>9}", "total");
    for f in totals.values().flat_map(|t| &t.failures) {
        println!(
            "FAILURE {} seed {} case {}: {:?}: {}\n  reproduce: fmi-fuzz replay --fmu {} --file {}",
            f.fmu,
            f.seed,
            f.case,
            f.kind,
            f.message,
            dir.join(format!("{}.fmu", f.fmu)).display(),
            f.reproducer.display()
        );
    }
    Ok(if failed == 0 { ExitCode::SUCCESS } else { ExitCode::FAILURE })
}

fn run_soak(o: &Opts) -> Result<ExitCode, String> {
    let t = target::Target::load(&o.path("fmu")?)?;
    let reload = o.get("reload").is_some_and(|v| v == "yes");
    let s = soak::soak(&t, o.num("warmup", 200)?, o.num("cycles", 5000)?, reload)?;
    println!(
        "soak {} reload {} cycles {} rss_before {} rss_after {} growth {} seconds {:.2}",
        t.id,
        if reload { "yes" } else { "no" },
        s.cycles,
        s.before,
        s.after,
        s.growth(),
        s.seconds
    );
    Ok(ExitCode::SUCCESS)
}
