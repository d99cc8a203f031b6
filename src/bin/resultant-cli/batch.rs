//! `solve --batch FILE|-`: one JSON object per line in, one JSON line per input out, in input
//! order, streaming, optionally in parallel.

use crate::gyrostat_cmd::solve_json;
use crate::CliError;
use resultant_toolkit::gyrostat::batch_line::{read_bounded_line, BatchLine, MAX_LINE_BYTES};
use resultant_toolkit::gyrostat::InputOptions;
use serde_json::Value;
use std::collections::BTreeMap;
use std::io::{BufReader, Read, Write};
use std::sync::{mpsc, Arc, Condvar, Mutex};

/// Capacity of the input buffer: overlong lines are skipped in chunks of this size.
const READ_BUFFER_BYTES: usize = 1 << 16;

/// Solves one batch line (parsed and validated by the library); always returns the output
/// object: the solution with `"id"` first, or the error line.
fn solve_line(line_no: usize, line: &BatchLine, digits: usize, normalize: bool) -> Value {
    match line.parse(InputOptions { normalize }) {
        Err(e) => e.to_json(line_no),
        Ok(case) => {
            let mut v = solve_json(&case.problem, digits, &case.k_beta);
            let mut ordered = serde_json::Map::new();
            ordered.insert("id".into(), case.id);
            if let Value::Object(m) = &mut v {
                for (k, val) in std::mem::take(m) {
                    ordered.insert(k, val);
                }
            }
            Value::Object(ordered)
        }
    }
}

/// Runs a batch from `input` to `output`, with `jobs` worker threads, writing each result as
/// soon as it and all before it are known.
pub fn run_batch(
    input: Box<dyn Read + Send>,
    output: &mut dyn Write,
    jobs: usize,
    digits: usize,
    normalize: bool,
) -> Result<(), CliError> {
    let jobs = jobs.max(1);
    let window = 4 * jobs;
    let mut reader = BufReader::with_capacity(READ_BUFFER_BYTES, input);
    let (work_tx, work_rx) = mpsc::sync_channel::<(usize, usize, BatchLine)>(window);
    let work_rx = Arc::new(Mutex::new(work_rx));
    let (done_tx, done_rx) = mpsc::channel::<(usize, Value)>();
    let written = Arc::new((Mutex::new(0usize), Condvar::new()));
    std::thread::scope(|scope| -> Result<(), CliError> {
        for _ in 0..jobs {
            let rx = Arc::clone(&work_rx);
            let tx = done_tx.clone();
            scope.spawn(move || loop {
                let next = rx.lock().map(|r| r.recv());
                let Ok(Ok((idx, line_no, line))) = next else {
                    break;
                };
                let value = solve_line(line_no, &line, digits, normalize);
                if tx.send((idx, value)).is_err() {
                    break;
                }
            });
        }
        drop(done_tx);
        let written_r = Arc::clone(&written);
        let reader_thread = scope.spawn(move || -> std::io::Result<()> {
            // idx counts the non-blank lines (the output sequence), line_no the physical lines
            let mut idx = 0usize;
            let mut line_no = 0usize;
            while let Some(line) = read_bounded_line(&mut reader, MAX_LINE_BYTES)? {
                line_no += 1;
                if line.is_blank() {
                    continue;
                }
                // bound the number of lines in flight: wait until the writer catches up
                let (lock, cv) = &*written_r;
                let mut w = lock.lock().expect("no poisoning");
                while idx >= *w + window {
                    w = cv.wait(w).expect("no poisoning");
                }
                drop(w);
                if work_tx.send((idx, line_no, line)).is_err() {
                    break;
                }
                idx += 1;
            }
            Ok(())
        });
        let mut pending: BTreeMap<usize, Value> = BTreeMap::new();
        let mut next = 0usize;
        for (idx, value) in done_rx {
            pending.insert(idx, value);
            while let Some(v) = pending.remove(&next) {
                writeln!(output, "{v}")
                    .map_err(|e| CliError::Internal(format!("writing output: {e}")))?;
                output
                    .flush()
                    .map_err(|e| CliError::Internal(format!("writing output: {e}")))?;
                next += 1;
                let (lock, cv) = &*written;
                *lock.lock().expect("no poisoning") = next;
                cv.notify_all();
            }
        }
        reader_thread
            .join()
            .map_err(|_| CliError::Internal("the reader thread panicked".into()))?
            .map_err(|e| CliError::Usage(format!("reading the batch input: {e}")))?;
        Ok(())
    })
}
