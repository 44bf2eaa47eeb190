//! `documentation/index.html` of the FMU, generated from the variable table.

use fmi_shell::variable::{Causality, Variable};
use fmi_shell::Info;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The page: `about` is the model's own HTML (what it is, its solver and limits), `model_text`
/// its longer description (Markdown, shown as text), `platforms` the binaries it ships (each
/// folder under `binaries/` and the oldest system it runs on).
pub fn index_html<B>(
    info: &Info,
    vars: &[Variable<B>],
    guid: &str,
    about: &str,
    model_text: Option<&str>,
    platforms: &[(&str, &str)],
) -> String {
    let mut h = String::new();
    h.push_str(&format!("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{} FMU</title>\n", esc(info.identifier)));
    h.push_str("<style>body{font-family:sans-serif;max-width:70em;margin:2em auto;line-height:1.4}table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:2px 6px;text-align:left;vertical-align:top}th{background:#eee}pre{background:#f6f6f6;padding:1em;overflow-x:auto}</style>\n</head>\n<body>\n");
    h.push_str(&format!(
        "<h1>{}: {} (FMI 2.0 co-simulation)</h1>\n",
        esc(info.identifier),
        esc(info.description)
    ));
    h.push_str(&format!(
        "<p>GUID <code>{}</code>, version {}.</p>\n",
        esc(guid),
        env!("CARGO_PKG_VERSION")
    ));
    h.push_str(about);
    h.push_str("<h2>Platforms</h2>\n<ul>\n");
    for (dir, minimum) in platforms {
        h.push_str(&format!(
            "<li><code>binaries/{dir}</code>: {}</li>\n",
            esc(minimum)
        ));
    }
    h.push_str("</ul>\n<p>Inputs may change at every communication point. Each input declares <code>min</code>, <code>max</code> and <code>nominal</code>: a value within a few ulps of a bound is taken as the bound, one further outside is refused with <code>fmi2Discard</code> and the input keeps its value.</p>\n");
    for (title, pred) in [
        ("Inputs", Causality::Input),
        ("Outputs", Causality::Output),
        ("Parameters", Causality::Parameter),
        ("Local variables", Causality::Local),
    ] {
        if !vars.iter().any(|v| v.causality == pred) {
            continue;
        }
        h.push_str(&format!("<h2>{title}</h2>\n<table>\n<tr><th>name</th><th>value reference</th><th>start</th><th>range</th><th>unit</th><th>description</th></tr>\n"));
        for v in vars.iter().filter(|v| v.causality == pred) {
            let bound = |b: Option<f64>, open: &str| {
                b.map_or_else(|| open.to_string(), |x| format!("{x:?}"))
            };
            let range = if v.min.is_some() || v.max.is_some() {
                format!("[{}, {}]", bound(v.min, "-inf"), bound(v.max, "inf"))
            } else {
                String::new()
            };
            h.push_str(&format!(
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                esc(v.name),
                v.vr,
                v.start
                    .map_or_else(|| "calculated".into(), |s| format!("{s:?}")),
                range,
                esc(v.unit),
                esc(&v.description)
            ));
        }
        h.push_str("</table>\n");
    }
    if let Some(text) = model_text {
        h.push_str("<hr>\n");
        h.push_str(&markdown(text));
    }
    h.push_str("</body>\n</html>\n");
    h
}

/// Inline Markdown: `code` spans; the rest escaped.
fn inline(s: &str) -> String {
    let mut out = String::new();
    for (i, part) in s.split('`').enumerate() {
        if i % 2 == 1 {
            out.push_str(&format!("<code>{}</code>", esc(part)));
        } else {
            out.push_str(&esc(part).replace("*", ""));
        }
    }
    out
}

/// The subset of Markdown that `docs/model.md` uses: headings, paragraphs, tables, lists.
pub fn markdown(text: &str) -> String {
    let mut h = String::new();
    let mut para: Vec<&str> = Vec::new();
    let mut table: Vec<Vec<String>> = Vec::new();
    let flush_para = |para: &mut Vec<&str>, h: &mut String| {
        if !para.is_empty() {
            h.push_str(&format!("<p>{}</p>\n", inline(&para.join(" "))));
            para.clear();
        }
    };
    let flush_table = |table: &mut Vec<Vec<String>>, h: &mut String| {
        if table.is_empty() {
            return;
        }
        h.push_str("<table>\n");
        for (i, row) in table.iter().enumerate() {
            let tag = if i == 0 { "th" } else { "td" };
            h.push_str("<tr>");
            for c in row {
                h.push_str(&format!("<{tag}>{}</{tag}>", inline(c)));
            }
            h.push_str("</tr>\n");
        }
        h.push_str("</table>\n");
        table.clear();
    };
    for line in text.lines() {
        let t = line.trim();
        if t.starts_with('|') {
            flush_para(&mut para, &mut h);
            let cells: Vec<String> = t
                .trim_matches('|')
                .split(" | ")
                .map(|c| c.trim().trim_matches('|').trim().to_string())
                .collect();
            if !t.chars().all(|ch| matches!(ch, '|' | '-' | ':' | ' ')) {
                table.push(cells);
            }
            continue;
        }
        flush_table(&mut table, &mut h);
        if let Some(rest) = t.strip_prefix("## ") {
            flush_para(&mut para, &mut h);
            h.push_str(&format!("<h3>{}</h3>\n", inline(rest)));
        } else if let Some(rest) = t.strip_prefix("# ") {
            flush_para(&mut para, &mut h);
            h.push_str(&format!("<h2>{}</h2>\n", inline(rest)));
        } else if t.is_empty() {
            flush_para(&mut para, &mut h);
        } else {
            para.push(t);
        }
    }
    flush_para(&mut para, &mut h);
    flush_table(&mut table, &mut h);
    h
}
