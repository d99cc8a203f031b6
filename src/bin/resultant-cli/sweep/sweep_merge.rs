//! `resultant-cli sweep merge SHARD_FILES... -o OUT`: checks that the shard files of one sweep
//! (written by separate processes, e.g. the tasks of a Slurm job array running
//! `sweep --shard I/N`) hold every grid point exactly once with certified counts, and merges
//! them into one file by increasing id.
//!
//! With the sweep's own flags before `merge` (`sweep --J .. --a .. --resolution .. merge ..`)
//! the number of points is the grid's and every row is checked against the grid (direction,
//! `J2`, exact vector); without them the number of points is `--points N`, or the largest id
//! plus one (then missing ids at the very end cannot be seen: a note on stderr says so).
//! Any problem is a usage error (exit 2) naming the ids: missing, duplicated (with the files),
//! outside the grid, without certified counts, or not of this grid.

use super::{check_row, check_stability, read_rows, row_line, RowFormat, SweepArgs};
use crate::{usage, CliError};
use clap::Args;
use resultant_toolkit::gyrostat::{csv_header, Shard, SweepRecord};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `sweep merge`.
#[derive(Args, Debug, Clone)]
pub struct MergeArgs {
    /// The shard files (CSV with header or JSON Lines, as `sweep` writes them).
    #[arg(required = true, value_name = "SHARD_FILES")]
    pub inputs: Vec<PathBuf>,
    /// The merged file (.csv or .jsonl); it must not exist unless --force. Required.
    #[arg(long, short = 'o')]
    pub output: PathBuf,
    /// Row format of the output; by default from the extension of --output, else csv.
    #[arg(long, value_enum)]
    pub format: Option<RowFormat>,
    /// The number of points of the sweep (default: from the sweep flags given before
    /// `merge`, else the largest id + 1).
    #[arg(long, value_name = "N")]
    pub points: Option<u64>,
    /// Accept rows without certified counts (they are still written, and counted on stderr).
    #[arg(long)]
    pub allow_uncertified: bool,
    /// Overwrite --output if it exists.
    #[arg(long)]
    pub force: bool,
}

/// `0-4, 7, 9-10`, the first `limit` runs, then `... (K ids in all)`.
pub fn id_list(ids: &[u64], limit: usize) -> String {
    let mut runs: Vec<(u64, u64)> = Vec::new();
    for &id in ids {
        match runs.last_mut() {
            Some((_, hi)) if *hi + 1 == id => *hi = id,
            _ => runs.push((id, id)),
        }
    }
    let mut parts: Vec<String> = runs
        .iter()
        .take(limit)
        .map(|&(lo, hi)| {
            if lo == hi {
                lo.to_string()
            } else {
                format!("{lo}-{hi}")
            }
        })
        .collect();
    if runs.len() > limit {
        parts.push(format!("... ({} ids in all)", ids.len()));
    }
    parts.join(", ")
}

