//! Breakable LaTeX for long polynomials: `align` rows of a bounded width, and a complete
//! document for `resultant-cli resultant --format latex`.
//!
//! [`MPoly::to_latex`] gives one line, which for the coefficients of `R` runs to thousands of
//! characters and cannot be typeset. [`latex_align_rows`] cuts a polynomial into `align` rows:
//! terms are added to a row while its estimated printed width stays below
//! [`LatexLayout::row_width`] characters, and a coefficient whose numerator or denominator is
//! longer than [`LatexLayout::digits_per_row`] digits is itself split into rows of that many
//! digits, inside `\bigl( .. \bigr)`, with the denominator after `\big/`. Rows are joined by
//! `\\`; continuation rows start with `&\quad` (terms) or `&\qquad` (digits of a number).
//!
//! [`resultant_latex_document`] wraps `F1`, `F2` and the coefficients `c_0 .. c_8` of `R` in a
//! complete document that compiles with `pdflatex` using only `amsmath` (Debian's
//! `texlive-latex-base`), with `\allowdisplaybreaks` so the long displays break across pages.
//! The output is deterministic: terms in the order of [`MPoly::terms`].

use super::multi::MPoly;
use super::print::latex_var_name;

/// Widths used by [`latex_align_rows`], in printed characters (about 5 pt each in 10 pt math).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LatexLayout {
    /// A row of terms is closed before its estimated width would exceed this.
    pub row_width: usize,
    /// A numerator or denominator longer than this is split into rows of this many digits.
    pub digits_per_row: usize,
}

impl Default for LatexLayout {
    /// `row_width = 56`, `digits_per_row = 50`: fits the 345 pt text width of a 10 pt `article`.
    fn default() -> Self {
        LatexLayout {
            row_width: 56,
            digits_per_row: 50,
        }
    }
}

/// Splits a string of digits into pieces of at most `n` (`n >= 1`) characters, in order.
///
/// ```
/// use resultant_toolkit::poly::latex::split_digits;
/// assert_eq!(split_digits("1234567", 3), vec!["123", "456", "7"]);
/// ```
pub fn split_digits(s: &str, n: usize) -> Vec<&str> {
    let n = n.max(1);
    let b = s.as_bytes();
    (0..b.len())
        .step_by(n)
        .map(|i| &s[i..(i + n).min(b.len())])
        .collect()
}

/// The monomial of a term in LaTeX (`x^{2} y`), and its estimated width.
fn monomial(t: &super::multi::Term<'_>) -> (String, usize) {
    let mut parts = Vec::new();
    let mut width = 0;
    for (v, e) in t.powers() {
        let base = latex_var_name(v);
        width += v.len().min(4) + 1;
        if e == 1 {
            parts.push(base);
        } else {
            width += e.to_string().len();
            parts.push(format!("{base}^{{{e}}}"));
        }
    }
    (parts.join(" "), width)
}

/// The rows (without the leading label and `&=`) of `p` in `align`, see the module doc.
///
/// The first row begins with the sign of the first term if it is negative; every further row
/// begins with `&\quad` or `&\qquad`. Join them with `\\` and a line break. The rows are never
/// empty; zero gives `["0"]`.
///
/// ```
/// use resultant_toolkit::poly::latex::{latex_align_rows, LatexLayout};
/// use resultant_toolkit::poly::MPoly;
/// let p: MPoly = "x^3 - 2*x^2*y + 3/4*y - 5".parse().unwrap();
/// let rows = latex_align_rows(&p, LatexLayout { row_width: 14, digits_per_row: 50 });
/// assert_eq!(rows, vec!["x^{3} - 2 x^{2} y", "&\\quad + \\frac{3}{4} y - 5"]);
/// ```
pub fn latex_align_rows(p: &MPoly, layout: LatexLayout) -> Vec<String> {
    if p.is_zero() {
        return vec!["0".to_string()];
    }
    let dmax = layout.digits_per_row.max(1);
    let mut rows: Vec<String> = Vec::new();
    let mut cur = String::new();
    let mut cur_width = 0usize;
    let flush = |rows: &mut Vec<String>, cur: &mut String, w: &mut usize| {
        if !cur.is_empty() {
            if rows.is_empty() {
                rows.push(std::mem::take(cur));
            } else {
                rows.push(format!("&\\quad {}", std::mem::take(cur)));
            }
        }
        *w = 0;
    };
    for (n, t) in p.terms().enumerate() {
        let c = t.coeff();
        let neg = *c < 0u32;
        let sign = match (n == 0, neg) {
            (true, true) => "-",
            (true, false) => "",
            (false, true) => "- ",
            (false, false) => "+ ",
        };
        let num = c.numerator_ref().to_string();
        let den = c.denominator_ref().to_string();
        let (mono, mono_w) = monomial(&t);
        let one = num == "1" && den == "1";
        if num.len() > dmax || den.len() > dmax {
            // a long coefficient: its own rows of digits
            flush(&mut rows, &mut cur, &mut cur_width);
            let mut pieces: Vec<String> = Vec::new();
            let nd = split_digits(&num, dmax);
            for (i, d) in nd.iter().enumerate() {
                let open = if i == 0 { "\\bigl(" } else { "" };
                let close = if i + 1 == nd.len() { "\\bigr)" } else { "" };
                pieces.push(format!("{open}{d}{close}"));
            }
            if den != "1" {
                let dd = split_digits(&den, dmax);
                for (i, d) in dd.iter().enumerate() {
                    let open = if i == 0 { "\\big/\\bigl(" } else { "" };
                    let close = if i + 1 == dd.len() { "\\bigr)" } else { "" };
                    pieces.push(format!("{open}{d}{close}"));
                }
            }
            if !mono.is_empty() {
                let last = pieces.last_mut().expect("a number has digits");
                last.push_str("\\, ");
                last.push_str(&mono);
            }
            for (i, piece) in pieces.into_iter().enumerate() {
                let row = if i == 0 {
                    format!("{sign}{piece}")
                } else {
                    format!("&\\qquad {piece}")
                };
                if i == 0 && rows.is_empty() {
                    rows.push(row);
                } else if i == 0 {
                    rows.push(format!("&\\quad {row}"));
                } else {
                    rows.push(row);
                }
            }
            continue;
        }
        let (coeff, coeff_w) = if den == "1" {
            (num.clone(), num.len())
        } else {
            (
                format!("\\frac{{{num}}}{{{den}}}"),
                num.len().max(den.len()),
            )
        };
        let (body, w) = if mono.is_empty() {
            (coeff, coeff_w)
        } else if one {
            (mono, mono_w)
        } else {
            (format!("{coeff} {mono}"), coeff_w + 1 + mono_w)
        };
        let w = w + 2;
        if cur_width > 0 && cur_width + w > layout.row_width {
            flush(&mut rows, &mut cur, &mut cur_width);
            // a row after a break starts with its sign, even for a positive term
        }
        if !cur.is_empty() {
            cur.push(' ');
        }
        if n > 0 && cur.is_empty() && !neg {
            cur.push_str("+ ");
        } else {
            cur.push_str(sign);
        }
        cur.push_str(&body);
        cur_width += w;
    }
    flush(&mut rows, &mut cur, &mut cur_width);
    rows
}

