//! Process isolation: cases run in a worker child (`fmi-fuzz worker`) that reports each case on stdout; the
//! supervisor here catches a crash (the child dies) or a hang (no report within the case's CPU-time limit, or
//! within its wall-clock backstop, then the child is killed), regenerates the case from its seed, shrinks it with replays in fresh children
//! (`fmi-fuzz replay`), and writes the shrunk sequence as a JSON reproducer.

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use harness::process::cpu_time;

use crate::call::Call;
use crate::exec::Exec;
use crate::gen::generate;
use crate::target::Target;

/// How a case failed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FailureKind {
    /// The child died (signal or abnormal exit): a crash or abort in the FMU.
    Crash(String),
    /// No answer within the case's CPU-time limit or its wall-clock backstop ([`CaseLimit`]).
    Hang,
    /// The oracle's verdict, with the name of the failing call.
    Violation(String),
}

/// A failure, shrunk.
#[derive(Clone, Debug)]
pub struct Failure {
    pub fmu: String,
    pub seed: u64,
    pub case: u64,
    pub kind: FailureKind,
    pub message: String,
    /// Calls in the generated case and in the shrunk reproducer.
    pub calls_before: usize,
    pub calls_after: usize,
    pub reproducer: PathBuf,
}

/// Totals of one FMU.
#[derive(Clone, Debug, Default)]
pub struct Totals {
    pub cases: u64,
    pub calls: u64,
    pub failures: Vec<Failure>,
}

/// What to run.
pub struct Plan {
    /// The `fmi-fuzz` executable (for the worker and replay children).
    pub exe: PathBuf,
    pub fmus: Vec<PathBuf>,
    pub seed: u64,
    /// Stop starting new cases after this long…
    pub budget: Duration,
    /// …or after this many cases per FMU.
    pub max_cases: Option<u64>,
    pub case_limit: CaseLimit,
    /// Cases per worker child before a fresh one is started.
    pub batch: u64,
    /// Where reproducers go.
    pub out_dir: PathBuf,
}

/// How long a case may go without a report before it counts as a hang.
///
/// The limit is on the child's CPU time (user + system), because on a shared machine a starved child can spend
/// minutes of wall time on a few seconds of work: two earlier runs reported such slow-but-bounded solves as hangs
/// (BENCHMARKS.md §FMI API fuzzing). The wall-clock backstop catches a child that blocks without using the CPU
/// (a deadlock, a sleep).
#[derive(Clone, Copy, Debug)]
pub struct CaseLimit {
    pub cpu: Duration,
    pub wall: Duration,
}

impl CaseLimit {
    /// `cpu` of CPU time, with a backstop of 20 × `cpu` of wall time.
    pub fn cpu(cpu: Duration) -> CaseLimit {
        CaseLimit { cpu, wall: cpu * 20 }
    }
}

impl std::fmt::Display for CaseLimit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "no answer within {:?} of CPU time or {:?} of wall time", self.cpu, self.wall)
    }
}

