//! An FMU's `documentation/` from a folder of Markdown pages: each page rendered to one self-contained HTML page
//! (CommonMark with tables and `$…$` / `$$…$$` math, the math as MathML), links between pages pointed at the
//! rendered pages, every heading given its forge-style anchor, and the images the pages show copied beside them.
//! A link that leaves the folder, names a missing file or a missing heading, or a formula that does not parse, is
//! refused: the FMU's documentation has no dead ends.

use pulldown_cmark::{CowStr, Event, HeadingLevel, Options, Parser, Tag, TagEnd};
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The anchor a forge gives a heading: lower case, letters, digits, `-` and `_` kept, spaces to `-`, the rest
/// dropped; a repeated anchor in one page gets `-1`, `-2`, … (see [`page_anchors`]).
pub fn slug(heading: &str) -> String {
    heading
        .chars()
        .flat_map(char::to_lowercase)
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

fn options() -> Options {
    Options::ENABLE_TABLES | Options::ENABLE_MATH | Options::ENABLE_STRIKETHROUGH
}

/// The anchors of a Markdown page's headings, in order, repeated ones numbered as a forge numbers them.
pub fn page_anchors(markdown: &str) -> Vec<String> {
    let mut anchors = Vec::new();
    let mut seen: BTreeMap<String, usize> = BTreeMap::new();
    let mut text: Option<String> = None;
    for event in Parser::new_ext(markdown, options()) {
        match event {
            Event::Start(Tag::Heading { .. }) => text = Some(String::new()),
            Event::End(TagEnd::Heading(_)) => {
                let base = slug(&text.take().unwrap_or_default());
                let n = seen.entry(base.clone()).or_insert(0);
                anchors.push(if *n == 0 { base } else { format!("{base}-{n}") });
                *n += 1;
            }
            Event::Text(t) | Event::Code(t) | Event::InlineMath(t) => {
                if let Some(s) = text.as_mut() {
                    s.push_str(&t);
                }
            }
            _ => {}
        }
    }
    anchors
}

/// `a/b/../c` → `a/c` for a '/'-separated path relative to the folder; `None` if it climbs out of it.
fn normalize(path: &str) -> Option<String> {
    let mut parts: Vec<&str> = Vec::new();
    for part in path.split('/') {
        match part {
            "" | "." => {}
            ".." => {
                parts.pop()?;
            }
            p => parts.push(p),
        }
    }
    Some(parts.join("/"))
}

fn is_external(url: &str) -> bool {
    url.contains("://") || url.starts_with("mailto:") || url.starts_with('/')
}

fn html_name(md: &str) -> String {
    format!("{}.html", md.strip_suffix(".md").unwrap_or(md))
}

fn math(latex: &str, display: bool, page: &str) -> Result<String, String> {
    use pulldown_latex::{config::DisplayMode, push_mathml, Parser, RenderConfig, Storage};
    let storage = Storage::new();
    let events: Vec<_> = Parser::new(latex, &storage).collect();
    if let Some(Err(e)) = events.iter().find(|e| e.is_err()) {
        return Err(format!("{page}: the formula `{latex}` does not parse: {e}"));
    }
    let config = RenderConfig {
        display_mode: if display { DisplayMode::Block } else { DisplayMode::Inline },
        annotation: Some(latex),
        ..RenderConfig::default()
    };
    let mut out = String::new();
    push_mathml(&mut out, events.into_iter(), config).map_err(|e| format!("{page}: formula `{latex}`: {e}"))?;
    Ok(out)
}

/// Every Markdown page under `dir` rendered (`name.md` → `name.html`, the Markdown beside it), plus the files the
/// pages link or show, keyed by their path relative to `dir`. `generated` names pages the packager writes itself
/// (e.g. `variables.html`): links to them are kept, and a Markdown page of that name is left out when it holds
/// `marker` (it is the generated page's Markdown copy), refused otherwise.
pub fn render_folder(
    dir: &Path,
    generated: &BTreeSet<String>,
    marker: &str,
    css: &str,
) -> Result<BTreeMap<String, Vec<u8>>, String> {
    let mut sources = BTreeMap::new();
    collect_markdown(dir, "", &mut sources)?;
    let mut anchors: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for (name, text) in &sources {
        if generated.contains(&html_name(name)) && !text.contains(marker) {
            return Err(format!("{name} would replace the generated {} in documentation/", html_name(name)));
        }
        anchors.insert(name.clone(), page_anchors(text));
    }
    let mut files = BTreeMap::new();
    let mut assets = BTreeSet::new();
    for (name, text) in &sources {
        if generated.contains(&html_name(name)) {
            continue;
        }
        let html = render_page(name, text, &anchors, generated, &mut assets, css)?;
        files.insert(html_name(name), html.into_bytes());
        files.insert(name.clone(), text.clone().into_bytes());
    }
    for asset in assets {
        let bytes = std::fs::read(dir.join(&asset)).map_err(|e| format!("cannot read {asset}: {e}"))?;
        files.insert(asset, bytes);
    }
    Ok(files)
}

fn collect_markdown(dir: &Path, prefix: &str, out: &mut BTreeMap<String, String>) -> Result<(), String> {
    let entries = std::fs::read_dir(dir).map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
    for entry in entries {
        let entry = entry.map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
        let name = entry.file_name().into_string().map_err(|n| format!("{n:?} in {} is not UTF-8", dir.display()))?;
        let rel = if prefix.is_empty() { name.clone() } else { format!("{prefix}/{name}") };
        let path = entry.path();
        if path.is_dir() {
            collect_markdown(&path, &rel, out)?;
        } else if name.ends_with(".md") {
            let text = std::fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
            out.insert(rel, text);
        }
    }
    Ok(())
}

/// A link's target relative to the folder, checked; the URL to write in the rendered page.
fn resolve(
    page: &str,
    url: &str,
    anchors: &BTreeMap<String, Vec<String>>,
    generated: &BTreeSet<String>,
    assets: &mut BTreeSet<String>,
) -> Result<String, String> {
    if is_external(url) {
        return Ok(url.to_owned());
    }
    let (path, fragment) = match url.split_once('#') {
        Some((p, f)) => (p, Some(f)),
        None => (url, None),
    };
    let check_anchor = |md: &str| match (fragment, anchors.get(md)) {
        (Some(f), Some(list)) if !list.iter().any(|a| a == f) => {
            Err(format!("{page}: the link {url} names no heading of {md}"))
        }
        _ => Ok(()),
    };
    if path.is_empty() {
        check_anchor(page)?;
        return Ok(url.to_owned());
    }
    let base = page.rsplit_once('/').map_or("", |(d, _)| d);
    let target = normalize(&format!("{base}/{path}"))
        .ok_or_else(|| format!("{page}: the link {url} leaves the documentation"))?;
    if target.ends_with(".md") {
        if generated.contains(&html_name(&target)) {
            // The generated page's anchors are the packager's own.
        } else if anchors.contains_key(&target) {
            check_anchor(&target)?;
        } else {
            return Err(format!("{page}: the link {url} names a page that does not exist ({target})"));
        }
        let rendered = html_name(path);
        return Ok(match fragment {
            Some(f) => format!("{rendered}#{f}"),
            None => rendered,
        });
    }
    if !generated.contains(&target) {
        assets.insert(target);
    }
    Ok(url.to_owned())
}

fn render_page(
    name: &str,
    text: &str,
    anchors: &BTreeMap<String, Vec<String>>,
    generated: &BTreeSet<String>,
    assets: &mut BTreeSet<String>,
    css: &str,
) -> Result<String, String> {
    let mut events: Vec<Event> = Vec::new();
    let mut heading_ids = anchors[name].iter();
    let mut title = String::new();
    let mut in_title = false;
    for event in Parser::new_ext(text, options()) {
        let event = match event {
            Event::Start(Tag::Heading { level, classes, attrs, .. }) => {
                in_title = level == HeadingLevel::H1 && title.is_empty();
                let id = heading_ids.next().cloned().map(CowStr::from);
                Event::Start(Tag::Heading { level, id, classes, attrs })
            }
            Event::End(TagEnd::Heading(l)) => {
                in_title = false;
                Event::End(TagEnd::Heading(l))
            }
            Event::Start(Tag::Link { link_type, dest_url, title: t, id }) => {
                let dest_url = resolve(name, &dest_url, anchors, generated, assets)?.into();
                Event::Start(Tag::Link { link_type, dest_url, title: t, id })
            }
            Event::Start(Tag::Image { link_type, dest_url, title: t, id }) => {
                let dest_url = resolve(name, &dest_url, anchors, generated, assets)?.into();
                Event::Start(Tag::Image { link_type, dest_url, title: t, id })
            }
            Event::InlineMath(m) => Event::InlineHtml(math(&m, false, name)?.into()),
            Event::DisplayMath(m) => Event::Html(math(&m, true, name)?.into()),
            e => e,
        };
        if in_title {
            if let Event::Text(t) | Event::Code(t) = &event {
                title.push_str(t);
            }
        }
        events.push(event);
    }
    let mut body = String::new();
    pulldown_cmark::html::push_html(&mut body, events.into_iter());
    let title = super::html::escape(if title.is_empty() { name } else { &title });
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{title}</title>\n<style>\n{css}</style>\n</head>\n<body>\n{body}</body>\n</html>\n"
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn anchors_as_forges_make_them() {
        assert_eq!(slug("Tyre contact and stops"), "tyre-contact-and-stops");
        assert_eq!(slug("ISO 2631-1: the figures (a_w, VDV)"), "iso-2631-1-the-figures-a_w-vdv");
        assert_eq!(page_anchors("# A\n## B b\n## B b\n"), ["a", "b-b", "b-b-1"]);
    }

    #[test]
    fn links_point_at_rendered_pages_and_are_checked() {
        let anchors = BTreeMap::from([
            ("model/a.md".to_owned(), vec!["x".to_owned()]),
            ("b.md".to_owned(), vec!["y".to_owned()]),
        ]);
        let generated = BTreeSet::from(["variables.html".to_owned()]);
        let mut assets = BTreeSet::new();
        let mut link = |url: &str| resolve("model/a.md", url, &anchors, &generated, &mut assets);
        assert_eq!(link("#x").unwrap(), "#x");
        assert_eq!(link("../b.md#y").unwrap(), "../b.html#y");
        assert_eq!(link("a.md").unwrap(), "a.html");
        assert_eq!(link("../variables.md#anything").unwrap(), "../variables.html#anything");
        assert_eq!(link("https://example.org/a.md").unwrap(), "https://example.org/a.md");
        assert_eq!(link("../figures/f.png").unwrap(), "../figures/f.png");
        for bad in ["#nowhere", "../b.md#x", "c.md", "../../README.md"] {
            assert!(link(bad).is_err(), "{bad} was accepted");
        }
        assert_eq!(assets, BTreeSet::from(["figures/f.png".to_owned()]));
    }

    #[test]
    fn paths_stay_inside() {
        assert_eq!(normalize("model/../figures/x.png").as_deref(), Some("figures/x.png"));
        assert_eq!(normalize("model/../../README.md"), None);
    }
}
