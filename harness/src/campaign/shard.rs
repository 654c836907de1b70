//! Sharded campaigns (issue 13): a campaign's run indices split into `M` shards, each run in its own process
//! (on its own machine), and merged into the outputs of the local run.
//!
//! A campaign of `total` tasks (runs × points or geometries, in the local run's order) gives shard `k/M` the
//! task indices `i` with `i % M == k − 1` (round-robin, so every shard gets a share of every point). Each task
//! draws its seeds from the master seed and its own run index exactly as in the local run, so a task computes
//! the same numbers wherever it runs. A shard writes into its folder:
//! - `records.cbor`: the campaign's context (what its summary needs from the system file: step, overrides, …)
//!   and its per-task records (the runs.csv row and the series the statistics and figures read), CBOR (RFC
//!   8949) via `ciborium`, which stores every f64 with its value exactly (finite values bit for bit);
//! - `manifest.json`: campaign kind, harness version, seed, runs, total tasks, `k/M`, the sha256 of each system
//!   file, the campaign parameters, and the sha256 of `records.cbor`.
//!
//! The local run is "every task as one shard, then the same merge": [`merge`] checks the shards and hands the
//! records, sorted by task index, to the campaign's own summary code, which the local run calls directly on its
//! in-memory records. Merged and local outputs are therefore the same bytes (the wall time aside).

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};

/// The manifest file of a shard folder.
pub const MANIFEST: &str = "manifest.json";
/// The record file of a shard folder.
pub const RECORDS: &str = "records.cbor";

/// Shard `k` of `m` (1-based), parsed from `k/M`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub k: usize,
    pub m: usize,
}

impl Shard {
    /// The whole campaign as one shard (the local run).
    pub const WHOLE: Shard = Shard { k: 1, m: 1 };

    /// Whether task `i` belongs to this shard.
    pub fn has(&self, i: usize) -> bool {
        i % self.m == self.k - 1
    }

    /// The task indices of this shard among `total`, ascending.
    pub fn tasks(&self, total: usize) -> Vec<usize> {
        (0..total).filter(|&i| self.has(i)).collect()
    }
}

impl std::str::FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let bad = || format!("--shard {s:?}: expected k/M with 1 <= k <= M, e.g. 2/8");
        let (k, m) = s.split_once('/').ok_or_else(bad)?;
        let (k, m): (usize, usize) = (k.trim().parse().map_err(|_| bad())?, m.trim().parse().map_err(|_| bad())?);
        if k == 0 || k > m {
            return Err(bad());
        }
        Ok(Shard { k, m })
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.k, self.m)
    }
}

/// Which campaign a shard belongs to (and so which merge reads it).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kind {
    Approach,
    Nav,
    Radionav,
    FarRange,
}

/// A system file a shard ran, with its content hash.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Input {
    pub path: String,
    pub sha256: String,
}

impl Input {
    /// `path` and the sha256 of its content.
    pub fn of(path: &Path) -> Result<Input, ShardError> {
        let bytes =
            std::fs::read(path).map_err(|e| ShardError::Io { path: path.to_path_buf(), reason: e.to_string() })?;
        Ok(Input { path: path.display().to_string(), sha256: sha256(&bytes) })
    }
}

/// What every shard of one campaign shares, and what identifies a shard.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    pub kind: Kind,
    pub harness_version: String,
    pub seed: u64,
    /// Monte Carlo runs (per point or geometry).
    pub runs: usize,
    /// Tasks of the whole campaign (runs × points).
    pub total: usize,
    pub shard: Shard,
    /// The system files (empty for `design far-range`).
    pub inputs: Vec<Input>,
    /// The campaign's parameters as given (sweep, duration, far-range grid, …).
    pub parameters: serde_json::Value,
    /// sha256 of [`RECORDS`].
    pub records_sha256: String,
    /// Wall time of the shard, s.
    pub wall_time_s: f64,
}

impl Manifest {
    /// A manifest of the campaign (shard, records hash and wall time filled in by [`write`]).
    pub fn new(
        kind: Kind,
        seed: u64,
        runs: usize,
        total: usize,
        inputs: Vec<Input>,
        parameters: serde_json::Value,
    ) -> Self {
        Manifest {
            kind,
            harness_version: env!("CARGO_PKG_VERSION").to_string(),
            seed,
            runs,
            total,
            shard: Shard::WHOLE,
            inputs,
            parameters,
            records_sha256: String::new(),
            wall_time_s: 0.0,
        }
    }
}

/// Why shards cannot be written or merged; each names the shard folder or file.
#[derive(Debug)]
pub enum ShardError {
    Io {
        path: PathBuf,
        reason: String,
    },
    /// A manifest or record file that does not parse, or whose hash is not the manifest's.
    Corrupt {
        path: PathBuf,
        reason: String,
    },
    /// Two shards of one campaign disagree on `what`.
    Mismatch {
        dir: PathBuf,
        what: &'static str,
        this: String,
        first: String,
        first_dir: PathBuf,
    },
    Duplicate {
        shard: Shard,
        dirs: [PathBuf; 2],
    },
    Missing {
        shards: Vec<Shard>,
        m: usize,
    },
    /// A shard whose records are not its task indices.
    Tasks {
        dir: PathBuf,
        reason: String,
    },
    /// `merge` without any folder.
    NoShards,
}