/// Runs the plan: FMUs in turn, one batch each, until the budget or the case count is used up.
pub fn run(plan: &Plan) -> Result<BTreeMap<String, Totals>, String> {
    std::fs::create_dir_all(&plan.out_dir).map_err(|e| format!("cannot create {}: {e}", plan.out_dir.display()))?;
    let targets: Vec<Target> = plan.fmus.iter().map(|p| Target::load(p)).collect::<Result<_, _>>()?;
    let mut totals: BTreeMap<String, Totals> = targets.iter().map(|t| (t.id.clone(), Totals::default())).collect();
    let mut next: Vec<u64> = vec![0; targets.len()];
    let t0 = Instant::now();
    loop {
        let mut any = false;
        for (k, t) in targets.iter().enumerate() {
            let limit = plan.max_cases.unwrap_or(u64::MAX);
            if t0.elapsed() >= plan.budget || next[k] >= limit {
                continue;
            }
            any = true;
            let count = plan.batch.min(limit - next[k]);
            let deadline = plan.budget.saturating_sub(t0.elapsed());
            let (done, calls, failure) = run_batch(plan, &plan.fmus[k], next[k], count, deadline)?;
            let tot = totals.get_mut(&t.id).expect("one entry per target");
            tot.cases += done;
            tot.calls += calls;
            next[k] += done;
            if let Some((case, kind, message)) = failure {
                tot.cases += 1;
                next[k] += 1;
                let f = shrink_failure(plan, t, &plan.fmus[k], case, kind, message)?;
                eprintln!(
                    "fmi-fuzz: {}: case {case} (seed {}) FAILED: {:?}: {}; shrunk from {} to {} calls: {}",
                    f.fmu,
                    f.seed,
                    f.kind,
                    f.message,
                    f.calls_before,
                    f.calls_after,
                    f.reproducer.display()
                );
                tot.failures.push(f);
            }
        }
        if !any {
            return Ok(totals);
        }
    }
}

/// Lines a worker writes: `ok <case> <calls>`, `fail <case> <calls> <call name>\t<message>`.
enum Report {
    Ok(u64, u64),
    Fail(u64, u64, String, String),
}

fn parse_report(line: &str) -> Option<Report> {
    let mut it = line.splitn(4, ' ');
    let tag = it.next()?;
    let case = it.next()?.parse().ok()?;
    let calls = it.next()?.parse().ok()?;
    match tag {
        "ok" => Some(Report::Ok(case, calls)),
        "fail" => {
            let (name, msg) = it.next()?.split_once('\t')?;
            Some(Report::Fail(case, calls, name.to_string(), msg.to_string()))
        }
        _ => None,
    }
}

fn spawn(exe: &Path, args: &[String]) -> Result<Child, String> {
    Command::new(exe)
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .map_err(|e| format!("cannot start {}: {e}", exe.display()))
}

/// The stdout lines of `child`, each within `limit` of the previous one; `Err(())` when the limit is passed (the
/// child is then killed).
fn lines_within(child: &mut Child, limit: CaseLimit, mut on_line: impl FnMut(&str) -> bool) -> Result<(), ()> {
    const POLL: Duration = Duration::from_millis(500);
    let out = child.stdout.take().expect("piped");
    let (tx, rx) = mpsc::channel();
    let reader = std::thread::spawn(move || {
        for l in BufReader::new(out).lines() {
            let Ok(l) = l else { break };
            if tx.send(l).is_err() {
                break;
            }
        }
    });
    let pid = child.id();
    let mark = || (Instant::now(), cpu_time(pid).unwrap_or_default());
    let (mut wall0, mut cpu0) = mark();
    let r = loop {
        match rx.recv_timeout(POLL) {
            Ok(l) => {
                if !on_line(&l) {
                    break Ok(());
                }
                (wall0, cpu0) = mark();
            }
            Err(mpsc::RecvTimeoutError::Disconnected) => break Ok(()),
            Err(mpsc::RecvTimeoutError::Timeout) => {
                let cpu = cpu_time(pid).map_or(Duration::ZERO, |c| c.saturating_sub(cpu0));
                if cpu > limit.cpu || wall0.elapsed() > limit.wall {
                    let _ = child.kill();
                    break Err(());
                }
            }
        }
    };
    let _ = child.wait();
    let _ = reader.join();
    r
}

type BatchResult = (u64, u64, Option<(u64, FailureKind, String)>);

