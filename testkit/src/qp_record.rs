//! Recorded QP sequences: the QPs of consecutive controller ticks, written to small text files
//! (`benches/data/*.qp`, by `examples/record_qps.rs`) and replayed by the solver benchmark
//! (`cargo bench --bench qp -- recorded`); each tick is a [`DenseQp`].
//!
//! # Format (version 1)
//! Plain text, one item per line, tokens separated by single spaces:
//!
//! ```text
//! hylo-qp-sequence 1
//! name ik_walk
//! n 47 m_eq 8 m 0
//! ticks 200
//! tick 0
//! H <lower triangle, column-major>
//! g <n numbers>
//! A_eq <m_eq×n, column-major>
//! b_eq <m_eq numbers>
//! C <m×n, column-major>
//! lo <m numbers>
//! hi <m numbers>
//! lb <n numbers, or none>
//! ub <n numbers, or none>
//! tick 1
//! ...
//! ```
//!
//! The problem is hylo-solver's [`QpProblem`]: minimise ½xᵀHx + gᵀx subject to A_eq x = b_eq,
//! lo ≤ Cx ≤ hi, lb ≤ x ≤ ub. Numbers are decimal with 7 significant digits (`inf`, `-inf` for
//! infinite bounds). In the matrix lines (`H`, `A_eq`, `C`), a token `_k` stands for k zeros and
//! zeros at the end are left out; `H` holds only the lower triangle (column j from row j down), the
//! reader mirrors it. A matrix line `H =` (or `A_eq =`, `C =`) means "the same as in the previous
//! tick", which is also what the replay needs to know: the controller updates the solver's matrices
//! only when they change. Lines starting with `#` are comments.
//!
//! Rounding to 7 digits (about single precision; a dense 47×47 Hessian is then ~11 kB a tick)
//! changes the problems by ~5e-8 relatively: the same problems for a benchmark, not bit-for-bit
//! the controller's.

use std::fmt::Write as _;

use hylo_solver::QpProblem;

use crate::DenseQp;

/// The first line of a file.
pub const MAGIC: &str = "hylo-qp-sequence 1";

/// One tick's QP, expanded (column-major, full H), and which matrices changed since the
/// previous tick.
#[derive(Clone, Debug, PartialEq)]
pub struct QpTick {
    /// The problem (`lb`, `ub` empty when the recording has no simple bounds).
    pub qp: DenseQp,
    /// Whether H differs from the previous tick's (true on the first tick).
    pub h_changed: bool,
    /// Whether A_eq differs from the previous tick's.
    pub a_eq_changed: bool,
    /// Whether C differs from the previous tick's.
    pub c_changed: bool,
}

/// A recorded sequence of QPs of one shape.
#[derive(Clone, Debug, PartialEq)]
pub struct QpSequence {
    /// What was recorded (e.g. `ik_walk`).
    pub name: String,
    /// Variables.
    pub n: usize,
    /// Equality rows.
    pub m_eq: usize,
    /// Inequality rows.
    pub m: usize,
    /// The ticks, in order.
    pub ticks: Vec<QpTick>,
}

/// Writes a sequence tick by tick.
#[derive(Debug)]
pub struct QpSequenceWriter {
    n: usize,
    m_eq: usize,
    m: usize,
    ticks: usize,
    body: String,
    header: String,
    last_h: Option<Vec<f64>>,
    last_a: Option<Vec<f64>>,
    last_c: Option<Vec<f64>>,
}

/// Rounds to 7 significant digits, as written.
fn number(out: &mut String, v: f64) {
    if v == 0.0 {
        out.push('0');
    } else if v.is_infinite() {
        out.push_str(if v > 0.0 { "inf" } else { "-inf" });
    } else {
        let s = format!("{v:.6e}");
        let (mantissa, exp) = s.split_once('e').unwrap_or((&s, "0"));
        let mantissa = if mantissa.contains('.') {
            mantissa.trim_end_matches('0').trim_end_matches('.')
        } else {
            mantissa
        };
        out.push_str(mantissa);
        if exp != "0" {
            out.push('e');
            out.push_str(exp);
        }
    }
}

/// Writes `values` with zero runs as `_k` and trailing zeros dropped.
fn sparse(out: &mut String, values: impl Iterator<Item = f64>) {
    let mut zeros = 0usize;
    for v in values {
        if v == 0.0 {
            zeros += 1;
            continue;
        }
        if zeros == 1 {
            out.push_str(" 0");
        } else if zeros > 1 {
            let _ = write!(out, " _{zeros}");
        }
        zeros = 0;
        out.push(' ');
        number(out, v);
    }
}

fn dense(out: &mut String, key: &str, values: &[f64]) {
    out.push_str(key);
    for &v in values {
        out.push(' ');
        number(out, v);
    }
    out.push('\n');
}

