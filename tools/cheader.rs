//! A small reader for the C headers of GL, GLU and OSMesa, shared by `tests/headers.rs` and
//! `tests/abi.rs` (each includes it with `#[path = "../tools/cheader.rs"] mod cheader;`).
//!
//! It understands exactly what these headers contain: object-like `#define NAME VALUE`
//! lines, `GLAPI <ret> GLAPIENTRY|APIENTRY <name>(<params>);` prototypes and
//! `typedef <ret> (APIENTRYP PFN...PROC)(<params>);` pointer types. Signatures are
//! normalised so that whitespace, parameter names, `GLvoid` versus `void` and `T x[16]`
//! versus `T *x` do not count as differences.

#![allow(dead_code)]

use std::collections::BTreeMap;

/// One declared function (or function pointer type): normalised return type and parameters.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Signature {
    pub ret: String,
    pub params: Vec<String>,
}

impl std::fmt::Display for Signature {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} ({})", self.ret, self.params.join(", "))
    }
}

/// Everything read from one header text, in source order.
#[derive(Default, Debug)]
pub struct Header {
    /// `#define NAME VALUE` (object-like macros with a value).
    pub defines: Vec<(String, String)>,
    /// `GLAPI ... name(...)` prototypes.
    pub functions: Vec<(String, Signature)>,
    /// `typedef ret (APIENTRYP NAME)(...)` pointer types.
    pub pointer_types: Vec<(String, Signature)>,
}

impl Header {
    pub fn function_map(&self) -> BTreeMap<String, Vec<Signature>> {
        let mut m: BTreeMap<String, Vec<Signature>> = BTreeMap::new();
        for (n, s) in &self.functions {
            m.entry(n.clone()).or_default().push(s.clone());
        }
        m
    }
}

/// Removes `/* */` and `//` comments and joins backslash-continued lines.
pub fn strip_comments(text: &str) -> String {
    let joined = text.replace("\\\r\n", " ").replace("\\\n", " ");
    let b = joined.as_bytes();
    let mut out = String::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'/' && i + 1 < b.len() && b[i + 1] == b'*' {
            match joined[i + 2..].find("*/") {
                Some(end) => {
                    out.push(' ');
                    i = i + 2 + end + 2;
                }
                None => break,
            }
        } else if b[i] == b'/' && i + 1 < b.len() && b[i + 1] == b'/' {
            match joined[i..].find('\n') {
                Some(end) => i += end,
                None => break,
            }
        } else {
            let ch = joined[i..].chars().next().unwrap_or(' ');
            out.push(ch);
            i += ch.len_utf8();
        }
    }
    out
}