impl std::fmt::Display for ShardError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ShardError::Io { path, reason } => write!(f, "{}: {reason}", path.display()),
            ShardError::Corrupt { path, reason } => write!(f, "corrupt shard file {}: {reason}", path.display()),
            ShardError::Mismatch { dir, what, this, first, first_dir } => write!(
                f,
                "shard {} has {what} {this}, shard {} has {first}: shards of different campaigns cannot be merged",
                dir.display(),
                first_dir.display()
            ),
            ShardError::Duplicate { shard, dirs } => {
                write!(f, "duplicate shard {shard}: {} and {}", dirs[0].display(), dirs[1].display())
            }
            ShardError::Missing { shards, m } => {
                let list: Vec<String> = shards.iter().map(Shard::to_string).collect();
                write!(f, "missing shard(s) {} of {m}", list.join(", "))
            }
            ShardError::Tasks { dir, reason } => write!(f, "shard {}: {reason}", dir.display()),
            ShardError::NoShards => write!(f, "no shard folder given"),
        }
    }
}

impl std::error::Error for ShardError {}

/// Lowercase hex sha256.
pub fn sha256(bytes: &[u8]) -> String {
    Sha256::digest(bytes).iter().map(|b| format!("{b:02x}")).collect()
}

/// The content of [`RECORDS`]: the campaign's context and `(task index, record)` in ascending task order
/// (`T`: a slice of them to write, a `Vec` to read).
#[derive(Serialize, Deserialize)]
struct Records<C, T> {
    context: C,
    tasks: T,
}

/// Writes shard `shard` of `manifest`'s campaign into `dir`: its records (task indices of the shard, ascending)
/// and its manifest. Returns the line the CLI prints for it.
pub fn write<C: Serialize, R: Serialize>(
    dir: &Path,
    mut manifest: Manifest,
    shard: Shard,
    wall_time_s: f64,
    context: &C,
    tasks: &[(usize, R)],
) -> Result<String, ShardError> {
    let io = |path: PathBuf| move |e: std::io::Error| ShardError::Io { path, reason: e.to_string() };
    std::fs::create_dir_all(dir).map_err(io(dir.to_path_buf()))?;
    let mut bytes = Vec::new();
    ciborium::into_writer(&Records { context, tasks }, &mut bytes)
        .map_err(|e| ShardError::Io { path: dir.join(RECORDS), reason: e.to_string() })?;
    std::fs::write(dir.join(RECORDS), &bytes).map_err(io(dir.join(RECORDS)))?;
    manifest.shard = shard;
    manifest.records_sha256 = sha256(&bytes);
    manifest.wall_time_s = wall_time_s;
    let text = serde_json::to_string_pretty(&manifest).expect("a manifest is JSON");
    std::fs::write(dir.join(MANIFEST), text).map_err(io(dir.join(MANIFEST)))?;
    Ok(format!(
        "shard {shard}: {} of {} runs, wrote {}/{{{MANIFEST}, {RECORDS}}}",
        tasks.len(),
        manifest.total,
        dir.display()
    ))
}

/// The manifest of a shard folder.
pub fn read_manifest(dir: &Path) -> Result<Manifest, ShardError> {
    let path = dir.join(MANIFEST);
    let text =
        std::fs::read_to_string(&path).map_err(|e| ShardError::Io { path: path.clone(), reason: e.to_string() })?;
    serde_json::from_str(&text).map_err(|e| ShardError::Corrupt { path, reason: e.to_string() })
}