/// Cases `first..first + count` in one worker. Returns cases passed, calls, and the first failure.
fn run_batch(plan: &Plan, fmu: &Path, first: u64, count: u64, budget: Duration) -> Result<BatchResult, String> {
    let args = vec![
        "worker".to_string(),
        "--fmu".into(),
        fmu.display().to_string(),
        "--seed".into(),
        plan.seed.to_string(),
        "--first".into(),
        first.to_string(),
        "--count".into(),
        count.to_string(),
        "--seconds".into(),
        budget.as_secs_f64().to_string(),
    ];
    let mut child = spawn(&plan.exe, &args)?;
    let (mut done, mut calls, mut failure) = (0u64, 0u64, None);
    let timed_out = lines_within(&mut child, plan.case_limit, |l| match parse_report(l) {
        Some(Report::Ok(case, c)) if case == first + done => {
            done += 1;
            calls += c;
            true
        }
        Some(Report::Fail(case, c, name, msg)) => {
            calls += c;
            failure = Some((case, FailureKind::Violation(name), msg));
            false
        }
        Some(Report::Ok(..)) | None => true,
    })
    .is_err();
    let current = first + done;
    if failure.is_some() {
        return Ok((done, calls, failure));
    }
    if timed_out {
        return Ok((done, calls, Some((current, FailureKind::Hang, plan.case_limit.to_string()))));
    }
    let status = child.wait().map_err(|e| e.to_string())?;
    if done < count && !status.success() {
        let why = format!("worker exited with {status}");
        return Ok((done, calls, Some((current, FailureKind::Crash(status.to_string()), why))));
    }
    Ok((done, calls, None))
}

/// Replays `calls` in a fresh child; `None` if it passed.
fn replay_kind(plan: &Plan, fmu: &Path, calls: &[Call]) -> Result<Option<(FailureKind, String)>, String> {
    let file = plan.out_dir.join(format!("candidate-{}.json", std::process::id()));
    std::fs::write(&file, serde_json::to_vec(calls).map_err(|e| e.to_string())?)
        .map_err(|e| format!("cannot write {}: {e}", file.display()))?;
    let args = vec![
        "replay".to_string(),
        "--fmu".into(),
        fmu.display().to_string(),
        "--file".into(),
        file.display().to_string(),
    ];
    let mut child = spawn(&plan.exe, &args)?;
    let mut verdict = None;
    let hung = lines_within(&mut child, plan.case_limit, |l| {
        if let Some(Report::Fail(_, _, name, msg)) = parse_report(l) {
            verdict = Some((FailureKind::Violation(name), msg));
        }
        true
    })
    .is_err();
    let _ = std::fs::remove_file(&file);
    if hung {
        return Ok(Some((FailureKind::Hang, plan.case_limit.to_string())));
    }
    if verdict.is_some() {
        return Ok(verdict);
    }
    let status = child.wait().map_err(|e| e.to_string())?;
    if status.code() == Some(2) {
        return Err(format!("fmi-fuzz replay could not run the candidate ({status})"));
    }
    Ok((!status.success()).then(|| (FailureKind::Crash(status.to_string()), format!("replay exited with {status}"))))
}

/// Greedy shrinking (ddmin-style chunk removal, then single calls), at most 150 replays; keeps the first
/// call (the instantiate) so that every candidate has an instance.
fn shrink_failure(
    plan: &Plan,
    t: &Target,
    fmu: &Path,
    case: u64,
    kind: FailureKind,
    message: String,
) -> Result<Failure, String> {
    let original = generate(t, plan.seed, case);
    let mut best = original.clone();
    let mut message = message;
    let mut budget = 150;
    let mut chunk = best.len() / 2;
    while chunk >= 1 && budget > 0 {
        let mut i = 1;
        while i < best.len() && budget > 0 {
            let mut cand = best.clone();
            cand.drain(i..(i + chunk).min(best.len()));
            budget -= 1;
            match replay_kind(plan, fmu, &cand)? {
                Some((k, m)) if k == kind => {
                    best = cand;
                    message = m;
                }
                _ => i += chunk,
            }
        }
        chunk /= 2;
    }
    let reproducer = plan.out_dir.join(format!("{}-seed{}-case{case}.json", t.id, plan.seed));
    let mut f =
        std::fs::File::create(&reproducer).map_err(|e| format!("cannot write {}: {e}", reproducer.display()))?;
    f.write_all(&serde_json::to_vec_pretty(&best).map_err(|e| e.to_string())?).map_err(|e| e.to_string())?;
    Ok(Failure {
        fmu: t.id.clone(),
        seed: plan.seed,
        case,
        kind,
        message,
        calls_before: original.len(),
        calls_after: best.len(),
        reproducer,
    })
}

