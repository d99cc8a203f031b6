//! Huge inputs to `resultant-cli solve --batch -`: streamed through the child's standard input
//! (generated on the fly, never a file on disk), with the child's peak memory read from
//! `/proc/<pid>/status` while it is still running.
//!
//! Both the 64 MiB and the 1 GiB runs are part of the suite (the 1 GiB run takes 4 to 9 s);
//! to see the measured time and peak memory:
//!
//! ```text
//! cargo test --release --test cli_limits -- --nocapture
//! ```

use resultant_toolkit::gyrostat::{MAX_BATCH_NUMBER_DIGITS, MAX_LINE_BYTES};
use serde_json::Value;
use std::io::{BufRead, BufReader, Write};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

const WORKED: &str =
    r#""J": ["1", "2", "3"], "a": ["2/7", "3/7", "6/7"], "b": ["1/9", "4/9", "8/9"]"#;

/// Peak resident set size of a running process, in KiB (Linux).
fn vm_hwm_kib(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

struct Run {
    lines: Vec<Value>,
    peak_kib: Option<u64>,
    elapsed: Duration,
}

/// Feeds `chunks` (generated lazily) to `solve --batch -`, waits for `expect_lines` output
/// lines (failing, not hanging, after `deadline`), reads the child's peak memory while it
/// still runs (its stdin is still open, unless `close_at_once`: an input that does not end
/// with a newline needs the end of the input to finish its last line), then closes stdin and
/// checks the exit code.
fn run_streamed(
    chunks: impl Iterator<Item = Vec<u8>> + Send + 'static,
    expect_lines: usize,
    deadline: Duration,
    close_at_once: bool,
) -> Run {
    let start = Instant::now();
    let mut child: Child = Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
        .args(["solve", "--batch", "-", "--digits", "8"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawn resultant-cli");
    let pid = child.id();
    let mut stdin = child.stdin.take().expect("stdin");
    let stdout = child.stdout.take().expect("stdout");
    let (close_tx, close_rx) = mpsc::channel::<()>();
    let writer = std::thread::spawn(move || -> std::io::Result<()> {
        for c in chunks {
            stdin.write_all(&c)?;
        }
        stdin.flush()?;
        // keep stdin open until told, so that the child is alive when its memory is read
        if !close_at_once {
            let _ = close_rx.recv();
        }
        drop(stdin);
        Ok(())
    });
    let (line_tx, line_rx) = mpsc::channel::<String>();
    std::thread::spawn(move || {
        for l in BufReader::new(stdout).lines() {
            let Ok(l) = l else { break };
            if line_tx.send(l).is_err() {
                break;
            }
        }
    });
    let mut lines = Vec::new();
    while lines.len() < expect_lines {
        let left = deadline.saturating_sub(start.elapsed());
        match line_rx.recv_timeout(left) {
            Ok(l) => lines.push(serde_json::from_str::<Value>(&l).expect("output line is JSON")),
            Err(_) => {
                let _ = child.kill();
                let _ = child.wait();
                panic!(
                    "no output line {} after {:?}: the batch hangs or is too slow",
                    lines.len() + 1,
                    start.elapsed()
                );
            }
        }
    }
    let peak_kib = vm_hwm_kib(pid);
    let _ = close_tx.send(());
    writer.join().expect("writer").expect("writing the input");
    let status = child.wait().expect("wait");
    assert!(status.success(), "exit status {status}");
    // nothing more after the expected lines
    assert!(line_rx.recv_timeout(Duration::from_secs(5)).is_err());
    Run {
        lines,
        peak_kib,
        elapsed: start.elapsed(),
    }
}

/// `total` bytes of hostile input: one overlong line of half of it, then lines of
/// whitespace (spaces or tabs, `\r\n` endings) for the rest, then three real lines.
/// Returns the input chunks, the length of the overlong line and the number of blank lines.
fn huge_input(total: usize) -> (impl Iterator<Item = Vec<u8>> + Send + 'static, usize, usize) {
    const CHUNK: usize = 1 << 16;
    const BLANK: usize = 1024;
    let head = br#"{"id": "long", "pad": ""#.to_vec();
    let tail = b"\"}\n".to_vec();
    let long_len = total / 2;
    let pad = long_len - head.len() - (tail.len() - 1);
    let blanks = (total - long_len) / BLANK;
    let per_block = CHUNK / BLANK;
    let mut block = Vec::with_capacity(CHUNK);
    for i in 0..per_block {
        block.extend(std::iter::repeat_n(
            if i % 2 == 0 { b' ' } else { b'\t' },
            BLANK - 2,
        ));
        block.extend_from_slice(b"\r\n");
    }
    let real = format!(
        "{}{{\"id\": \"after-1\", {WORKED}}}\n\
         {{\"id\": \"after-2\", \"J\": [\"2\", \"1\", \"3\"], \"a\": [\"1\", \"0\", \"0\"], \"b\": [\"1\", \"0\", \"0\"]}}\n\
         {{\"id\": \"after-3\", {WORKED}, \"k_beta\": \"1/2\"}}\n",
        " \n".repeat(blanks % per_block)
    );
    let chunks = std::iter::once(head)
        .chain((0..pad.div_ceil(CHUNK)).map(move |i| vec![b'x'; CHUNK.min(pad - i * CHUNK)]))
        .chain(std::iter::once(tail))
        .chain((0..blanks / per_block).map(move |_| block.clone()))
        .chain(std::iter::once(real.into_bytes()));
    (chunks, long_len, blanks)
}

fn check_huge_run(total: usize, deadline: Duration) {
    let (input, long_len, blanks) = huge_input(total);
    let run = run_streamed(input, 4, deadline, false);
    let l = &run.lines;
    assert_eq!(l[0]["id"], Value::Null);
    assert_eq!(l[0]["line"], 1);
    assert_eq!(l[0]["ok"], false);
    assert_eq!(
        l[0]["error"]["message"],
        format!("line of {long_len} bytes exceeds the limit of {MAX_LINE_BYTES} bytes")
    );
    assert_eq!(l[1]["id"], "after-1");
    assert_eq!(l[1]["ok"], true);
    assert_eq!(l[1]["counts"]["orientations_b"], 2);
    assert_eq!(l[1]["counts"]["orientations_mirror"], 2);
    assert_eq!(l[2]["id"], "after-2");
    assert_eq!(l[2]["error"]["kind"], "moments_not_strictly_ordered");
    // physical line numbers count the skipped blank lines
    assert_eq!(l[2]["line"], 1 + blanks + 2);
    assert_eq!(l[3]["id"], "after-3");
    assert_eq!(l[3]["ok"], true);
    let peak = run.peak_kib.expect("VmHWM of the running child");
    eprintln!(
        "{} MiB streamed in {:.1} s, peak resident memory of resultant-cli {} KiB",
        total >> 20,
        run.elapsed.as_secs_f64(),
        peak
    );
    // the reader holds at most one line (1 MiB) plus its 64 KiB buffer
    assert!(peak < 100 * 1024, "peak memory {peak} KiB");
}

#[test]
fn a_64_mib_batch_streams_in_bounded_memory() {
    check_huge_run(64 << 20, Duration::from_secs(120));
}

/// 3.7 s to 9 s in the test profile (depending on the load); peak memory about 7.4 MiB.
#[test]
fn a_1_gib_batch_streams_in_bounded_memory() {
    check_huge_run(1 << 30, Duration::from_secs(600));
}

/// A line of exactly `len` bytes that solves the worked example (padded inside the JSON).
fn padded_line(id: &str, len: usize) -> String {
    let base = format!("{{\"id\": \"{id}\", {WORKED}, \"pad\": \"\"}}");
    let mut s = base.clone();
    s.insert_str(base.len() - 2, &"p".repeat(len - base.len()));
    assert_eq!(s.len(), len);
    s
}

#[test]
fn the_line_limit_is_exact() {
    let input = format!(
        "{}\n{}\n{}",
        padded_line("at", MAX_LINE_BYTES),
        padded_line("over", MAX_LINE_BYTES + 1),
        // over the limit at the end of the input, without a final newline
        padded_line("over-eof", MAX_LINE_BYTES + 1)
    );
    let run = run_streamed(
        std::iter::once(input.into_bytes()),
        3,
        Duration::from_secs(120),
        true,
    );
    assert_eq!(run.lines[0]["id"], "at");
    assert_eq!(run.lines[0]["ok"], true);
    for (i, l) in run.lines[1..].iter().enumerate() {
        assert_eq!(l["line"], i + 2);
        assert_eq!(
            l["error"]["message"],
            format!(
                "line of {} bytes exceeds the limit of {MAX_LINE_BYTES} bytes",
                MAX_LINE_BYTES + 1
            )
        );
    }
}

#[test]
fn ten_thousand_digit_rationals_get_a_clear_error_at_once() {
    let big = format!("3{}1/1{}", "0".repeat(9_998), "0".repeat(9_999));
    // an exactly unit a with 10,000-digit terms: ((p^2 - q^2), 2pq, 0) / (p^2 + q^2)
    use resultant_toolkit::exact::{Integer, Rational};
    let p: Integer = format!("1{}7", "0".repeat(4_999)).parse().unwrap();
    let q: Integer = format!("1{}3", "0".repeat(4_998)).parse().unwrap();
    let n = &p * &p + &q * &q;
    let a1 = Rational::from_integers(&p * &p - &q * &q, n.clone());
    let a2 = Rational::from_integers(Integer::from(2u32) * &p * &q, n);
    let decimal = format!("0.6{}1", "0".repeat(9_998));
    let input = format!(
        "{{\"id\": 1, \"J\": [\"1\", \"2\", \"{big}\"], \"a\": [\"2/7\", \"3/7\", \"6/7\"], \"b\": [\"1/9\", \"4/9\", \"8/9\"]}}\n\
         {{\"id\": 2, \"J\": [\"1\", \"2\", \"3\"], \"a\": [\"{a1}\", \"{a2}\", \"0\"], \"b\": [\"1/9\", \"4/9\", \"8/9\"]}}\n\
         {{\"id\": 3, \"J\": [\"1\", \"2\", \"3\"], \"a\": [\"2/7\", \"3/7\", \"6/7\"], \"b\": [\"{decimal}\", \"0.8\", \"0\"]}}\n\
         {{\"id\": 4, {WORKED}, \"k_beta\": \"{big}\"}}\n"
    );
    let start = Instant::now();
    let run = run_streamed(
        std::iter::once(input.into_bytes()),
        4,
        Duration::from_secs(60),
        false,
    );
    assert!(
        start.elapsed() < Duration::from_secs(20),
        "{:?}",
        start.elapsed()
    );
    let expect = [
        ("J", "component 3", "10000-digit numerator"),
        ("a", "component 1", "digit numerator"),
        ("b", "component 1", "10000-digit numerator"),
        ("k_beta", "", "10000-digit numerator"),
    ];
    for (l, (field, comp, what)) in run.lines.iter().zip(expect) {
        assert_eq!(l["ok"], false);
        assert_eq!(l["error"]["kind"], "parse");
        assert_eq!(l["error"]["field"], field);
        let m = l["error"]["message"].as_str().unwrap();
        assert!(m.starts_with(comp) && m.contains(what), "{m}");
        assert!(
            m.contains(&format!("at most {MAX_BATCH_NUMBER_DIGITS} digits")),
            "{m}"
        );
    }
}

/// The single-case commands apply the batch lines' size limit too: a clear usage error naming
/// the option and the component, at once, instead of hours of solving.
#[test]
fn single_case_inputs_over_the_digit_limit_are_refused_at_once() {
    // one case of the worked example, with the moments `j`
    let case = |cmd: &str, j: &str| {
        Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
            .args([cmd, "--J", j, "--a", "2/7,3/7,6/7", "--b", "1/9,4/9,8/9"])
            .output()
            .expect("run resultant-cli")
    };
    let huge = format!("1/{}", "7".repeat(MAX_BATCH_NUMBER_DIGITS as usize + 50));
    for cmd in ["count", "solve"] {
        let start = Instant::now();
        let out = case(cmd, &format!("1,2,{huge}"));
        assert_eq!(out.status.code(), Some(2), "{cmd}: usage error");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains("--J component 3: the exact value has a 150-digit denominator"),
            "{cmd}: {err}"
        );
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "{cmd}: refused at once"
        );
    }
    // at the limit it is accepted (and answered)
    let at = format!("1/{}", "7".repeat(MAX_BATCH_NUMBER_DIGITS as usize));
    let out = case("count", &format!("{at},2,3"));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
}