/// Rounds like the writer, so that "unchanged" compares what is written.
fn rounded(v: f64) -> f64 {
    let mut s = String::new();
    number(&mut s, v);
    s.parse().unwrap_or(v)
}

impl QpSequenceWriter {
    /// A sequence called `name` of problems with `n` variables, `m_eq` equality and `m` inequality
    /// rows; `comment` (one line per `\n`) goes into the header.
    pub fn new(name: &str, n: usize, m_eq: usize, m: usize, comment: &str) -> Self {
        let mut header = format!("{MAGIC}\n");
        for line in comment.lines() {
            let _ = writeln!(header, "# {line}");
        }
        let _ = writeln!(header, "name {name}\nn {n} m_eq {m_eq} m {m}");
        Self {
            n,
            m_eq,
            m,
            ticks: 0,
            body: String::new(),
            header,
            last_h: None,
            last_a: None,
            last_c: None,
        }
    }

    /// Appends one tick.
    ///
    /// # Panics
    /// If the problem's dimensions are not the sequence's.
    pub fn push(&mut self, p: &QpProblem<'_>) {
        let (n, m_eq, m) = (self.n, self.m_eq, self.m);
        assert_eq!(p.g.len(), n, "n");
        assert_eq!(p.h.len(), n * n, "H");
        assert_eq!(p.b_eq.len(), m_eq, "m_eq");
        assert_eq!(p.a_eq.len(), m_eq * n, "A_eq");
        assert_eq!(p.lo.len(), m, "m");
        assert_eq!(p.c.len(), m * n, "C");
        let out = &mut self.body;
        let _ = writeln!(out, "tick {}", self.ticks);
        // H: lower triangle, column-major.
        let h: Vec<f64> = (0..n)
            .flat_map(|j| (j..n).map(move |i| (i, j)))
            .map(|(i, j)| rounded(p.h[j * n + i]))
            .collect();
        matrix(out, "H", &h, &mut self.last_h);
        dense(out, "g", p.g);
        let a: Vec<f64> = p.a_eq.iter().map(|&v| rounded(v)).collect();
        matrix(out, "A_eq", &a, &mut self.last_a);
        dense(out, "b_eq", p.b_eq);
        let c: Vec<f64> = p.c.iter().map(|&v| rounded(v)).collect();
        matrix(out, "C", &c, &mut self.last_c);
        dense(out, "lo", p.lo);
        dense(out, "hi", p.hi);
        dense(out, "lb", p.lb);
        dense(out, "ub", p.ub);
        self.ticks += 1;
    }

    /// Ticks written so far.
    pub fn len(&self) -> usize {
        self.ticks
    }

    /// Whether no tick was written.
    pub fn is_empty(&self) -> bool {
        self.ticks == 0
    }

    /// The file's text.
    pub fn finish(&self) -> String {
        format!("{}ticks {}\n{}", self.header, self.ticks, self.body)
    }
}

fn matrix(out: &mut String, key: &str, values: &[f64], last: &mut Option<Vec<f64>>) {
    out.push_str(key);
    if last.as_deref() == Some(values) {
        out.push_str(" =\n");
        return;
    }
    sparse(out, values.iter().copied());
    out.push('\n');
    *last = Some(values.to_vec());
}

/// Why a file could not be read.
#[derive(Debug, thiserror::Error)]
#[error("line {line}: {message}")]
pub struct QpReadError {
    /// 1-based line number.
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

struct Lines<'a> {
    inner: std::iter::Enumerate<std::str::Lines<'a>>,
    line: usize,
}

impl<'a> Lines<'a> {
    fn err(&self, message: impl Into<String>) -> QpReadError {
        QpReadError {
            line: self.line,
            message: message.into(),
        }
    }

    /// The next non-comment line, split into its key and the rest.
    fn next(&mut self, key: &str) -> Result<&'a str, QpReadError> {
        for (i, l) in self.inner.by_ref() {
            self.line = i + 1;
            if l.starts_with('#') {
                continue;
            }
            let (k, rest) = l.split_once(' ').unwrap_or((l, ""));
            if k != key {
                return Err(self.err(format!("expected `{key}`, found `{k}`")));
            }
            return Ok(rest);
        }
        Err(self.err(format!("expected `{key}`, found the end of the file")))
    }

    /// A dense vector of `len` numbers (or none, if `optional`).
    fn numbers(
        &self,
        rest: &str,
        len: usize,
        what: &str,
        optional: bool,
    ) -> Result<Vec<f64>, QpReadError> {
        let v: Vec<f64> = rest
            .split_whitespace()
            .map(|t| t.parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|e| self.err(format!("{what}: {e}")))?;
        if v.len() != len && !(optional && v.is_empty()) {
            return Err(self.err(format!("{what}: {} numbers, expected {len}", v.len())));
        }
        Ok(v)
    }

    /// A dense vector line `key ...`.
    fn vector(&mut self, key: &str, len: usize, optional: bool) -> Result<Vec<f64>, QpReadError> {
        let rest = self.next(key)?;
        self.numbers(rest, len, key, optional)
    }

    fn sparse(&self, rest: &str, len: usize, what: &str) -> Result<Vec<f64>, QpReadError> {
        let mut v = Vec::with_capacity(len);
        for t in rest.split_whitespace() {
            if let Some(k) = t.strip_prefix('_') {
                let k: usize = k.parse().map_err(|_| self.err(format!("{what}: `{t}`")))?;
                v.resize(v.len() + k, 0.0);
            } else {
                v.push(t.parse().map_err(|_| self.err(format!("{what}: `{t}`")))?);
            }
        }
        if v.len() > len {
            return Err(self.err(format!("{what}: {} entries, expected {len}", v.len())));
        }
        v.resize(len, 0.0);
        Ok(v)
    }

    /// A matrix line: `None` for `=`.
    fn matrix(&mut self, key: &str, len: usize) -> Result<Option<Vec<f64>>, QpReadError> {
        let rest = self.next(key)?;
        if rest.trim() == "=" {
            return Ok(None);
        }
        self.sparse(rest, len, key).map(Some)
    }
}

