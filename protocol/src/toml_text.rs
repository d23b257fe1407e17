//! Where in a TOML file something is: the line of a byte offset, and the key written on a line
//! with the `[[table]]` it belongs to. The configuration parsers (the bridges' mapping files,
//! the wiring blueprints) name every error's line and field with these; they work on the text
//! alone, whichever TOML parser produced the offset.

/// The 1-based line of byte `offset` in `text` (the last line when past the end).
#[must_use]
pub fn line_of(text: &str, offset: usize) -> usize {
    let mut end = offset.min(text.len());
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    text[..end].matches('\n').count() + 1
}

/// What is written on one line of a TOML file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Place<'a> {
    /// 1-based line.
    pub line: usize,
    /// The array of tables the line is in (`read` for a line under `[[read]]`) and its
    /// 0-based index among the tables of that name; `None` above the first table header.
    pub table: Option<(&'a str, usize)>,
    /// The `id = "..."` of that table written above the line, if any.
    pub id: Option<&'a str>,
    /// The key written on the line; `None` for a header, a comment or a blank line.
    pub key: Option<&'a str>,
}

impl Place<'_> {
    /// `read[2].type`, `poll_hz` (a key above every table), `read[2]` (a line with no key in a
    /// table) or `(file)`.
    #[must_use]
    pub fn field(&self) -> String {
        match (self.table, self.key) {
            (Some((name, n)), Some(key)) => format!("{name}[{n}].{key}"),
            (Some((name, n)), None) => format!("{name}[{n}]"),
            (None, Some(key)) => key.to_owned(),
            (None, None) => "(file)".to_owned(),
        }
    }
}

/// The place of 1-based `line` in `text`: its table, that table's id above the line, its key.
#[must_use]
pub fn place(text: &str, line: usize) -> Place<'_> {
    let mut table: Option<(&str, usize)> = None;
    let mut id = None;
    let mut counts: Vec<(&str, usize)> = Vec::new();
    let mut key = None;
    for (i, l) in text.lines().enumerate().take(line) {
        let t = l.trim();
        if t.starts_with('[') {
            id = None;
            table = t
                .strip_prefix("[[")
                .and_then(|r| r.strip_suffix("]]"))
                .map(|name| {
                    let name = name.trim();
                    let n = if let Some(c) = counts.iter_mut().find(|c| c.0 == name) {
                        c.1 += 1;
                        c.1
                    } else {
                        counts.push((name, 0));
                        0
                    };
                    (name, n)
                });
            key = None;
            continue;
        }
        key = t
            .split_once('=')
            .filter(|_| !t.starts_with('#'))
            .map(|(k, _)| k.trim())
            .filter(|k| !k.is_empty());
        if let (Some(_), Some("id"), Some((_, v))) = (table, key, t.split_once('=')) {
            id = Some(v.trim().trim_matches('"'));
        }
        if i + 1 == line {
            break;
        }
    }
    Place {
        line,
        table,
        id,
        key,
    }
}

/// The field a deserialiser's message names: `x` in "unknown field `x`, expected ..." or
/// "missing field `x`".
#[must_use]
pub fn field_in_message(message: &str) -> Option<&str> {
    ["unknown field `", "missing field `"]
        .iter()
        .find_map(|p| message.strip_prefix(p))
        .and_then(|m| m.split('`').next())
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "robot = \"r1\"\npoll_hz = 10\n\n[[read]]\nfield = \"a\"\n\n[[read]]\n# note\nfield = \"b\"\ntype = \"u16\"\n\n[[segment]]\nid = \"W1\"\nroute = []\n";

    #[test]
    fn lines_count_from_one_and_stop_at_the_end() {
        assert_eq!(line_of(TEXT, 0), 1);
        assert_eq!(line_of(TEXT, TEXT.find("poll_hz").unwrap()), 2);
        assert_eq!(line_of(TEXT, 10_000), TEXT.lines().count() + 1);
        assert_eq!(line_of("é\n", 1), 1);
    }

    #[test]
    fn a_place_names_its_table_index_key_and_id() {
        assert_eq!(place(TEXT, 2).field(), "poll_hz");
        assert_eq!(place(TEXT, 5).field(), "read[0].field");
        assert_eq!(place(TEXT, 10).field(), "read[1].type");
        assert_eq!(place(TEXT, 8).field(), "read[1]");
        assert_eq!(place(TEXT, 3).field(), "(file)");
        let p = place(TEXT, 14);
        assert_eq!(
            (p.table, p.id, p.key),
            (Some(("segment", 0)), Some("W1"), Some("route"))
        );
        assert_eq!(place(TEXT, 13).id, Some("W1"));
        assert_eq!(place(TEXT, 12).id, None);
    }

    #[test]
    fn a_message_names_its_field() {
        assert_eq!(
            field_in_message("unknown field `regster`, expected one of"),
            Some("regster")
        );
        assert_eq!(field_in_message("missing field `robot`"), Some("robot"));
        assert_eq!(field_in_message("invalid type"), None);
    }
}