/// Checks that the shard folders `dirs` are the `M` distinct shards of one campaign and returns its manifest
/// (the first shard's), the sum of the shards' wall times, the context and every record in task order.
pub fn merge<C, R>(dirs: &[PathBuf]) -> Result<(Manifest, f64, C, Vec<R>), ShardError>
where
    C: DeserializeOwned + PartialEq + std::fmt::Debug,
    R: DeserializeOwned,
{
    let manifests: Vec<Manifest> = dirs.iter().map(|d| read_manifest(d)).collect::<Result<_, _>>()?;
    let first = manifests.first().ok_or(ShardError::NoShards)?;
    let m = first.shard.m;
    let mut by_k: Vec<Option<&PathBuf>> = vec![None; m];
    for (dir, man) in dirs.iter().zip(&manifests) {
        let mismatch = |what: &'static str, this: String, first: String| ShardError::Mismatch {
            dir: dir.clone(),
            what,
            this,
            first,
            first_dir: dirs[0].clone(),
        };
        let fields: [(&'static str, String, String); 8] = [
            ("campaign", format!("{:?}", man.kind), format!("{:?}", first.kind)),
            ("harness version", man.harness_version.clone(), first.harness_version.clone()),
            ("seed", man.seed.to_string(), first.seed.to_string()),
            ("runs", man.runs.to_string(), first.runs.to_string()),
            ("tasks", man.total.to_string(), first.total.to_string()),
            ("shard count", man.shard.m.to_string(), m.to_string()),
            ("system file hashes", hashes(&man.inputs), hashes(&first.inputs)),
            ("parameters", man.parameters.to_string(), first.parameters.to_string()),
        ];
        if let Some((what, this, first)) = fields.into_iter().find(|f| f.1 != f.2) {
            return Err(mismatch(what, this, first));
        }
        if man.shard.k == 0 || man.shard.k > m {
            let reason = format!("shard {} is not k/M with 1 <= k <= M", man.shard);
            return Err(ShardError::Corrupt { path: dir.join(MANIFEST), reason });
        }
        let slot = &mut by_k[man.shard.k - 1];
        if let Some(other) = slot {
            return Err(ShardError::Duplicate { shard: man.shard, dirs: [(*other).clone(), dir.clone()] });
        }
        *slot = Some(dir);
    }
    let missing: Vec<Shard> = (1..=m).filter(|k| by_k[k - 1].is_none()).map(|k| Shard { k, m }).collect();
    if !missing.is_empty() {
        return Err(ShardError::Missing { shards: missing, m });
    }
    let mut context: Option<C> = None;
    let mut all: Vec<(usize, R)> = Vec::with_capacity(first.total);
    for (dir, man) in dirs.iter().zip(&manifests) {
        let r: Records<C, Vec<(usize, R)>> = read_records(dir, man)?;
        let want = man.shard.tasks(man.total);
        if r.tasks.iter().map(|t| t.0).ne(want.iter().copied()) {
            return Err(ShardError::Tasks {
                dir: dir.clone(),
                reason: format!("its records are not the {} tasks of shard {} of {}", want.len(), man.shard, man.total),
            });
        }
        match &context {
            Some(c) if *c != r.context => {
                return Err(ShardError::Mismatch {
                    dir: dir.clone(),
                    what: "campaign context",
                    this: format!("{:?}", r.context),
                    first: format!("{c:?}"),
                    first_dir: dirs[0].clone(),
                })
            }
            Some(_) => {}
            None => context = Some(r.context),
        }
        all.extend(r.tasks);
    }
    all.sort_by_key(|t| t.0);
    let wall = manifests.iter().map(|m| m.wall_time_s).sum();
    let context = context.expect("at least one shard");
    Ok((first.clone(), wall, context, all.into_iter().map(|t| t.1).collect()))
}

fn hashes(inputs: &[Input]) -> String {
    inputs.iter().map(|i| i.sha256.as_str()).collect::<Vec<_>>().join(",")
}

/// The records of one shard, checked against its manifest's hash.
fn read_records<T: DeserializeOwned>(dir: &Path, man: &Manifest) -> Result<T, ShardError> {
    let path = dir.join(RECORDS);
    let bytes = std::fs::read(&path).map_err(|e| ShardError::Io { path: path.clone(), reason: e.to_string() })?;
    let got = sha256(&bytes);
    if got != man.records_sha256 {
        let reason = format!("sha256 {got}, the manifest says {}", man.records_sha256);
        return Err(ShardError::Corrupt { path, reason });
    }
    ciborium::from_reader(bytes.as_slice()).map_err(|e| ShardError::Corrupt { path, reason: e.to_string() })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_tasks() {
        let total = 23;
        let mut seen = vec![0; total];
        for k in 1..=4 {
            for i in (Shard { k, m: 4 }).tasks(total) {
                seen[i] += 1;
            }
        }
        assert!(seen.iter().all(|&n| n == 1));
        assert_eq!(Shard::WHOLE.tasks(3), vec![0, 1, 2]);
    }

    #[test]
    fn shard_parses_k_of_m() {
        assert_eq!("2/8".parse::<Shard>(), Ok(Shard { k: 2, m: 8 }));
        for bad in ["0/4", "5/4", "2", "a/b", "1/0"] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
    }

    /// The record encoding keeps every f64 bit for bit (NaN stays NaN).
    #[test]
    fn records_round_trip_f64_bits() {
        let xs = vec![0.1, -0.0, f64::MIN_POSITIVE / 3.0, f64::MAX, 1.0 + f64::EPSILON, 1e-300, 0.5, -7.25e12];
        let mut bytes = Vec::new();
        ciborium::into_writer(&(xs.clone(), f64::NAN, f64::INFINITY), &mut bytes).unwrap();
        let (back, nan, inf): (Vec<f64>, f64, f64) = ciborium::from_reader(bytes.as_slice()).unwrap();
        assert_eq!(
            back.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            xs.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
        assert!(nan.is_nan());
        assert_eq!(inf, f64::INFINITY);
    }
}