/// Address-space limit of worker and replay children: an FMU that tries to allocate without bound then fails
/// its allocation (an abort the supervisor reports as a crash) instead of pushing the machine into the OOM killer.
pub const CHILD_ADDRESS_SPACE: u64 = 4 << 30;

/// `setrlimit(RLIMIT_AS, …)` for this process.
pub fn limit_address_space(bytes: u64) -> Result<(), String> {
    #[repr(C)]
    struct RLimit {
        cur: u64,
        max: u64,
    }
    extern "C" {
        fn setrlimit(resource: i32, rlim: *const RLimit) -> i32;
    }
    const RLIMIT_AS: i32 = 9;
    // SAFETY: a valid pointer to a properly laid out struct rlimit (two u64 on 64-bit Linux).
    match unsafe { setrlimit(RLIMIT_AS, &RLimit { cur: bytes, max: bytes }) } {
        0 => Ok(()),
        _ => Err(format!("setrlimit(RLIMIT_AS, {bytes}) failed: {}", std::io::Error::last_os_error())),
    }
}

/// Case `case` of `seed` for the FMU `fmu`, as the JSON a reproducer holds.
pub fn case_json(fmu: &Path, seed: u64, case: u64) -> Result<String, String> {
    let t = Target::load(fmu)?;
    serde_json::to_string_pretty(&generate(&t, seed, case)).map_err(|e| e.to_string())
}

/// The worker: runs cases `first..first + count` of `seed` (stopping after `seconds`), one report line each,
/// stopping at the first violation.
pub fn worker(fmu: &Path, seed: u64, first: u64, count: u64, seconds: f64) -> Result<(), String> {
    limit_address_space(CHILD_ADDRESS_SPACE)?;
    let t = Target::load(fmu)?;
    let t0 = Instant::now();
    let mut out = std::io::stdout().lock();
    for case in first..first + count {
        if t0.elapsed().as_secs_f64() > seconds {
            break;
        }
        let calls = generate(&t, seed, case);
        let mut ex = Exec::new(&t);
        let r = ex.run_case(&calls);
        let line = match r {
            Ok(()) => format!("ok {case} {}", ex.calls),
            Err(v) => format!("fail {case} {} {}\t{}", ex.calls, v.call, v.to_string().replace('\n', " ")),
        };
        writeln!(out, "{line}").and_then(|()| out.flush()).map_err(|e| e.to_string())?;
        if line.starts_with("fail") {
            break;
        }
    }
    Ok(())
}

/// Replays a JSON sequence; prints a `fail` report line on a violation. Returns whether it passed.
pub fn replay(fmu: &Path, file: &Path) -> Result<bool, String> {
    limit_address_space(CHILD_ADDRESS_SPACE)?;
    let t = Target::load(fmu)?;
    let text = std::fs::read(file).map_err(|e| format!("cannot read {}: {e}", file.display()))?;
    let calls: Vec<Call> = serde_json::from_slice(&text).map_err(|e| format!("{}: {e}", file.display()))?;
    let mut ex = Exec::new(&t);
    let r = ex.run_case(&calls);
    match r {
        Ok(()) => {
            println!("ok 0 {}", ex.calls);
            Ok(true)
        }
        Err(v) => {
            println!("fail 0 {} {}\t{}", ex.calls, v.call, v.to_string().replace('\n', " "));
            Ok(false)
        }
    }
}