/// Runs `sweep merge` (`sweep` holds the flags given before `merge`).
pub fn run_merge(sweep: &SweepArgs, args: &MergeArgs) -> Result<(), CliError> {
    if sweep.output.is_some() || sweep.shard.is_some() || sweep.resume {
        return Err(usage(
            "sweep merge: give the merged file after merge (`sweep merge FILES... -o OUT`); --output, --shard and --resume of the sweep itself do not apply",
        ));
    }
    let cfg = if sweep.j.is_some() {
        Some(sweep.config()?)
    } else {
        None
    };
    // with --stability before `merge`, every row must have the stability columns at that
    // k_beta; without sweep flags, the rows must agree among themselves
    let stability = if sweep.j.is_some() {
        Some(sweep.stability()?)
    } else {
        None
    };
    if args.output.exists() && !args.force {
        return Err(usage(format!(
            "{} exists; pass --force to overwrite it, or remove it",
            args.output.display()
        )));
    }
    // id -> (row, the files holding it)
    let mut rows: BTreeMap<u64, (SweepRecord, Vec<usize>)> = BTreeMap::new();
    let mut total_rows = 0usize;
    for (k, path) in args.inputs.iter().enumerate() {
        if args.output.exists() && same_file(path, &args.output) {
            return Err(usage(format!(
                "{} is both an input and the output",
                path.display()
            )));
        }
        for rec in read_rows(path)? {
            total_rows += 1;
            rows.entry(rec.id)
                .and_modify(|(_, files)| files.push(k))
                .or_insert((rec, vec![k]));
        }
    }
    let max_id = rows.keys().next_back().copied();
    let n = match (&cfg, args.points) {
        (Some(c), Some(p)) if c.len() != p => {
            return Err(usage(format!(
                "--points {p} disagrees with the sweep flags, which give {} points",
                c.len()
            )))
        }
        (Some(c), _) => c.len(),
        (None, Some(p)) => p,
        (None, None) => {
            eprintln!(
                "sweep merge: no sweep flags and no --points: taking the largest id + 1 as the number of points (missing ids after the largest cannot be detected)"
            );
            max_id.map_or(0, |m| m + 1)
        }
    };
    let missing: Vec<u64> = (0..n).filter(|id| !rows.contains_key(id)).collect();
    let mut duplicated: Vec<String> = Vec::new();
    let mut outside: Vec<u64> = Vec::new();
    let mut uncertified: Vec<u64> = Vec::new();
    let mut mismatched: Vec<String> = Vec::new();
    let mut j2_of_step: BTreeMap<u64, (String, u64)> = BTreeMap::new();
    for (id, (rec, files)) in &rows {
        if files.len() > 1 {
            let names: Vec<String> = files
                .iter()
                .map(|&k| args.inputs[k].display().to_string())
                .collect();
            duplicated.push(format!("{id} (in {})", names.join(", ")));
        }
        if *id >= n {
            outside.push(*id);
            continue;
        }
        if !rec.certified || rec.counts.is_none() {
            uncertified.push(*id);
        }
        let first_stability = rows.values().next().and_then(|(r, _)| r.stability.as_ref());
        let expected = match &stability {
            Some(s) => s.as_ref(),
            None => first_stability.map(|s| &s.k_beta),
        };
        if let Err(e) = check_stability(rec, expected) {
            mismatched.push(e);
        }
        match &cfg {
            Some(c) => {
                if let Err(e) = check_row(rec, c, Shard::ALL) {
                    mismatched.push(e);
                }
            }
            None => {
                // rows of one sweep agree on the J2 of each step
                let j2 = rec.j2.to_string();
                match j2_of_step.get(&rec.ratio_index) {
                    Some((other, first)) if *other != j2 => mismatched.push(format!(
                        "points {first} and {id} have ratio_index {} but different J2",
                        rec.ratio_index
                    )),
                    Some(_) => {}
                    None => {
                        j2_of_step.insert(rec.ratio_index, (j2, *id));
                    }
                }
            }
        }
    }
    let mut problems: Vec<String> = Vec::new();
    if !missing.is_empty() {
        problems.push(format!(
            "{} missing ids: {}",
            missing.len(),
            id_list(&missing, 20)
        ));
    }
    if !duplicated.is_empty() {
        let shown: Vec<&str> = duplicated.iter().take(20).map(String::as_str).collect();
        problems.push(format!(
            "{} duplicated ids: {}{}",
            duplicated.len(),
            shown.join(", "),
            if duplicated.len() > 20 { ", ..." } else { "" }
        ));
    }
    if !outside.is_empty() {
        problems.push(format!(
            "{} ids outside the grid of {n} points: {}",
            outside.len(),
            id_list(&outside, 20)
        ));
    }
    if !uncertified.is_empty() && !args.allow_uncertified {
        problems.push(format!(
            "{} ids without certified counts: {} (pass --allow-uncertified to merge them anyway)",
            uncertified.len(),
            id_list(&uncertified, 20)
        ));
    }
    if !mismatched.is_empty() {
        let shown: Vec<&str> = mismatched.iter().take(5).map(String::as_str).collect();
        problems.push(format!(
            "{} rows not of this sweep: {}{}",
            mismatched.len(),
            shown.join("; "),
            if mismatched.len() > 5 { "; ..." } else { "" }
        ));
    }
    if !problems.is_empty() {
        return Err(usage(format!(
            "sweep merge: {} rows in {} files do not make the sweep of {n} points: {}",
            total_rows,
            args.inputs.len(),
            problems.join("; ")
        )));
    }
    let format =
        args.format
            .unwrap_or_else(|| match args.output.extension().and_then(|e| e.to_str()) {
                Some("jsonl") | Some("json") | Some("ndjson") => RowFormat::Jsonl,
                _ => RowFormat::Csv,
            });
    let mut text = String::new();
    if format == RowFormat::Csv {
        let with_stability = rows.values().any(|(r, _)| r.stability.is_some());
        text.push_str(&csv_header(with_stability));
        text.push('\n');
    }
    for (rec, _) in rows.values() {
        text.push_str(&row_line(rec, format));
        text.push('\n');
    }
    // write to a temporary file beside the output, then rename: never a half-written result
    let tmp = args.output.with_extension("merge-tmp");
    std::fs::File::create(&tmp)
        .and_then(|mut f| f.write_all(text.as_bytes()).and_then(|_| f.sync_all()))
        .and_then(|_| std::fs::rename(&tmp, &args.output))
        .map_err(|e| usage(format!("cannot write {}: {e}", args.output.display())))?;
    eprintln!(
        "sweep merge: {} points from {} files -> {}{}",
        rows.len(),
        args.inputs.len(),
        args.output.display(),
        if uncertified.is_empty() {
            String::new()
        } else {
            format!(" ({} without certified counts)", uncertified.len())
        }
    );
    Ok(())
}

fn same_file(a: &std::path::Path, b: &std::path::Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(x), Ok(y)) => x == y,
        _ => false,
    }
}
