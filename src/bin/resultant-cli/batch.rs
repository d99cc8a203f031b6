//! `solve --batch` and `count --batch`: one JSON object per line in, one JSON line per input
//! out, in input order, streaming, optionally in parallel.
//!
//! Lines travel in chunks (up to [`CHUNK_LINES`] lines or [`CHUNK_BYTES`] bytes, and never
//! waiting for more input than is already buffered), so that the per-line cost of the channels,
//! the locks and the `write` calls is shared by a chunk: the work of one line is ~10 us, the
//! same order as one round trip through a channel. At most [`WINDOW_PER_JOB`]` * jobs` chunks
//! are in flight, so
//! memory stays bounded whatever the input's length (each line is at most
//! [`MAX_LINE_BYTES`]). With one job there are no threads: the lines are answered as they are
//! read, into one reused output buffer (the same bytes, written when the buffer holds
//! [`CHUNK_BYTES`] or the input buffered so far is used up).

use crate::CliError;
use resultant_toolkit::gyrostat::{read_bounded_line, BatchLine, MAX_LINE_BYTES};
use resultant_toolkit::gyrostat::{BatchCase, InputOptions};
use std::collections::BTreeMap;
use std::io::{BufReader, Read, Write};
use std::sync::{mpsc, Arc, Condvar, Mutex};

/// Capacity of the input buffer: overlong lines are skipped in chunks of this size.
const READ_BUFFER_BYTES: usize = 1 << 16;

/// Most lines in one chunk of work. Each chunk costs a few system calls (the channel's
/// wake-ups, one `write`): with chunks of 16 `count` lines those were up to a fifth of a two-job
/// run's CPU time, so a chunk holds 64 lines (~0.3 ms of `count`, ~3 ms of `solve`).
const CHUNK_LINES: usize = 64;

/// Chunks in flight per job (`16 * CHUNK_LINES` lines per worker), so that one slow line (an
/// exact fallback of tens of milliseconds) does not stall the other workers on the ordered
/// output; memory stays bounded (each chunk holds at most [`CHUNK_BYTES`] plus one line).
const WINDOW_PER_JOB: usize = 16;

/// A chunk is closed once its lines hold this many bytes.
const CHUNK_BYTES: usize = 1 << 16;

/// One chunk: the physical line numbers and the lines (blank lines are never sent).
type Chunk = Vec<(usize, BatchLine)>;