/// One unnumbered `align` environment `label &= rows`, rows joined by `\\` (each row
/// `\notag`: the document has no `*` anywhere, so a stray multiplication sign is easy to catch).
fn align(label: &str, p: &MPoly, layout: LatexLayout) -> String {
    let rows = latex_align_rows(p, layout);
    let mut s = String::from("\\begin{align}\n");
    s.push_str(&format!("{label} &= {} \\notag", rows[0]));
    for r in &rows[1..] {
        s.push_str(" \\\\\n");
        s.push_str(r);
        s.push_str(" \\notag");
    }
    s.push_str("\n\\end{align}\n");
    s
}

/// A complete LaTeX document showing `F1`, `F2` and `R(y) = sum c_k y^k` with the
/// coefficients `r_by_power[k] = c_k`; `moments` names how the moments appear (`"numeric"`,
/// `"j21-j32"`, ...).
///
/// Compiles with `pdflatex` and `amsmath` alone; every display is breakable (see the module
/// doc), so no row is wider than the text (tested in `tests/resultant_latex.rs`).
pub fn resultant_latex_document(
    f1: &MPoly,
    f2: &MPoly,
    r_by_power: &[MPoly],
    moments: &str,
) -> String {
    let layout = LatexLayout::default();
    let mut s = String::new();
    s.push_str(
        "% resultant-cli resultant --format latex: a complete document (pdflatex, amsmath)\n",
    );
    s.push_str("\\documentclass[10pt]{article}\n\\usepackage{amsmath}\n\\allowdisplaybreaks\n");
    s.push_str("\\begin{document}\n\\noindent\\textbf{\\large The system $F_1 = F_2 = 0$ and its resultant}\n\n");
    let how = if moments == "numeric" {
        "numeric input".to_string()
    } else {
        format!("symbolic coefficients, moments as \\texttt{{{moments}}}")
    };
    s.push_str(&format!("Coefficients: {how}.\n"));
    s.push_str(&align("F_1", f1, layout));
    s.push_str(&align("F_2", f2, layout));
    let top = r_by_power.len().saturating_sub(1);
    s.push_str(&format!(
        "The resultant is $R(y) = \\mathrm{{Res}}_x(F_1, F_2) = \\sum_{{k=0}}^{{{top}}} c_k\\, y^k$, with\n"
    ));
    for (k, c) in r_by_power.iter().enumerate() {
        s.push_str(&align(&format!("c_{{{k}}}"), c, layout));
    }
    s.push_str("\\end{document}\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_numbers_are_split_into_rows_and_rejoin() {
        let big = "123456789".repeat(13); // 117 digits
        let den = "98765432".repeat(9); // 72 digits
        let p: MPoly = format!("-{big}/{den}*x^2 + y").parse().unwrap();
        let rows = latex_align_rows(&p, LatexLayout::default());
        // the digits of the coefficient, read back in order, are the number (after reduction)
        let c = p.terms().next().unwrap().coeff().clone();
        let text: String = rows.join(" ");
        let digits: String = text
            .split("\\big/")
            .next()
            .unwrap()
            .chars()
            .filter(|ch| ch.is_ascii_digit())
            .collect();
        assert_eq!(digits, c.numerator_ref().to_string());
        assert!(rows[0].starts_with("-\\bigl("));
        for r in &rows {
            let visible = r.chars().filter(|ch| ch.is_ascii_digit()).count();
            assert!(visible <= 50 + 2, "{r}");
        }
        assert!(rows.last().unwrap().contains("+ y"));
    }

    #[test]
    fn every_term_appears_once_in_order() {
        let p: MPoly = "x^5 - 3*x^4*y + 7/2*x^3 - x^2*y^2 + 11*x - 13/17*y + 19"
            .parse()
            .unwrap();
        let rows = latex_align_rows(
            &p,
            LatexLayout {
                row_width: 10,
                digits_per_row: 50,
            },
        );
        assert!(rows.len() > 2);
        let joined: String = rows
            .iter()
            .map(|r| r.trim_start_matches("&\\quad "))
            .collect::<Vec<_>>()
            .join(" ");
        assert_eq!(joined, p.to_latex());
    }
}