fn is_ident_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// Splits a C type/declarator fragment into identifiers, `*` and array suffixes.
fn tokens(s: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut chars = s.chars().peekable();
    while let Some(c) = chars.next() {
        if is_ident_char(c) {
            cur.push(c);
            continue;
        }
        if !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
        match c {
            '*' => out.push("*".to_string()),
            '[' => {
                // An array parameter is a pointer.
                for d in chars.by_ref() {
                    if d == ']' {
                        break;
                    }
                }
                out.push("[]".to_string());
            }
            _ => {}
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

fn norm_type_tokens(toks: Vec<String>) -> String {
    toks.into_iter()
        .map(|t| if t == "GLvoid" { "void".to_string() } else { t })
        .collect::<Vec<_>>()
        .join(" ")
}

/// Normalises one parameter: drops its name, `GLvoid` -> `void`, `x[N]` -> `*`.
pub fn norm_param(p: &str) -> String {
    let mut toks = tokens(p);
    let array = toks.last().map(|t| t == "[]").unwrap_or(false);
    if array {
        toks.pop();
    }
    let idents = toks.iter().filter(|t| t.as_str() != "*").count();
    if let Some(last) = toks.last() {
        // The name is the last identifier, if there is a type before it.
        if last != "*" && idents >= 2 && last != "const" {
            toks.pop();
        }
    }
    if array {
        toks.push("*".to_string());
    }
    norm_type_tokens(toks)
}

/// Normalises a parameter list (`void` and empty both mean no parameters).
pub fn norm_params(list: &str) -> Vec<String> {
    let t = list.split_whitespace().collect::<Vec<_>>().join(" ");
    if t.is_empty() || t == "void" {
        return Vec::new();
    }
    t.split(',').map(norm_param).collect()
}

/// Normalises a return type.
pub fn norm_ret(ret: &str) -> String {
    norm_type_tokens(tokens(ret))
}

/// Reads defines, prototypes and pointer types from header text.
pub fn parse(text: &str) -> Header {
    let text = strip_comments(text);
    let mut h = Header::default();
    let mut code = String::new();
    for line in text.lines() {
        let t = line.trim_start();
        if let Some(rest) = t.strip_prefix('#') {
            let rest = rest.trim_start();
            if let Some(def) = rest.strip_prefix("define") {
                if !def.starts_with(|c: char| c.is_whitespace()) {
                    continue;
                }
                let def = def.trim_start();
                let name_len = def.find(|c: char| !is_ident_char(c)).unwrap_or(def.len());
                let (name, value) = def.split_at(name_len);
                if value.starts_with('(') {
                    continue; // function-like macro
                }
                let value = value.split_whitespace().collect::<Vec<_>>().join(" ");
                if !name.is_empty() && !value.is_empty() {
                    h.defines.push((name.to_string(), value));
                }
            }
            continue;
        }
        code.push_str(line);
        code.push('\n');
    }
    for stmt in code.split(';') {
        let s = stmt.split_whitespace().collect::<Vec<_>>().join(" ");
        // Prototype: ... GLAPI <ret> (GLAPIENTRY|APIENTRY) <name> ( <params> )
        if let Some(pos) = s.find("GLAPI ") {
            let decl = &s[pos + "GLAPI ".len()..];
            let (Some(open), Some(close)) = (decl.find('('), decl.rfind(')')) else {
                continue;
            };
            let head = &decl[..open];
            let params = &decl[open + 1..close];
            let head_toks = tokens(head);
            let Some(name) = head_toks.last().cloned() else {
                continue;
            };
            let ret_toks: Vec<String> = head_toks[..head_toks.len() - 1]
                .iter()
                .filter(|t| *t != "GLAPIENTRY" && *t != "APIENTRY")
                .cloned()
                .collect();
            h.functions.push((
                name,
                Signature {
                    ret: norm_type_tokens(ret_toks),
                    params: norm_params(params),
                },
            ));
            continue;
        }
        // Pointer type: typedef <ret> ( APIENTRYP <NAME> ) ( <params> )
        if let Some(pos) = s.find("typedef ") {
            let decl = &s[pos + "typedef ".len()..];
            let Some(ap) = decl.find("APIENTRYP") else {
                continue;
            };
            let Some(open1) = decl[..ap].rfind('(') else {
                continue;
            };
            let ret = &decl[..open1];
            let after = &decl[ap + "APIENTRYP".len()..];
            let Some(close1) = after.find(')') else {
                continue;
            };
            let name = after[..close1].trim().to_string();
            let rest = &after[close1 + 1..];
            let (Some(open2), Some(close2)) = (rest.find('('), rest.rfind(')')) else {
                continue;
            };
            h.pointer_types.push((
                name,
                Signature {
                    ret: norm_ret(ret),
                    params: norm_params(&rest[open2 + 1..close2]),
                },
            ));
        }
    }
    h
}

/// The text of the block `#ifndef NAME` / `#define NAME 1` ... `#endif /* NAME */`, as Khronos
/// style headers write version and extension blocks.
pub fn feature_block<'a>(text: &'a str, name: &str) -> Option<&'a str> {
    let start_pat = format!("#ifndef {name}\n#define {name} 1\n");
    let start = text.find(&start_pat)?;
    let body = &text[start + start_pat.len()..];
    let end = body.find(&format!("#endif /* {name} */"))?;
    Some(&body[..end])
}

/// Names of all feature blocks (`#ifndef X` immediately followed by `#define X 1`).
pub fn feature_block_names(text: &str) -> Vec<String> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    for w in lines.windows(2) {
        if let Some(n) = w[0].strip_prefix("#ifndef ") {
            let n = n.trim();
            if w[1].trim() == format!("#define {n} 1") {
                out.push(n.to_string());
            }
        }
    }
    out
}

/// Parses an integer literal (decimal, hex or octal, with u/l suffixes).
pub fn int_value(v: &str) -> Option<u128> {
    let v = v.trim().trim_end_matches(['u', 'U', 'l', 'L']);
    if let Some(h) = v.strip_prefix("0x").or_else(|| v.strip_prefix("0X")) {
        u128::from_str_radix(h, 16).ok()
    } else if v.len() > 1 && v.starts_with('0') {
        u128::from_str_radix(&v[1..], 8).ok()
    } else {
        v.parse().ok()
    }
}

/// Whether two macro values are the same: equal integers, or equal text otherwise.
pub fn same_value(a: &str, b: &str) -> bool {
    match (int_value(a), int_value(b)) {
        (Some(x), Some(y)) => x == y,
        _ => a.split_whitespace().eq(b.split_whitespace()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn params_lose_names() {
        assert_eq!(norm_param("const GLvoid *pixels"), "const void *");
        assert_eq!(norm_param("GLenum"), "GLenum");
        assert_eq!(norm_param("const GLdouble m[16]"), "const GLdouble *");
        assert_eq!(norm_param("unsigned enable_value"), "unsigned");
        assert_eq!(norm_param("void **buffer"), "void * *");
    }
}