/// Runs a batch from `input` to `output` with `jobs` worker threads: each non-blank line is
/// parsed and validated by the library ([`BatchLine::parse`]); a valid case goes to `answer`,
/// which appends its output line (without the `\n`) to the buffer it is given, and an invalid
/// one becomes its error line. Each chunk's output is written as soon as it and every chunk
/// before it are known.
pub fn run_batch<F>(
    input: Box<dyn Read + Send>,
    output: &mut dyn Write,
    jobs: usize,
    answer: F,
    normalize: bool,
) -> Result<(), CliError>
where
    F: Fn(&BatchCase, &mut String) + Sync,
{
    let jobs = jobs.max(1);
    let window = WINDOW_PER_JOB * jobs;
    let mut reader = BufReader::with_capacity(READ_BUFFER_BYTES, input);
    let options = InputOptions { normalize };
    if jobs == 1 {
        return run_inline(&mut reader, output, &answer, options);
    }
    let (work_tx, work_rx) = mpsc::sync_channel::<(usize, Chunk)>(window);
    let work_rx = Arc::new(Mutex::new(work_rx));
    let (done_tx, done_rx) = mpsc::channel::<(usize, String)>();
    let written = Arc::new((Mutex::new(0usize), Condvar::new()));
    let answer = &answer;
    std::thread::scope(|scope| -> Result<(), CliError> {
        for _ in 0..jobs {
            let rx = Arc::clone(&work_rx);
            let tx = done_tx.clone();
            scope.spawn(move || loop {
                let next = rx.lock().map(|r| r.recv());
                let Ok(Ok((idx, chunk))) = next else {
                    break;
                };
                let mut text = String::with_capacity(chunk.len() * 256);
                for (line_no, line) in &chunk {
                    answer_line(line, *line_no, options, answer, &mut text);
                }
                if tx.send((idx, text)).is_err() {
                    break;
                }
            });
        }
        drop(done_tx);
        let written_r = Arc::clone(&written);
        let reader_thread = scope.spawn(move || -> std::io::Result<()> {
            // idx counts the chunks (the output sequence), line_no the physical lines
            let mut idx = 0usize;
            let mut line_no = 0usize;
            let mut chunk: Chunk = Vec::new();
            let mut bytes = 0usize;
            let send = |chunk: Chunk, idx: &mut usize| -> bool {
                // bound the number of chunks in flight: wait until the writer catches up
                let (lock, cv) = &*written_r;
                let mut w = lock.lock().expect("no poisoning");
                while *idx >= *w + window {
                    w = cv.wait(w).expect("no poisoning");
                }
                drop(w);
                let ok = work_tx.send((*idx, chunk)).is_ok();
                *idx += 1;
                ok
            };
            while let Some(line) = read_bounded_line(&mut reader, MAX_LINE_BYTES)? {
                line_no += 1;
                if !line.is_blank() {
                    if let BatchLine::Text(t) = &line {
                        bytes += t.len();
                    }
                    chunk.push((line_no, line));
                }
                // close the chunk when full, or when the next line is not buffered yet (an
                // interactive stream gets each answer at once)
                let full = chunk.len() >= CHUNK_LINES || bytes >= CHUNK_BYTES;
                if !chunk.is_empty() && (full || reader.buffer().is_empty()) {
                    bytes = 0;
                    if !send(std::mem::take(&mut chunk), &mut idx) {
                        return Ok(());
                    }
                }
            }
            if !chunk.is_empty() {
                send(chunk, &mut idx);
            }
            Ok(())
        });
        let mut pending: BTreeMap<usize, String> = BTreeMap::new();
        let mut next = 0usize;
        let failed = |e: std::io::Error| CliError::Internal(format!("writing output: {e}"));
        for (idx, text) in done_rx {
            pending.insert(idx, text);
            while let Some(text) = pending.remove(&next) {
                output.write_all(text.as_bytes()).map_err(failed)?;
                next += 1;
                let (lock, cv) = &*written;
                *lock.lock().expect("no poisoning") = next;
                cv.notify_all();
            }
            output.flush().map_err(failed)?;
        }
        reader_thread
            .join()
            .map_err(|_| CliError::Internal("the reader thread panicked".into()))?
            .map_err(|e| CliError::Usage(format!("reading the batch input: {e}")))?;
        Ok(())
    })
}

/// Appends the output line of one input line (its answer or its error line) and `\n`.
fn answer_line<F>(
    line: &BatchLine,
    line_no: usize,
    options: InputOptions,
    answer: &F,
    text: &mut String,
) where
    F: Fn(&BatchCase, &mut String),
{
    match line.parse(options) {
        Ok(case) => answer(&case, text),
        Err(e) => text.push_str(&e.to_json(line_no).to_string()),
    }
    text.push('\n');
}

/// [`run_batch`] with one job, on the calling thread: each line is answered as it is read, its
/// output appended to one buffer that is written (and flushed) when it holds [`CHUNK_BYTES`]
/// or when the input buffered so far is used up (so an interactive stream gets each answer at
/// once, as with the threads), and at the end. A read error is reported after the output of
/// every line before it is written, as the threaded runner does.
fn run_inline<R, F>(
    reader: &mut BufReader<R>,
    output: &mut dyn Write,
    answer: &F,
    options: InputOptions,
) -> Result<(), CliError>
where
    R: Read,
    F: Fn(&BatchCase, &mut String),
{
    let failed = |e: std::io::Error| CliError::Internal(format!("writing output: {e}"));
    let mut text = String::with_capacity(2 * CHUNK_BYTES);
    let mut line_no = 0usize;
    let mut write = |text: &mut String| -> Result<(), CliError> {
        if !text.is_empty() {
            output.write_all(text.as_bytes()).map_err(failed)?;
            output.flush().map_err(failed)?;
            text.clear();
        }
        Ok(())
    };
    loop {
        let line = match read_bounded_line(reader, MAX_LINE_BYTES) {
            Ok(Some(line)) => line,
            Ok(None) => break,
            Err(e) => {
                write(&mut text)?;
                return Err(CliError::Usage(format!("reading the batch input: {e}")));
            }
        };
        line_no += 1;
        if !line.is_blank() {
            answer_line(&line, line_no, options, answer, &mut text);
        }
        if text.len() >= CHUNK_BYTES || reader.buffer().is_empty() {
            write(&mut text)?;
        }
    }
    write(&mut text)
}