fn field<'a>(
    words: &mut impl Iterator<Item = &'a str>,
    key: &str,
    lines: &Lines<'_>,
) -> Result<usize, QpReadError> {
    match (words.next(), words.next()) {
        (Some(k), Some(v)) if k == key => v
            .parse()
            .map_err(|_| lines.err(format!("`{key}`: `{v}` is not a count"))),
        _ => Err(lines.err(format!("expected `{key} <count>`"))),
    }
}

impl QpSequence {
    /// Parses a file's text.
    ///
    /// # Errors
    /// [`QpReadError`] with the line of the first problem.
    pub fn parse(text: &str) -> Result<Self, QpReadError> {
        let mut lines = Lines {
            inner: text.lines().enumerate(),
            line: 0,
        };
        let magic = lines.next("hylo-qp-sequence")?;
        if magic != "1" {
            return Err(lines.err(format!("unknown version `{magic}`")));
        }
        let name = lines.next("name")?.trim().to_string();
        let dims = lines.next("n")?;
        let mut words = std::iter::once("n").chain(dims.split_whitespace());
        let n = field(&mut words, "n", &lines)?;
        let m_eq = field(&mut words, "m_eq", &lines)?;
        let m = field(&mut words, "m", &lines)?;
        let count: usize = lines
            .next("ticks")?
            .trim()
            .parse()
            .map_err(|_| lines.err("`ticks`: not a count"))?;
        let mut ticks: Vec<QpTick> = Vec::with_capacity(count);
        for k in 0..count {
            let t = lines.next("tick")?;
            if t.trim() != k.to_string() {
                return Err(lines.err(format!("expected tick {k}, found `{t}`")));
            }
            let prev = ticks.last();
            let same =
                |lines: &Lines<'_>, what: &str| lines.err(format!("`{what} =` on the first tick"));
            let lower = lines.matrix("H", n * (n + 1) / 2)?;
            let (h, h_changed) = match lower {
                Some(l) => {
                    let mut h = vec![0.0; n * n];
                    let mut it = l.into_iter();
                    for j in 0..n {
                        for i in j..n {
                            let v = it.next().unwrap_or(0.0);
                            h[j * n + i] = v;
                            h[i * n + j] = v;
                        }
                    }
                    (h, true)
                }
                None => (prev.ok_or_else(|| same(&lines, "H"))?.qp.h.clone(), false),
            };
            let g = lines.vector("g", n, false)?;
            let (a_eq, a_eq_changed) = match lines.matrix("A_eq", m_eq * n)? {
                Some(a) => (a, true),
                None => (
                    prev.ok_or_else(|| same(&lines, "A_eq"))?.qp.a_eq.clone(),
                    false,
                ),
            };
            let prev = ticks.last();
            let b_eq = lines.vector("b_eq", m_eq, false)?;
            let (c, c_changed) = match lines.matrix("C", m * n)? {
                Some(c) => (c, true),
                None => (prev.ok_or_else(|| same(&lines, "C"))?.qp.c.clone(), false),
            };
            let lo = lines.vector("lo", m, false)?;
            let hi = lines.vector("hi", m, false)?;
            let lb = lines.vector("lb", n, true)?;
            let ub = lines.vector("ub", n, true)?;
            if lb.len() != ub.len() {
                return Err(lines.err("lb and ub differ in length"));
            }
            ticks.push(QpTick {
                qp: DenseQp {
                    n,
                    h,
                    g,
                    a_eq,
                    b_eq,
                    c,
                    lo,
                    hi,
                    lb,
                    ub,
                },
                h_changed,
                a_eq_changed,
                c_changed,
            });
        }
        Ok(Self {
            name,
            n,
            m_eq,
            m,
            ticks,
        })
    }
}
