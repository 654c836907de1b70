//! What this process, or a child of it, has used: resident memory and CPU time, from Linux's `/proc` (proc(5)),
//! and the heap in use, from glibc's allocator. The soak (`harness soak`) reads all three after each run; the FMI
//! fuzzer (tests/fuzz) limits a worker child's case by its CPU time.

use std::time::Duration;

/// Resident memory of this process, bytes (`VmRSS` of `/proc/self/status`, in kB).
pub fn resident_bytes() -> Result<u64, String> {
    let status = std::fs::read_to_string("/proc/self/status").map_err(|e| format!("/proc/self/status: {e}"))?;
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().strip_suffix("kB"))
        .and_then(|kb| kb.trim().parse::<u64>().ok())
        .map(|kb| kb * 1024)
        .ok_or_else(|| "/proc/self/status: no VmRSS line in kB".to_string())
}

/// Bytes of heap this process has allocated and not freed: glibc's `mallinfo2()` (malloc(3), glibc ≥ 2.33),
/// `uordblks` (in use in the arenas, summed over all of them) + `hblkhd` (in chunks of their own `mmap`). The FMU
/// libraries allocate through the same `malloc` (a Rust cdylib uses the system allocator), so a leak anywhere in
/// the process shows here, to the byte, while the resident size also moves with what the allocator keeps or
/// returns. Declared here rather than pulling in the `libc` crate for one call.
pub fn heap_in_use_bytes() -> u64 {
    #[repr(C)]
    struct Mallinfo2 {
        arena: usize,
        ordblks: usize,
        smblks: usize,
        hblks: usize,
        hblkhd: usize,
        usmblks: usize,
        fsmblks: usize,
        uordblks: usize,
        fordblks: usize,
        keepcost: usize,
    }
    unsafe extern "C" {
        fn mallinfo2() -> Mallinfo2;
    }
    // SAFETY: mallinfo2 has no preconditions and returns its struct by value.
    let m = unsafe { mallinfo2() };
    (m.uordblks + m.hblkhd) as u64
}

/// CPU time (user + system) that process `pid` has used, from `/proc/<pid>/stat` (proc(5): fields 14 and 15, in
/// clock ticks); `None` once the process is gone.
pub fn cpu_time(pid: u32) -> Option<Duration> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // The command name (field 2) is in parentheses and may contain spaces: count fields after the last ')'.
    let rest = &stat[stat.rfind(')')? + 1..];
    let mut f = rest.split_whitespace().skip(11);
    let ticks = f.next()?.parse::<u64>().ok()? + f.next()?.parse::<u64>().ok()?;
    Some(Duration::from_secs_f64(ticks as f64 / clock_ticks_per_second()))
}

/// `sysconf(_SC_CLK_TCK)`: the unit of the times in `/proc/<pid>/stat`. Declared here rather than pulling in the
/// `libc` crate for one call; `_SC_CLK_TCK` is 2 in glibc's `<bits/confname.h>`.
fn clock_ticks_per_second() -> f64 {
    unsafe extern "C" {
        fn sysconf(name: std::ffi::c_int) -> std::ffi::c_long;
    }
    const SC_CLK_TCK: std::ffi::c_int = 2;
    // SAFETY: sysconf has no preconditions; it returns -1 for an unknown name.
    let t = unsafe { sysconf(SC_CLK_TCK) };
    if t > 0 {
        t as f64
    } else {
        100.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::process::Command;
    use std::time::Duration;

    /// The CPU time read from /proc grows by about the CPU work done, and not by sleeping. Measured on children
    /// of their own (as the fuzzer measures its worker), since the other test threads of this process use CPU
    /// while it sleeps; `None` once a child is reaped.
    #[test]
    fn cpu_time_counts_work_and_not_sleep() {
        let mut sleeper = Command::new("sleep").arg("10").spawn().expect("sleep");
        let t0 = cpu_time(sleeper.id()).expect("the sleeper's /proc/<pid>/stat");
        std::thread::sleep(Duration::from_millis(300));
        let slept = cpu_time(sleeper.id()).unwrap() - t0;
        sleeper.kill().unwrap();
        sleeper.wait().unwrap();
        assert_eq!(cpu_time(sleeper.id()), None, "reaped");
        let mut spinner = Command::new("sh").args(["-c", "while :; do :; done"]).spawn().expect("sh");
        std::thread::sleep(Duration::from_millis(400));
        let worked = cpu_time(spinner.id()).unwrap();
        spinner.kill().unwrap();
        spinner.wait().unwrap();
        assert!(slept < Duration::from_millis(50), "sleeping 300 ms used {slept:?} of CPU");
        // On a loaded machine the spinning child gets less than the whole 400 ms.
        assert!(worked > Duration::from_millis(50) && worked < Duration::from_millis(500), "{worked:?}");
        assert_eq!(cpu_time(u32::MAX), None);
    }

    #[test]
    fn heap_in_use_counts_an_allocation_until_it_is_freed() {
        let before = heap_in_use_bytes();
        let block = std::hint::black_box(vec![1u8; 8 << 20]);
        let during = heap_in_use_bytes();
        drop(block);
        let after = heap_in_use_bytes();
        // Other test threads allocate too: only this block's 8 MiB is asserted, to 1 MiB.
        assert!(during >= before + (7 << 20), "{before} → {during}");
        assert!(after + (7 << 20) <= during, "{during} → {after}");
    }

    #[test]
    fn resident_memory_grows_when_memory_is_touched() {
        let before = resident_bytes().unwrap();
        let block = std::hint::black_box(vec![1u8; 64 << 20]);
        let during = resident_bytes().unwrap();
        assert!(during >= before + (60 << 20), "{before} → {during}");
        drop(block);
    }
}
