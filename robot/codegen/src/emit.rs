//! A tiny straight-line code builder: 3-vectors known either as constants or as named `[f64; 3]`
//! variables, linear combinations with constant folding (no multiplication by 0 or ±1 survives,
//! since the compiler may not fold `x * 0.0` under IEEE rules), and dead-code elimination.

use std::collections::HashSet;

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

/// Magnitude under which a generated constant is taken as exactly 0 (and within which of ±1 as
/// exactly ±1): round-off of trigonometric functions at multiples of π/2 is ~1e-16.
pub(crate) const SNAP: f64 = 1e-13;

/// Snaps round-off: values within [`SNAP`] of 0 or ±1 become exactly 0 or ±1.
pub(crate) fn snap(x: f64) -> f64 {
    if x.abs() < SNAP {
        0.0
    } else if (x - 1.0).abs() < SNAP {
        1.0
    } else if (x + 1.0).abs() < SNAP {
        -1.0
    } else {
        x
    }
}

/// An identifier.
pub(crate) fn ident(name: &str) -> Ident {
    Ident::new(name, Span::call_site())
}

/// A float literal (with its sign as a separate token; `±inf` as `f64` constants).
pub(crate) fn float(x: f64) -> TokenStream {
    if x == f64::INFINITY {
        return quote!(f64::INFINITY);
    }
    if x == f64::NEG_INFINITY {
        return quote!(f64::NEG_INFINITY);
    }
    let lit = Literal::f64_unsuffixed(x.abs());
    if x.is_sign_negative() && x != 0.0 {
        quote!(-#lit)
    } else {
        quote!(#lit)
    }
}

/// A 3-vector of the generated code.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum V3 {
    /// Known at generation time.
    Const([f64; 3]),
    /// A `[f64; 3]` variable, possibly negated.
    Var { name: String, neg: bool },
}

impl V3 {
    pub(crate) fn zero() -> V3 {
        V3::Const([0.0; 3])
    }

    /// Element `i` as an expression (and the variable it reads, if any).
    pub(crate) fn element(&self, i: usize) -> TokenStream {
        match self {
            V3::Const(c) => float(c[i]),
            V3::Var { name, neg } => {
                let (n, i) = (ident(name), Literal::usize_unsuffixed(i));
                if *neg {
                    quote!(-#n[#i])
                } else {
                    quote!(#n[#i])
                }
            }
        }
    }

    /// The whole vector as an expression.
    pub(crate) fn tokens(&self) -> TokenStream {
        match self {
            V3::Var { name, neg: false } => {
                let n = ident(name);
                quote!(#n)
            }
            _ => {
                let (a, b, c) = (self.element(0), self.element(1), self.element(2));
                quote!([#a, #b, #c])
            }
        }
    }

    /// Variable read, if any.
    pub(crate) fn var(&self) -> Option<&str> {
        match self {
            V3::Var { name, .. } => Some(name),
            V3::Const(_) => None,
        }
    }

    /// Negated.
    pub(crate) fn neg(&self) -> V3 {
        match self {
            V3::Const(c) => {
                V3::Const([-c[0], -c[1], -c[2]].map(|x| if x == 0.0 { 0.0 } else { x }))
            }
            V3::Var { name, neg } => V3::Var {
                name: name.clone(),
                neg: !neg,
            },
        }
    }
}

/// A scalar coefficient: a constant or a named `f64` variable (possibly negated).
#[derive(Clone, Debug)]
pub(crate) enum Coef {
    Const(f64),
    Scalar { name: String, neg: bool },
}

#[derive(Debug)]
struct Stmt {
    defines: Vec<String>,
    uses: Vec<String>,
    tokens: TokenStream,
    /// Side effects (stores): always kept.
    root: bool,
    /// A comment heading the statements up to the next comment.
    comment: bool,
}

/// Statements of one generated function body, in order.
#[derive(Debug, Default)]
pub(crate) struct Program {
    stmts: Vec<Stmt>,
    names: HashSet<String>,
}

impl Program {
    /// A comment line heading the following statements (kept if any of them is).
    pub(crate) fn comment(&mut self, text: &str) {
        let text = text.replace('"', "'");
        self.stmts.push(Stmt {
            defines: Vec::new(),
            uses: Vec::new(),
            tokens: quote!(__comment!(#text);),
            root: false,
            comment: true,
        });
    }

    /// `let <pattern> = <value>;` defining `defines` and reading `uses`.
    pub(crate) fn define(&mut self, defines: &[&str], uses: &[&str], tokens: TokenStream) {
        for d in defines {
            assert!(
                self.names.insert((*d).to_owned()),
                "generator bug: {d} defined twice"
            );
        }
        self.stmts.push(Stmt {
            defines: defines.iter().map(|s| (*s).to_owned()).collect(),
            uses: uses.iter().map(|s| (*s).to_owned()).collect(),
            tokens,
            root: false,
            comment: false,
        });
    }

    /// A statement with side effects (always kept).
    pub(crate) fn effect(&mut self, uses: &[&str], tokens: TokenStream) {
        self.stmts.push(Stmt {
            defines: Vec::new(),
            uses: uses.iter().map(|s| (*s).to_owned()).collect(),
            tokens,
            root: true,
            comment: false,
        });
    }

    /// Stores `value` with `store(value_tokens)`.
    pub(crate) fn store_v3(&mut self, value: &V3, store: impl FnOnce(TokenStream) -> TokenStream) {
        let uses: Vec<&str> = value.var().into_iter().collect();
        let tokens = store(value.tokens());
        self.effect(&uses, tokens);
    }

    /// The linear combination `offset + Σ coef_k v_k`, folded: constants are summed, zero terms
    /// dropped, a lone ±1 term becomes an alias of its variable; otherwise `let name = [..];`.
    pub(crate) fn lincomb(&mut self, name: &str, offset: Option<&V3>, terms: &[(Coef, V3)]) -> V3 {
        let mut acc = [0.0; 3];
        let mut symbolic: Vec<(Coef, V3)> = Vec::new();
        if let Some(o) = offset {
            match o {
                V3::Const(c) => (0..3).for_each(|i| acc[i] += c[i]),
                v => symbolic.push((Coef::Const(1.0), v.clone())),
            }
        }
        for (coef, v) in terms {
            match (coef, v) {
                (Coef::Const(c), _) if *c == 0.0 => {}
                (_, V3::Const(x)) if x.iter().all(|&e| e == 0.0) => {}
                (Coef::Const(c), V3::Const(x)) => (0..3).for_each(|i| acc[i] += c * x[i]),
                _ => symbolic.push((coef.clone(), v.clone())),
            }
        }
        let acc = acc.map(snap);
        if symbolic.is_empty() {
            return V3::Const(acc);
        }
        if symbolic.len() == 1 && acc.iter().all(|&a| a == 0.0) {
            if let (Coef::Const(c), V3::Var { .. }) = &symbolic[0] {
                if *c == 1.0 {
                    return symbolic[0].1.clone();
                }
                if *c == -1.0 {
                    return symbolic[0].1.neg();
                }
            }
        }
        let mut uses: Vec<String> = Vec::new();
        let mut elements = Vec::new();
        for i in 0..3 {
            // Signed monomials of element i.
            let mut monomials: Vec<(bool, TokenStream)> = Vec::new();
            for (coef, v) in &symbolic {
                let (vneg, vtok) = match v {
                    V3::Const(x) => {
                        if x[i] == 0.0 {
                            continue;
                        }
                        (x[i] < 0.0, float(x[i].abs()))
                    }
                    V3::Var { name, neg } => {
                        let (n, il) = (ident(name), Literal::usize_unsuffixed(i));
                        (*neg, quote!(#n[#il]))
                    }
                };
                let (cneg, ctok) = match coef {
                    Coef::Const(c) => (
                        *c < 0.0,
                        if c.abs() == 1.0 {
                            None
                        } else {
                            Some(float(c.abs()))
                        },
                    ),
                    Coef::Scalar { name, neg } => {
                        let n = ident(name);
                        (*neg, Some(quote!(#n)))
                    }
                };
                if let V3::Var { name, .. } = v {
                    uses.push(name.clone());
                }
                if let Coef::Scalar { name, .. } = coef {
                    uses.push(name.clone());
                }
                let term = match ctok {
                    Some(c) => quote!(#c * #vtok),
                    None => vtok,
                };
                monomials.push((vneg != cneg, term));
            }
            if acc[i] != 0.0 {
                monomials.push((acc[i] < 0.0, float(acc[i].abs())));
            }
            elements.push(sum(&monomials));
        }
        let n = ident(name);
        let (e0, e1, e2) = (&elements[0], &elements[1], &elements[2]);
        uses.sort();
        uses.dedup();
        let uses_ref: Vec<&str> = uses.iter().map(String::as_str).collect();
        self.define(&[name], &uses_ref, quote!(let #n = [#e0, #e1, #e2];));
        V3::Var {
            name: name.to_owned(),
            neg: false,
        }
    }

    /// The statements still needed by a side effect, in order (dead code removed, comments kept
    /// where their group survives).
    pub(crate) fn finish(self) -> TokenStream {
        let mut live: HashSet<String> = HashSet::new();
        let mut keep = vec![false; self.stmts.len()];
        for (i, s) in self.stmts.iter().enumerate().rev() {
            if s.comment {
                continue;
            }
            if s.root || s.defines.iter().any(|d| live.contains(d)) {
                keep[i] = true;
                live.extend(s.uses.iter().cloned());
            }
        }
        // A comment is kept if a statement of its group is.
        let mut group_live = false;
        for i in (0..self.stmts.len()).rev() {
            if self.stmts[i].comment {
                keep[i] = group_live;
                group_live = false;
            } else if keep[i] {
                group_live = true;
            }
        }
        let kept = self
            .stmts
            .into_iter()
            .zip(keep)
            .filter(|(_, k)| *k)
            .map(|(s, _)| s.tokens);
        quote!(#(#kept)*)
    }
}

/// `a + b - c` from signed monomials (`0.0` if empty).
fn sum(monomials: &[(bool, TokenStream)]) -> TokenStream {
    let mut out = TokenStream::new();
    for (k, (neg, t)) in monomials.iter().enumerate() {
        match (k, neg) {
            (0, false) => out.extend(t.clone()),
            (0, true) => out.extend(quote!(-#t)),
            (_, false) => out.extend(quote!(+ #t)),
            (_, true) => out.extend(quote!(- #t)),
        }
    }
    if out.is_empty() {
        out = quote!(0.0);
    }
    out
}

/// Replaces the `__comment!("…");` marker statements of formatted code (on one line, or wrapped by
/// the formatter over several) by `// …` lines.
pub(crate) fn expand_comments(code: &str) -> String {
    let mut out = String::with_capacity(code.len());
    let mut lines = code.lines();
    while let Some(line) = lines.next() {
        let trimmed = line.trim_start();
        let indent = &line[..line.len() - trimmed.len()];
        let Some(rest) = trimmed.strip_prefix("__comment!(") else {
            out.push_str(line);
            out.push('\n');
            continue;
        };
        let mut literal = rest.to_owned();
        while !literal.trim_end().ends_with(");") {
            match lines.next() {
                Some(next) => literal.push_str(next.trim()),
                None => break,
            }
        }
        let literal = literal.trim_end().trim_end_matches(");").trim();
        let text = literal
            .trim_matches('"')
            .replace("\\'", "'")
            .replace("\\\"", "\"");
        out.push_str(indent);
        out.push_str("// ");
        out.push_str(&text);
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(t: TokenStream) -> String {
        t.to_string()
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
    }

    #[test]
    fn snapping() {
        assert_eq!(snap(1e-17), 0.0);
        assert_eq!(snap(1.0 - 1e-16), 1.0);
        assert_eq!(snap(-1.0 + 1e-15), -1.0);
        assert_eq!(snap(0.3), 0.3);
    }

    #[test]
    fn lincomb_folds_constants_zeros_and_unit_terms() {
        let mut p = Program::default();
        let x = V3::Var {
            name: "x".into(),
            neg: false,
        };
        // 1·x alone is an alias, −1·x a negated alias: no statement.
        assert_eq!(p.lincomb("a", None, &[(Coef::Const(1.0), x.clone())]), x);
        assert_eq!(
            p.lincomb("b", None, &[(Coef::Const(-1.0), x.clone())]),
            x.neg()
        );
        // Zero terms vanish; constants fold.
        let c = p.lincomb(
            "c",
            Some(&V3::Const([1.0, 2.0, 3.0])),
            &[
                (Coef::Const(0.0), x.clone()),
                (Coef::Const(2.0), V3::Const([1.0, 0.0, -1.0])),
            ],
        );
        assert_eq!(c, V3::Const([3.0, 2.0, 1.0]));
        // A real combination emits one statement without multiplications by 0 or 1.
        let y = V3::Var {
            name: "y".into(),
            neg: true,
        };
        let d = p.lincomb(
            "d",
            Some(&x),
            &[
                (Coef::Const(0.5), y),
                (Coef::Const(0.0), V3::Const([9.0; 3])),
            ],
        );
        assert_eq!(d.var(), Some("d"));
        let code = text(p.finish());
        assert!(
            code.is_empty(),
            "nothing is stored, so everything is dead: {code}"
        );
    }

    #[test]
    fn dead_code_is_dropped_and_comments_follow_their_group() {
        let mut p = Program::default();
        let x = V3::Var {
            name: "x".into(),
            neg: false,
        };
        p.comment("dead group");
        let _dead = p.lincomb("dead", None, &[(Coef::Const(2.0), x.clone())]);
        p.comment("live group");
        let live = p.lincomb("live", None, &[(Coef::Const(3.0), x)]);
        p.store_v3(&live, |v| quote!(s.out = #v;));
        let code = text(p.finish());
        assert!(!code.contains("dead"), "{code}");
        assert!(
            code.contains("live group") && code.contains("let live = [3.0 * x [0]"),
            "{code}"
        );
    }

    #[test]
    fn comment_markers_become_comments() {
        let code = "fn f() {\n    __comment!(\"hip: revolute\");\n    __comment!(\n        \"a long one\"\n    );\n    let a = 1;\n}\n";
        let out = expand_comments(code);
        assert_eq!(
            out,
            "fn f() {\n    // hip: revolute\n    // a long one\n    let a = 1;\n}\n"
        );
    }

    #[test]
    fn float_literals_keep_their_value_and_sign() {
        assert_eq!(float(-0.25).to_string().replace(' ', ""), "-0.25");
        assert_eq!(float(2.0).to_string(), "2.0");
        assert_eq!(
            float(f64::INFINITY).to_string().replace(' ', ""),
            "f64::INFINITY"
        );
        let x = 0.1 + 0.2;
        assert_eq!(float(x).to_string().parse::<f64>().unwrap(), x);
    }
}
